//! The reservation table of prioritized planning: the timed paths of the robots planned so far
//! (and the start discs of those not yet planned), as moving discs, and the two questions the
//! safe-interval search asks of them — *when* is a point unsafe, and *does* a timed move meet
//! any of them.
//!
//! A timed path is piecewise linear in time: waypoints `(position, time)`, and after its last
//! time the robot stays at its last position for ever. Two discs conflict when their centres
//! come closer than the pair's gap (radii plus the coordination margin, see
//! [`super::schedule`]).

use crate::local::context::dist;

/// One linear piece of a reserved motion: from `p0` at `t0_s` to `p1` at `t1_s` (`t1_s` may be
/// `∞` for a disc that stays at `p0 = p1`), disc radius `radius_m`, owned by robot `owner`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Start position, m.
    pub p0: [f64; 2],
    /// End position, m.
    pub p1: [f64; 2],
    /// Start time, s.
    pub t0_s: f64,
    /// End time, s (`∞` allowed when `p0 = p1`).
    pub t1_s: f64,
    /// Robot index.
    pub owner: usize,
    /// Whether this is the start reservation of a robot not planned yet (see
    /// [`super::schedule`]) rather than a piece of a timed path.
    pub start_hold: bool,
}

impl Piece {
    /// Velocity, m/s (0 for a stay).
    fn velocity(&self) -> [f64; 2] {
        let dt = self.t1_s - self.t0_s;
        if !dt.is_finite() || dt <= 0.0 {
            return [0.0, 0.0];
        }
        [
            (self.p1[0] - self.p0[0]) / dt,
            (self.p1[1] - self.p0[1]) / dt,
        ]
    }

    /// Whether `c` lies in the piece's swept box grown by `reach_m` (outside it, the piece is
    /// farther than `reach_m` from `c` all the time).
    #[inline]
    fn box_reaches(&self, c: [f64; 2], reach_m: f64) -> bool {
        !(c[0] < self.p0[0].min(self.p1[0]) - reach_m
            || c[0] > self.p0[0].max(self.p1[0]) + reach_m
            || c[1] < self.p0[1].min(self.p1[1]) - reach_m
            || c[1] > self.p0[1].max(self.p1[1]) + reach_m)
    }

    /// Position at `t_s` (clamped to the piece's times).
    fn at(&self, t_s: f64) -> [f64; 2] {
        let v = self.velocity();
        let tau = (t_s - self.t0_s).max(0.0);
        [self.p0[0] + v[0] * tau, self.p0[1] + v[1] * tau]
    }
}

/// A timed path: positions with their times (strictly increasing is not required: equal
/// times are a jump of length 0).
#[derive(Debug, Clone, PartialEq)]
pub struct TimedPath {
    /// Positions, m.
    pub points: Vec<[f64; 2]>,
    /// Arrival time at each point, s (non-decreasing; the first is 0).
    pub times_s: Vec<f64>,
}

impl TimedPath {
    /// The path's pieces (moves and waits) and a final stay for ever, owned by `owner`.
    pub fn pieces(&self, owner: usize) -> Vec<Piece> {
        let mut out = Vec::with_capacity(self.points.len());
        for k in 1..self.points.len() {
            let (t0, t1) = (self.times_s[k - 1], self.times_s[k]);
            if t1 > t0 {
                out.push(Piece {
                    p0: self.points[k - 1],
                    p1: self.points[k],
                    t0_s: t0,
                    t1_s: t1,
                    owner,
                    start_hold: false,
                });
            }
        }
        let last = *self.points.last().expect("a timed path has a point");
        out.push(Piece {
            p0: last,
            p1: last,
            t0_s: *self.times_s.last().expect("and a time"),
            t1_s: f64::INFINITY,
            owner,
            start_hold: false,
        });
        out
    }

    /// The time of the last waypoint, s.
    pub fn end_s(&self) -> f64 {
        *self.times_s.last().expect("a timed path has a time")
    }

    /// The position at time `t_s`, m.
    pub fn at(&self, t_s: f64) -> [f64; 2] {
        let k = self.times_s.partition_point(|&t| t <= t_s);
        if k == 0 {
            return self.points[0];
        }
        if k >= self.points.len() {
            return *self.points.last().expect("a point");
        }
        let (t0, t1) = (self.times_s[k - 1], self.times_s[k]);
        let f = if t1 > t0 { (t_s - t0) / (t1 - t0) } else { 1.0 };
        let (a, b) = (self.points[k - 1], self.points[k]);
        [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
    }
}

/// The side of a bucket of [`Reservations`] over the largest gap (ours, chosen by timing the
/// circle swaps: smaller buckets hold fewer pieces far from a point a search asks about).
pub const BUCKET_PER_PAD: f64 = 0.5;

/// The reserved pieces, bucketed by the squares of side `bucket_m` their swept boxes (padded
/// by the largest gap) touch; each bucket lists its pieces by end time, so that a question about
/// a time window skips the pieces that ended before it.
#[derive(Debug, Clone)]
pub struct Reservations {
    pieces: Vec<Piece>,
    bucket_m: f64,
    nx: usize,
    ny: usize,
    /// Per bucket: its pieces' end times and indices, by end time (the end time kept beside
    /// the index, so that the search for a time window reads no piece).
    buckets: Vec<Vec<(f64, u32)>>,
    /// Per bucket: the longest finite piece, s (`t1 − t0`): a piece ending later than a window's
    /// end by more starts after it.
    longest_s: Vec<f64>,
    /// Per bucket: how many of its pieces never end (the last ones of its list).
    endless: Vec<u32>,
    /// Per bucket: its pieces' indices in the order they were added (for [`KeptIntervals`]).
    added: Vec<Vec<u32>>,
    pad_m: f64,
    /// Latest finite time of any piece, s: after it nothing moves.
    pub settled_s: f64,
    stamp: Vec<u32>,
    epoch: u32,
}

impl Reservations {
    /// An empty table over a `width_m × height_m` map whose gaps are at most `pad_m`.
    pub fn new(width_m: f64, height_m: f64, pad_m: f64) -> Self {
        let bucket_m = pad_m.max(0.25) * BUCKET_PER_PAD;
        let nx = ((width_m / bucket_m).ceil() as usize).max(1);
        let ny = ((height_m / bucket_m).ceil() as usize).max(1);
        Reservations {
            pieces: Vec::new(),
            bucket_m,
            nx,
            ny,
            buckets: vec![Vec::new(); nx * ny],
            longest_s: vec![0.0; nx * ny],
            endless: vec![0; nx * ny],
            added: vec![Vec::new(); nx * ny],
            pad_m,
            settled_s: 0.0,
            stamp: Vec::new(),
            epoch: 0,
        }
    }

    fn bucket_range(&self, lo: [f64; 2], hi: [f64; 2]) -> (usize, usize, usize, usize) {
        // truncation of a non-negative value is its floor (and `floor` is a libm call here)
        let c = |v: f64, n: usize| ((v / self.bucket_m).max(0.0) as usize).min(n - 1);
        (
            c(lo[0], self.nx),
            c(hi[0], self.nx),
            c(lo[1], self.ny),
            c(hi[1], self.ny),
        )
    }

    /// Adds a piece.
    pub fn add(&mut self, piece: Piece) {
        let k = self.pieces.len() as u32;
        let lo = [
            piece.p0[0].min(piece.p1[0]) - self.pad_m,
            piece.p0[1].min(piece.p1[1]) - self.pad_m,
        ];
        let hi = [
            piece.p0[0].max(piece.p1[0]) + self.pad_m,
            piece.p0[1].max(piece.p1[1]) + self.pad_m,
        ];
        let (i0, i1, j0, j1) = self.bucket_range(lo, hi);
        for j in j0..=j1 {
            for i in i0..=i1 {
                let bucket = &mut self.buckets[j * self.nx + i];
                // after every piece that ends no later (equal ends keep the order of adding)
                let at = bucket.partition_point(|q| q.0 <= piece.t1_s);
                bucket.insert(at, (piece.t1_s, k));
                self.added[j * self.nx + i].push(k);
                if piece.t1_s.is_finite() {
                    let l = &mut self.longest_s[j * self.nx + i];
                    *l = l.max(piece.t1_s - piece.t0_s);
                } else {
                    self.endless[j * self.nx + i] += 1;
                }
            }
        }
        if piece.t1_s.is_finite() {
            self.settled_s = self.settled_s.max(piece.t1_s);
        } else {
            self.settled_s = self.settled_s.max(piece.t0_s);
        }
        self.pieces.push(piece);
        self.stamp.push(0);
    }

    /// Calls `f` once for every piece whose padded box may meet the box `lo..hi`.
    fn for_near(&mut self, lo: [f64; 2], hi: [f64; 2], f: impl FnMut(&Piece)) {
        self.for_near_from(lo, hi, (f64::NEG_INFINITY, f64::INFINITY), f);
    }

    /// Calls `f` once for every piece whose padded box may meet the box `lo..hi` and that ends
    /// at or after `window_s.0`, leaving out only pieces that start after `window_s.1`.
    fn for_near_from(
        &mut self,
        lo: [f64; 2],
        hi: [f64; 2],
        window_s: (f64, f64),
        mut f: impl FnMut(&Piece),
    ) {
        let (from_s, to_s) = window_s;
        // the entries of a bucket to visit: those ending in `[from_s, to_s + longest + slack]`
        // (one ending later started after `to_s`: `t0 = t1 − (t1 − t0) > to_s`, the slack
        // covering the rounding of `t1 − t0`), and those that never end
        let span = |bucket: &[(f64, u32)], longest: f64, endless: u32| {
            // the endless ones are the last (`∞` sorts after every end)
            let never = bucket.len() - endless as usize;
            let first = bucket[..never].partition_point(|q| q.0 < from_s);
            let last =
                first + bucket[first..never].partition_point(|q| q.0 <= to_s + longest + 1e-6);
            (first..last, never..bucket.len())
        };
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.epoch = 1;
        }
        let (i0, i1, j0, j1) = self.bucket_range(lo, hi);
        if i0 == i1 && j0 == j1 {
            // one bucket: each piece once without the stamps
            let b = j0 * self.nx + i0;
            let bucket = &self.buckets[b];
            let (ends, never) = span(bucket, self.longest_s[b], self.endless[b]);
            for &(_, k) in bucket[ends].iter().chain(&bucket[never]) {
                f(&self.pieces[k as usize]);
            }
            return;
        }
        for j in j0..=j1 {
            for i in i0..=i1 {
                let b = j * self.nx + i;
                let bucket = &self.buckets[b];
                let (ends, never) = span(bucket, self.longest_s[b], self.endless[b]);
                for &(_, k) in bucket[ends].iter().chain(&bucket[never]) {
                    let k = k as usize;
                    if self.stamp[k] != self.epoch {
                        self.stamp[k] = self.epoch;
                        f(&self.pieces[k]);
                    }
                }
            }
        }
    }

    /// The safe intervals of a disc standing at `c`: the maximal time intervals in `[0, ∞)`
    /// during which no reserved disc is closer than `gap(piece)` (a gap ≤ 0 ignores the
    /// piece), ascending.
    pub fn safe_intervals(&mut self, c: [f64; 2], gap: &dyn Fn(&Piece) -> f64) -> Vec<(f64, f64)> {
        let mut unsafe_: Vec<(f64, f64)> = Vec::new();
        // a piece whose box, grown by the largest gap, leaves `c` out is farther than any gap
        // from it all the time (by more than the rounding of the interval's roots)
        let reach = self.pad_m + 1e-9;
        self.for_near(c, c, |p| {
            if !p.box_reaches(c, reach) {
                return;
            }
            let g = gap(p);
            if g > 0.0
                && let Some(iv) = unsafe_interval(p, c, g)
            {
                unsafe_.push(iv);
            }
        });
        complement(unsafe_)
    }

    /// [`Reservations::safe_intervals`] of lattice point `node` at `c`, with what was read of
    /// the pieces kept in `kept` between calls: a later call about the same point reads only
    /// the pieces added since, and from the kept ones only those that come within
    /// `kept.gap_m` of it (the same intervals).
    ///
    /// The caller promises that `c` is the same point in every call about `node`, that the
    /// first `kept.holds` pieces are the only ones whose gap is not `row[owner]` (they are read
    /// afresh, with `gap`), and that no gap exceeds `kept.gap_m`.
    pub fn safe_intervals_kept(
        &mut self,
        kept: &mut KeptIntervals,
        node: usize,
        c: [f64; 2],
        gap: &dyn Fn(&Piece) -> f64,
        row: &[f64],
    ) -> Vec<(f64, f64)> {
        let reach = self.pad_m + 1e-9;
        let near = |p: &Piece| p.box_reaches(c, reach);
        let (i, _, j, _) = self.bucket_range(c, c);
        let added = &self.added[j * self.nx + i];
        if kept.nodes.len() <= node {
            kept.nodes.resize_with(node + 1, Default::default);
        }
        let entry = &mut kept.nodes[node];
        let new_at = added.partition_point(|&k| k < entry.seen.max(kept.holds as u32));
        for &k in &added[new_at..] {
            let p = &self.pieces[k as usize];
            if near(p)
                && let Some(iv) = unsafe_interval(p, c, kept.gap_m)
            {
                entry.near.push((iv.0, iv.1, k, p.owner as u32));
            }
        }
        if new_at < added.len() {
            // by the intervals' starts (the complement's sort then finds them nearly in order)
            entry.near.sort_by(|x, y| x.0.total_cmp(&y.0));
        }
        entry.seen = self.pieces.len() as u32;
        // a piece never within the largest gap is never within a smaller one (the interval's
        // arithmetic is monotone in the gap, rounding included)
        let mut unsafe_ = Vec::with_capacity(entry.near.len() + 4);
        for &(lo, hi, k, owner) in &entry.near {
            let g = row[owner as usize];
            if g == kept.gap_m {
                unsafe_.push((lo, hi));
            } else if g > 0.0
                && let Some(iv) = unsafe_interval(&self.pieces[k as usize], c, g)
            {
                unsafe_.push(iv);
            }
        }
        let holds = added.partition_point(|&k| (k as usize) < kept.holds);
        for &k in &added[..holds] {
            let p = &self.pieces[k as usize];
            let g = gap(p);
            if g > 0.0
                && near(p)
                && let Some(iv) = unsafe_interval(p, c, g)
            {
                unsafe_.push(iv);
            }
        }
        complement(unsafe_)
    }

    /// The reserved pieces a move between `a` and `b` may meet while it runs within
    /// `[from_s, to_s]`, each with its gap (`gap(piece)` > 0; the others are ignored), into `out`
    /// (cleared first): those of the pieces [`Reservations::move_conflicts`] tests that exist
    /// in that window, gathered once for the departure times a search tries on one edge
    /// ([`near_conflicts`]).
    pub fn near_move(
        &mut self,
        a: [f64; 2],
        b: [f64; 2],
        window_s: (f64, f64),
        gap: &dyn Fn(&Piece) -> f64,
        out: &mut Vec<(Piece, f64)>,
    ) {
        self.near_move_by(a, b, window_s, gap, None, out);
    }

    /// [`Reservations::near_move`], with the gap of every piece but the start holds read from
    /// `row[owner]` when given (the caller promises that it is `gap(piece)`).
    pub fn near_move_by(
        &mut self,
        a: [f64; 2],
        b: [f64; 2],
        window_s: (f64, f64),
        gap: &dyn Fn(&Piece) -> f64,
        row: Option<&[f64]>,
        out: &mut Vec<(Piece, f64)>,
    ) {
        out.clear();
        let lo = [a[0].min(b[0]), a[1].min(b[1])];
        let hi = [a[0].max(b[0]), a[1].max(b[1])];
        let (_, to_s) = window_s;
        self.for_near_from(lo, hi, window_s, |p| {
            if p.t0_s <= to_s {
                let g = match row {
                    Some(row) if !p.start_hold => row[p.owner],
                    _ => gap(p),
                };
                if g > 0.0 {
                    out.push((*p, g));
                }
            }
        });
    }

    /// Whether the move from `a` (leaving at `t0_s`) to `b` (arriving at `t1_s`) comes closer
    /// than `gap(piece)` to any reserved disc (a gap ≤ 0 ignores the piece): one question of
    /// [`Reservations::near_move`] and [`near_conflicts`], which a search asks for many
    /// departure times at once.
    pub fn move_conflicts(
        &mut self,
        a: [f64; 2],
        b: [f64; 2],
        t0_s: f64,
        t1_s: f64,
        gap: &dyn Fn(&Piece) -> f64,
    ) -> bool {
        let mut near = Vec::new();
        self.near_move(a, b, (t0_s, t1_s), gap, &mut near);
        near_conflicts(&near, a, b, t0_s, t1_s)
    }
}

/// Whether the move from `a` (leaving at `t0_s`) to `b` (arriving at `t1_s`) comes closer than
/// its gap to any of the pieces `near` ([`Reservations::near_move`] of the same `a`, `b` over a
/// time window holding `[t0_s, t1_s]`).
pub fn near_conflicts(
    near: &[(Piece, f64)],
    a: [f64; 2],
    b: [f64; 2],
    t0_s: f64,
    t1_s: f64,
) -> bool {
    near.iter()
        .any(|(p, g)| p.t0_s <= t1_s && t0_s <= p.t1_s && move_meets(p, a, b, t0_s, t1_s, *g))
}

/// The open time interval during which piece `p` is closer than `gap` to the point `c`.
fn unsafe_interval(p: &Piece, c: [f64; 2], gap: f64) -> Option<(f64, f64)> {
    let v = p.velocity();
    let d0 = [p.p0[0] - c[0], p.p0[1] - c[1]];
    let a = v[0] * v[0] + v[1] * v[1];
    let cc = d0[0] * d0[0] + d0[1] * d0[1] - gap * gap;
    let span = p.t1_s - p.t0_s;
    if a <= 1e-18 {
        return (cc < 0.0).then_some((p.t0_s, p.t1_s));
    }
    let b = 2.0 * (d0[0] * v[0] + d0[1] * v[1]);
    let disc = b * b - 4.0 * a * cc;
    if disc <= 0.0 {
        return None;
    }
    let sq = disc.sqrt();
    let lo = ((-b - sq) / (2.0 * a)).max(0.0);
    let hi = ((-b + sq) / (2.0 * a)).min(span);
    (lo < hi).then_some((p.t0_s + lo, p.t0_s + hi))
}

/// Whether a disc moving linearly from `a` at `t0` to `b` at `t1` comes closer than `gap` to
/// piece `p` while both exist.
fn move_meets(p: &Piece, a: [f64; 2], b: [f64; 2], t0: f64, t1: f64, gap: f64) -> bool {
    let u0 = t0.max(p.t0_s);
    let u1 = t1.min(p.t1_s);
    if u0 > u1 {
        return false;
    }
    let w = if t1 > t0 {
        [(b[0] - a[0]) / (t1 - t0), (b[1] - a[1]) / (t1 - t0)]
    } else {
        [0.0, 0.0]
    };
    let me = [a[0] + w[0] * (u0 - t0), a[1] + w[1] * (u0 - t0)];
    let other = p.at(u0);
    let v = p.velocity();
    let q = [me[0] - other[0], me[1] - other[1]];
    let dv = [w[0] - v[0], w[1] - v[1]];
    let a2 = dv[0] * dv[0] + dv[1] * dv[1];
    let tau = if a2 > 1e-18 {
        (-(q[0] * dv[0] + q[1] * dv[1]) / a2).clamp(0.0, u1 - u0)
    } else {
        0.0
    };
    let closest = [q[0] + dv[0] * tau, q[1] + dv[1] * tau];
    // the squared distance decides unless it is within 1e-9 of the gap's square (hypot is
    // within an ulp of the distance: the same answer as `dist(…) < gap`, without its cost)
    let (d2, g2) = (closest[0] * closest[0] + closest[1] * closest[1], gap * gap);
    if d2 < g2 * (1.0 - 1e-9) {
        return true;
    }
    if d2 > g2 * (1.0 + 1e-9) {
        return false;
    }
    dist(closest, [0.0, 0.0]) < gap
}

/// What [`Reservations::safe_intervals_kept`] keeps of the lattice's points between the
/// searches of one planning attempt: per point, the pieces read so far that come within the
/// largest gap of it, with their intervals at that gap.
#[derive(Debug, Clone, Default)]
pub struct KeptIntervals {
    /// The first `holds` pieces are read afresh at every call.
    pub holds: usize,
    /// The largest gap any search will ask about, m.
    pub gap_m: f64,
    nodes: Vec<KeptNode>,
}

impl KeptIntervals {
    /// Nothing kept yet; the first `holds` pieces are read at every call; no gap asked about
    /// will exceed `gap_m`.
    pub fn new(holds: usize, gap_m: f64) -> Self {
        KeptIntervals {
            holds,
            gap_m,
            nodes: Vec::new(),
        }
    }
}

#[derive(Debug, Clone, Default)]
struct KeptNode {
    /// Pieces read: those with a lower index.
    seen: u32,
    /// The pieces read (after the holds) that come within the largest gap: that unsafe
    /// interval (start, end), the piece and its owner, by the interval's start.
    near: Vec<(f64, f64, u32, u32)>,
}

/// The complement in `[0, ∞)` of a union of intervals, ascending.
fn complement(mut bad: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    bad.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut out = Vec::new();
    let mut t = 0.0f64;
    for (lo, hi) in bad {
        if lo > t {
            out.push((t, lo));
        }
        t = t.max(hi);
        if t == f64::INFINITY {
            return out;
        }
    }
    out.push((t, f64::INFINITY));
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_passing_disc_makes_a_point_unsafe_while_it_is_near() {
        let mut r = Reservations::new(10.0, 10.0, 1.0);
        let path = TimedPath {
            points: vec![[0.0, 5.0], [10.0, 5.0]],
            times_s: vec![0.0, 10.0],
        };
        for p in path.pieces(0) {
            r.add(p);
        }
        let gap = |_: &Piece| 1.0;
        let s = r.safe_intervals([5.0, 5.0], &gap);
        assert_eq!(s, vec![(0.0, 4.0), (6.0, f64::INFINITY)]); // the end stay (x = 10) is far
        let s = r.safe_intervals([5.0, 5.5], &gap);
        assert_eq!(s.len(), 2);
        let half = (1.0f64 - 0.25).sqrt();
        assert!((s[0].1 - (5.0 - half)).abs() < 1e-9 && (s[1].0 - (5.0 + half)).abs() < 1e-9);
        // the end stay is unsafe for ever
        let s = r.safe_intervals([9.5, 5.0], &gap);
        assert_eq!(s.len(), 1);
        assert!(s[0].1 < 10.0 && s[0].1 > 8.0);
        // a crossing move at the same time meets it; a later one does not
        assert!(r.move_conflicts([5.0, 0.0], [5.0, 10.0], 0.0, 10.0, &gap));
        assert!(!r.move_conflicts([5.0, 0.0], [5.0, 4.0], 0.0, 10.0, &gap));
        assert!(!r.move_conflicts([5.0, 4.0], [5.0, 6.0], 7.0, 8.0, &gap));
    }

    #[test]
    fn kept_intervals_are_those_read_afresh_as_pieces_are_added() {
        use rand::RngExt;
        let mut rng = crate::rng_from_seed(9);
        for _trial in 0..20 {
            let mut r = Reservations::new(8.0, 8.0, 0.9);
            // three start holds (their gaps depend on the robot asking), then timed paths
            let holds = 3;
            for owner in 0..holds {
                let p = [rng.random_range(0.0..8.0), rng.random_range(0.0..8.0)];
                r.add(Piece {
                    p0: p,
                    p1: p,
                    t0_s: 0.0,
                    t1_s: 10.0,
                    owner,
                    start_hold: true,
                });
            }
            let points: Vec<[f64; 2]> = (0..30)
                .map(|_| [rng.random_range(0.0..8.0), rng.random_range(0.0..8.0)])
                .collect();
            let mut kept = KeptIntervals::new(holds, 0.9);
            // the paths' gaps by owner (0.9 the largest, 0 ignored); the holds' their own
            let row: Vec<f64> = (0..holds + 6).map(|o| [0.9, 0.0, 0.6][o % 3]).collect();
            let gap = |pc: &Piece| {
                if pc.start_hold {
                    [0.5, 0.0, 0.9][pc.owner]
                } else {
                    row[pc.owner]
                }
            };
            for owner in holds..holds + 6 {
                let mut t = rng.random_range(0.0..5.0);
                let mut p = [rng.random_range(0.0..8.0), rng.random_range(0.0..8.0)];
                let (mut pts, mut times_s) = (vec![p], vec![t]);
                for _ in 0..rng.random_range(1..10) {
                    p = [rng.random_range(0.0..8.0), rng.random_range(0.0..8.0)];
                    t += rng.random_range(0.5..6.0);
                    pts.push(p);
                    times_s.push(t);
                }
                for pc in (TimedPath {
                    points: pts,
                    times_s,
                })
                .pieces(owner)
                {
                    r.add(pc);
                }
                // asked after each robot's path, some points not every time
                for (node, &c) in points.iter().enumerate() {
                    if rng.random_range(0..3) > 0 {
                        assert_eq!(
                            r.safe_intervals_kept(&mut kept, node, c, &gap, &row),
                            r.safe_intervals(c, &gap)
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn the_buckets_answer_as_a_scan_of_every_piece() {
        use rand::RngExt;
        let mut rng = crate::rng_from_seed(5);
        for trial in 0..40 {
            let mut r = Reservations::new(12.0, 12.0, 0.7);
            let mut all = Vec::new();
            for owner in 0..8 {
                // a timed path with moves and waits of random lengths, then a stay
                let mut t = 0.0;
                let mut p = [rng.random_range(0.0..12.0), rng.random_range(0.0..12.0)];
                let (mut points, mut times_s) = (vec![p], vec![0.0]);
                for _ in 0..rng.random_range(1..12) {
                    if rng.random_range(0..3) > 0 {
                        p = [rng.random_range(0.0..12.0), rng.random_range(0.0..12.0)];
                    }
                    t += rng.random_range(0.1..(if trial % 2 == 0 { 3.0 } else { 30.0 }));
                    points.push(p);
                    times_s.push(t);
                }
                for pc in (TimedPath { points, times_s }).pieces(owner) {
                    r.add(pc);
                    all.push(pc);
                }
            }
            let gap = |pc: &Piece| if pc.owner == 3 { 0.0 } else { 0.6 };
            for _ in 0..200 {
                let a = [rng.random_range(0.0..12.0), rng.random_range(0.0..12.0)];
                let b = if rng.random_range(0..4) == 0 {
                    a
                } else {
                    [rng.random_range(0.0..12.0), rng.random_range(0.0..12.0)]
                };
                let t0 = rng.random_range(0.0..60.0);
                let t1 = t0 + rng.random_range(0.0..5.0);
                let scan = all
                    .iter()
                    .any(|pc| gap(pc) > 0.0 && move_meets(pc, a, b, t0, t1, gap(pc)));
                assert_eq!(r.move_conflicts(a, b, t0, t1, &gap), scan, "trial {trial}");
            }
            // and a point's safe intervals are those of every piece
            let c = [rng.random_range(0.0..12.0), rng.random_range(0.0..12.0)];
            let unsafe_: Vec<_> = all
                .iter()
                .filter(|pc| gap(pc) > 0.0)
                .filter_map(|pc| unsafe_interval(pc, c, gap(pc)))
                .collect();
            assert_eq!(
                r.safe_intervals(c, &gap),
                complement(unsafe_),
                "trial {trial}"
            );
        }
    }
}
