//! The blocked cells of a map packed into bits, by rows and by columns, for scanning a straight
//! line 64 cells at a time (jump point search). Built once per map, on first use.

use super::cells::Cells;

/// Blocked bits of the padded grid (`(width + 2) × (height + 2)`, the border ring blocked): one
/// bit line per padded row (bit `x` = cell `x` of the row) and one per padded column (bit `y`).
/// Bits past a line's end are set (blocked).
#[derive(Debug, Clone)]
pub struct BitGrid {
    row_words: usize,
    rows: Vec<u64>,
    col_words: usize,
    cols: Vec<u64>,
}

impl BitGrid {
    /// Packs `map` (O(cells)).
    pub fn new(map: &impl Cells) -> BitGrid {
        let (pw, ph) = (map.width() + 2, map.height() + 2);
        let (row_words, col_words) = (pw.div_ceil(64), ph.div_ceil(64));
        let mut rows = vec![u64::MAX; row_words * ph];
        let mut cols = vec![u64::MAX; col_words * pw];
        for (y, line) in map.padded().chunks_exact(pw).enumerate() {
            let r = &mut rows[y * row_words..(y + 1) * row_words];
            r[..pw / 64].fill(0);
            if pw % 64 != 0 {
                r[pw / 64] = u64::MAX << (pw % 64);
            }
            for (x, &b) in line.iter().enumerate() {
                if b {
                    r[x / 64] |= 1 << (x % 64);
                }
            }
        }
        for x in 0..pw {
            let c = &mut cols[x * col_words..(x + 1) * col_words];
            c[..ph / 64].fill(0);
            if ph % 64 != 0 {
                c[ph / 64] = u64::MAX << (ph % 64);
            }
        }
        let pad = map.padded();
        for y in 0..ph {
            for x in 0..pw {
                if pad[y * pw + x] {
                    cols[x * col_words + y / 64] |= 1 << (y % 64);
                }
            }
        }
        BitGrid {
            row_words,
            rows,
            col_words,
            cols,
        }
    }

    /// Padded row `y` as bits.
    #[inline]
    pub fn row(&self, y: usize) -> &[u64] {
        &self.rows[y * self.row_words..(y + 1) * self.row_words]
    }

    /// Padded column `x` as bits.
    #[inline]
    pub fn col(&self, x: usize) -> &[u64] {
        &self.cols[x * self.col_words..(x + 1) * self.col_words]
    }
}

/// The straight scan of jump point search along one bit line, from position `from` (free) in
/// direction `forward` (increasing positions) or backward: the first position where the line
/// is blocked (`Err(p)`) or where a side line (`a` or `b`, the lines beside it) turns from
/// blocked to free (`Ok(p)`: a forced neighbour), whichever comes first. Blocked wins a tie.
#[inline]
pub fn scan(
    line: &[u64],
    a: &[u64],
    b: &[u64],
    from: usize,
    forward: bool,
) -> Result<usize, usize> {
    if forward {
        let mut w = (from + 1) / 64;
        // bits ≤ from are not looked at
        let mut mask = u64::MAX.checked_shl(((from + 1) % 64) as u32).unwrap_or(0);
        loop {
            let carry = |l: &[u64]| if w == 0 { 0 } else { l[w - 1] >> 63 };
            let fa = !a[w] & ((a[w] << 1) | carry(a));
            let fb = !b[w] & ((b[w] << 1) | carry(b));
            let stop = (line[w] | fa | fb) & mask;
            if stop != 0 {
                let t = stop.trailing_zeros() as usize;
                let p = w * 64 + t;
                return if line[w] >> t & 1 == 1 { Err(p) } else { Ok(p) };
            }
            w += 1;
            mask = u64::MAX;
        }
    } else {
        let mut w = (from - 1) / 64;
        // bits ≥ from are not looked at
        let keep = (from - 1) % 64 + 1; // bits 0..keep of word w
        let mut mask = if keep == 64 {
            u64::MAX
        } else {
            (1u64 << keep) - 1
        };
        let last = line.len() - 1;
        loop {
            let carry = |l: &[u64]| if w == last { 0 } else { (l[w + 1] & 1) << 63 };
            let fa = !a[w] & ((a[w] >> 1) | carry(a));
            let fb = !b[w] & ((b[w] >> 1) | carry(b));
            let stop = (line[w] | fa | fb) & mask;
            if stop != 0 {
                let t = 63 - stop.leading_zeros() as usize;
                let p = w * 64 + t;
                return if line[w] >> t & 1 == 1 { Err(p) } else { Ok(p) };
            }
            w -= 1;
            mask = u64::MAX;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::GridMap;
    use crate::rng_from_seed;
    use rand::RngExt;

    /// The scan cell by cell, as jump point search defines it.
    fn naive(pad: &[bool], pw: usize, y: usize, from: usize, fwd: bool) -> Result<usize, usize> {
        let at = |x: usize, y: usize| pad[y * pw + x];
        let mut x = from;
        loop {
            let prev = x;
            x = if fwd { x + 1 } else { x - 1 };
            if at(x, y) {
                return Err(x);
            }
            if (!at(x, y + 1) && at(prev, y + 1)) || (!at(x, y - 1) && at(prev, y - 1)) {
                return Ok(x);
            }
        }
    }

    #[test]
    fn scan_equals_the_cell_by_cell_scan() {
        let mut rng = rng_from_seed(3);
        for (w, h, cov) in [
            (3, 3, 0.2),
            (62, 5, 0.1),
            (63, 4, 0.05),
            (130, 7, 0.03),
            (200, 66, 0.2),
        ] {
            let m = GridMap::from_fn(w, h, 1.0, |_, _| rng.random_range(0.0..1.0) < cov).unwrap();
            let bits = BitGrid::new(&m);
            let (pw, pad) = (w + 2, m.padded());
            for y in 1..=h {
                for x in 1..=w {
                    if pad[y * pw + x] {
                        continue;
                    }
                    for fwd in [true, false] {
                        let got = scan(bits.row(y), bits.row(y + 1), bits.row(y - 1), x, fwd);
                        assert_eq!(
                            got,
                            naive(pad, pw, y, x, fwd),
                            "{w}×{h} row {y} from {x} {fwd}"
                        );
                    }
                }
            }
            // columns: the same scan on the transposed map
            let t = GridMap::from_fn(h, w, 1.0, |i, j| m.is_blocked(j as i64, i as i64)).unwrap();
            let (tw, tpad) = (h + 2, t.padded());
            for x in 1..=w {
                for y in 1..=h {
                    if pad[y * pw + x] {
                        continue;
                    }
                    for fwd in [true, false] {
                        let got = scan(bits.col(x), bits.col(x + 1), bits.col(x - 1), y, fwd);
                        assert_eq!(got, naive(tpad, tw, x, y, fwd), "col {x} from {y} {fwd}");
                    }
                }
            }
        }
    }
}
