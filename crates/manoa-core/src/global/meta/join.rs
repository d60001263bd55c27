//! The insertion join (the paper's Steps 1–10, Table 1): joining two cells into a continuous
//! 8-connected cell path by inserting cells between them. The population initialization
//! ([`super::insertion::GridInsertion`]) and the decoder ([`super::problem`]) both join by it.
//!
//! **Reading of Table 1** (see `docs/paper-notes.md`, "MANOA path planning"). Of the two cells
//! of a pair, `A` has the larger serial number ([`GridMap::serial`]: row by row from the
//! top-left, so `A` is lower on the screen, or right of `B` in the same row) and `B` the
//! smaller. "Up" is toward the top row (`j + 1` in the crate's bottom-up rows).
//! - `r ≥ ½` (vertical trials): `A` moves up and `B` moves down, by `(c + 1, c)` when the row
//!   difference is odd and `(c, c + 1)` when it is even (Table 1; Step 3's prose says `B`
//!   moves *up* `c`, which moves it away from `A`: we follow the table).
//! - `r < ½` (horizontal trials): each cell shifts *toward* the other's column, by `(c + 1, c)`
//!   (`A` larger column, odd column difference), `(c, c + 1)` (larger, even), `(c, c + 1)`
//!   (smaller, odd) and `(c + 1, c)` (smaller, even). Table 1's shift directions, read
//!   literally, move the two cells apart; we keep its `(c, c + 1)` split and move them
//!   toward each other, as the vertical rows of the table do.
//! - For `c = 1, 2, …, cap` (cap = `max(rows, cols)` of the map; the paper gives none) the
//!   `A` candidate is tried first, then the `B` candidate; the first one that is in the map,
//!   admissible (free, centre keeping the clearance), reachable from the start and makes both
//!   new pairs *smaller* than the old one is inserted, and both new pairs are joined the same
//!   way. "Smaller" (ours) compares (Chebyshev distance, Manhattan distance)
//!   lexicographically: every insertion shrinks the gap, so joining always terminates, and
//!   steps beyond the gap (`c > gap`) are never tried.
//! - A diagonal pair whose diagonal step is illegal (corner cutting, or the clearance) is
//!   joined through a legal common orthogonal neighbour (vertical first).
//! - The paper draws `r` once per pair (Step 1) and loops over `c` in that orientation only
//!   (Step 10 returns to Step 2 with the same `r`). We then also try the other orientation
//!   before giving up, because one orientation alone can never join two cells in
//!   neighbouring rows that are more than one column apart. A pair that still cannot be
//!   joined makes the individual fail (the initializer discards it; the decoder repairs it by
//!   A*).

use super::cells::{Cell, CellGraph, cheb, manh};
use crate::grid::GridMap;
use manoa_optim::Random;

/// The candidate cell Table 1 gives for the pair `(a, b)` at step size `c`, or `None`.
fn candidate(
    map: &GridMap,
    g: &CellGraph,
    a: Cell,
    b: Cell,
    vertical: bool,
    cap: i64,
) -> Option<Cell> {
    let sa = map.serial(a.0 as usize, a.1 as usize);
    let sb = map.serial(b.0 as usize, b.1 as usize);
    let (big, small) = if sa > sb { (a, b) } else { (b, a) };
    let gap = cheb(a, b);
    let gap_m = manh(a, b);
    // smaller pairs: (Chebyshev, Manhattan) lexicographically below the pair's
    let smaller = |p: Cell, q: Cell| {
        let (c, m) = (cheb(p, q), manh(p, q));
        c < gap || (c == gap && m < gap_m)
    };
    let cap = cap.min(gap + 1);
    let rows = (big.1 - small.1).abs();
    let cols = (big.0 - small.0).abs();
    for c in 1..=cap {
        let (mb, ms) = if vertical {
            if rows % 2 == 1 {
                (c + 1, c)
            } else {
                (c, c + 1)
            }
        } else {
            let larger_col = big.0 > small.0;
            match (larger_col, cols % 2 == 1) {
                (true, true) | (false, false) => (c + 1, c),
                _ => (c, c + 1),
            }
        };
        let cands = if vertical {
            // up = toward the top row = j + 1
            [(big.0, big.1 + mb), (small.0, small.1 - ms)]
        } else {
            let dir = if small.0 >= big.0 { 1 } else { -1 };
            [(big.0 + dir * mb, big.1), (small.0 - dir * ms, small.1)]
        };
        for m in cands {
            if m != a && m != b && g.reachable(m) && smaller(a, m) && smaller(m, b) {
                return Some(m);
            }
        }
    }
    None
}

/// How the orientation of each insertion is chosen.
pub(crate) enum Orient<'r> {
    /// Vertical trials first, then horizontal (the decoder: deterministic).
    Fixed,
    /// `r ~ U(0, 1)` per insertion (Step 1), the other orientation as fallback.
    Random(&'r mut dyn Random),
}

/// Joins `a → b` into a continuous cell path by insertion; appends the cells after `a` up to
/// and including `b` to `out`. `false` if some pair could not be joined.
pub(crate) fn join(
    map: &GridMap,
    g: &CellGraph,
    a: Cell,
    b: Cell,
    orient: &mut Orient<'_>,
    out: &mut Vec<Cell>,
) -> bool {
    if a == b {
        return true;
    }
    if g.step_ok(a, b) {
        out.push(b);
        return true;
    }
    if cheb(a, b) == 1 {
        if a.0 != b.0 && a.1 != b.1 {
            for o in [(a.0, b.1), (b.0, a.1)] {
                if g.step_ok(a, o) && g.step_ok(o, b) {
                    out.push(o);
                    out.push(b);
                    return true;
                }
            }
        }
        return false;
    }
    let cap = g.w.max(g.h);
    let first_vertical = match orient {
        Orient::Fixed => true,
        Orient::Random(r) => r.uniform() >= 0.5,
    };
    let m = candidate(map, g, a, b, first_vertical, cap)
        .or_else(|| candidate(map, g, a, b, !first_vertical, cap));
    let Some(m) = m else {
        return false;
    };
    join(map, g, a, m, orient, out) && join(map, g, m, b, orient, out)
}
