//! The moving obstacles' part of the clearance gate's per-pose gaps, with exact pruning.
//!
//! A rollout's verdict depends on its gaps `g_k` only through: the minimum over all poses, the
//! first pose below the safety margin (and the gap there), and the first pose at or below the
//! touch gap. So an obstacle's term `|p_k − o_k| − r − r_j − growth_k` at pose `k` can be left
//! out whenever it is at least `t = max(U, floor)`, `U` being the smallest gap already known
//! (from static obstacles and the obstacles done so far: an upper bound on the final minimum)
//! and `floor` the larger of the margin and the touch gap: then it is never a pose's minimum
//! below `U`, never below the margin and never a touch — every output is the same, bit for bit.
//!
//! The test runs per block of [`BLOCK_POSES`] poses on the middle pose: robot and obstacle each
//! move at most one step length per pose (the robot `|v|·dt`, the obstacle its largest step of
//! the prediction), so `|p_k − o_k| ≥ |p_mid − o_mid| − (step_robot + step_obstacle)·|k − mid|`;
//! a block whose bound clears `t` (with [`PRUNE_SLACK_M`] for rounding) is skipped. When the
//! discs share a radius, a disc's poses from its first block that does not clear `t` to the end
//! of its last are computed in one pass (the blocks between too: a term computed is exact, and
//! terms beyond those that can count change no output). Obstacles go nearest first (the
//! caller's order), so `U` falls early.

use crate::local::pose_form::{PathForm, PoseRun};

/// Poses per block of the pruning test.
pub const BLOCK_POSES: usize = 5;

/// Slack of the pruning test against rounding, m (a skipped term clears `t` by at least this).
pub const PRUNE_SLACK_M: f64 = 1e-6;

/// The discs near the robot this cycle: centres at poses `0..poses` (pose `k` at time
/// `(k + 1)·dt`), struct of arrays, `poses` per disc.
#[derive(Debug, Clone, Default)]
pub struct Discs {
    /// Poses per disc.
    pub poses: usize,
    /// Centre x per disc and pose, m.
    pub x_m: Vec<f64>,
    /// Centre y per disc and pose, m.
    pub y_m: Vec<f64>,
    /// Robot radius plus disc radius, per disc, m.
    pub reach_m: Vec<f64>,
    /// An upper bound on the distance between consecutive centres, per disc, m.
    pub step_m: Vec<f64>,
    /// Bounding box `[x_min, y_min, x_max, y_max]` of each disc's centres, m.
    pub bbox_m: Vec<[f64; 4]>,
    /// Whether every disc has the same `reach_m`.
    same_reach: bool,
    /// `bbox_m` and `reach_m` of each disc side by side (one look-up in the live-disc test).
    box_reach: Vec<[f64; 5]>,
    /// Centres at the middle pose of each block, per disc (`blocks` each), m.
    mid_x: Vec<f64>,
    mid_y: Vec<f64>,
}

impl Discs {
    /// Removes every disc (`poses` per disc from now on).
    pub fn clear(&mut self, poses: usize) {
        self.poses = poses;
        self.x_m.clear();
        self.y_m.clear();
        self.reach_m.clear();
        self.step_m.clear();
        self.bbox_m.clear();
        self.box_reach.clear();
        self.mid_x.clear();
        self.mid_y.clear();
    }

    /// Closes the disc whose centres were just pushed onto `x_m`, `y_m` (from `start`), with
    /// radius sum `reach_m`, starting at `from` (the centre now); returns its index.
    pub fn finish(&mut self, start: usize, reach_m: f64, from: [f64; 2]) -> usize {
        let (d2, b) = self.scan(start, from);
        self.close(start, reach_m, b, d2.sqrt() * (1.0 + 1e-12) + 1e-12)
    }

    /// [`Discs::finish`] for centres on a straight line from `from`, each coordinate monotone
    /// along it (a constant velocity's `x + v·t` at increasing times: the rounding is monotone
    /// too) and consecutive centres at most `step_m` apart: the box from the first and the last
    /// centre (the same values as a scan), `step_m` as the step bound (any upper bound prunes
    /// only terms that cannot count; a scan's is a little tighter), without the scan.
    pub fn finish_straight(&mut self, start: usize, reach_m: f64, step_m: f64) -> usize {
        let (xs, ys) = (&self.x_m[start..], &self.y_m[start..]);
        let b = match (xs.first().zip(xs.last()), ys.first().zip(ys.last())) {
            (Some((&x0, &x1)), Some((&y0, &y1))) => [
                lt_min(x0, x1),
                lt_min(y0, y1),
                lt_max(x0, x1),
                lt_max(y0, y1),
            ],
            _ => [
                f64::INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NEG_INFINITY,
            ],
        };
        self.close(start, reach_m, b, step_m)
    }

    /// The largest squared distance between consecutive centres from `start` (the first from
    /// `from`) and the centres' box.
    fn scan(&self, start: usize, from: [f64; 2]) -> (f64, [f64; 4]) {
        let (mut px, mut py) = (from[0], from[1]);
        let mut d2 = 0.0f64;
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        // (`lt_min`/`lt_max`: the same values for these finite ones, without the NaN checks)
        for (&x, &y) in self.x_m[start..].iter().zip(&self.y_m[start..]) {
            d2 = lt_max(d2, (x - px) * (x - px) + (y - py) * (y - py));
            (px, py) = (x, y);
            b = [
                lt_min(b[0], x),
                lt_min(b[1], y),
                lt_max(b[2], x),
                lt_max(b[3], y),
            ];
        }
        (d2, b)
    }

    /// Closes the disc from `start` with radius sum `reach_m`, box `b` and step bound `step_m`
    /// (its blocks' middles, its row of the per-disc arrays); returns its index.
    fn close(&mut self, start: usize, reach_m: f64, b: [f64; 4], step_m: f64) -> usize {
        // (a full block's middle is its pose `(BLOCK_POSES − 1)/2`, read from the block's array;
        // the short last block's from `Blocks`)
        let full = self.poses / BLOCK_POSES;
        let (xs, ys) = (&self.x_m[start..], &self.y_m[start..]);
        let (xb, yb) = (
            xs.as_chunks::<BLOCK_POSES>().0,
            ys.as_chunks::<BLOCK_POSES>().0,
        );
        let (xb, yb) = (&xb[..full], &yb[..full]);
        self.mid_x
            .extend(xb.iter().map(|b| b[(BLOCK_POSES - 1) / 2]));
        self.mid_y
            .extend(yb.iter().map(|b| b[(BLOCK_POSES - 1) / 2]));
        let rest = Blocks {
            poses: self.poses,
            next: full * BLOCK_POSES,
        };
        for m in rest {
            self.mid_x.push(self.x_m[start + m.mid]);
            self.mid_y.push(self.y_m[start + m.mid]);
        }
        self.bbox_m.push(b);
        self.box_reach.push([b[0], b[1], b[2], b[3], reach_m]);
        self.same_reach = self
            .reach_m
            .first()
            .is_none_or(|&r| self.same_reach && r == reach_m);
        self.reach_m.push(reach_m);
        self.step_m.push(step_m);
        self.reach_m.len() - 1
    }

    fn path(&self, j: usize) -> (&[f64], &[f64]) {
        let p = self.poses;
        (&self.x_m[j * p..(j + 1) * p], &self.y_m[j * p..(j + 1) * p])
    }

    fn mids(&self, j: usize) -> (&[f64], &[f64]) {
        let nb = self.poses.div_ceil(BLOCK_POSES);
        (
            &self.mid_x[j * nb..(j + 1) * nb],
            &self.mid_y[j * nb..(j + 1) * nb],
        )
    }
}

/// One block of poses: `start..end`, its middle pose and the largest index distance from it.
#[derive(Debug, Clone, Copy)]
struct Block {
    start: usize,
    end: usize,
    mid: usize,
    half: f64,
    /// The discs' growth at the block's last pose, m (set by [`lower_gaps`]).
    grow: f64,
}

/// The blocks of `poses` poses, in order.
struct Blocks {
    poses: usize,
    next: usize,
}

impl Blocks {
    fn new(poses: usize) -> Self {
        Blocks { poses, next: 0 }
    }
}

impl Iterator for Blocks {
    type Item = Block;
    fn next(&mut self) -> Option<Block> {
        let start = self.next;
        if start >= self.poses {
            return None;
        }
        let end = (start + BLOCK_POSES).min(self.poses);
        self.next = end;
        let mid = (start + end - 1) / 2;
        Some(Block {
            start,
            end,
            mid,
            half: (mid - start).max(end - 1 - mid) as f64,
            grow: 0.0,
        })
    }
}

/// Scratch of [`lower_gaps`], reused between rollouts.
#[derive(Debug, Clone, Default)]
pub struct Scratch {
    /// Per pose (shared radius): the smallest squared distance to the discs done (in use in
    /// the range of poses the call's discs covered).
    d2: Vec<f64>,
    blocks: Vec<Block>,
    /// `(growth_mps, dt_s, poses)` that `blocks`, `growth` and the scratch they size were
    /// built for.
    grown: (f64, f64, usize),
    /// The discs' growth at each pose, m ([`GapParams::growth`]).
    growth: Vec<f64>,
    /// `blocks`' middle poses, largest index distances from them and growths, as arrays.
    bmid: Vec<usize>,
    bhalf: Vec<f64>,
    bgrow: Vec<f64>,
    mid_x: Vec<f64>,
    mid_y: Vec<f64>,
    live: Vec<usize>,
    dmid: Vec<f64>,
    /// The smallest of `dmid` per live disc.
    dmin: Vec<f64>,
    /// The largest of `bgrow` and of `bhalf`.
    bmax: (f64, f64),
    /// The disc and pose of the smallest term of the last call: the previous rollout's
    /// nearest approach, a close neighbour of this one's, tried first for the bound.
    seed: Option<(usize, usize)>,
    /// After a call that returned a minimum: an upper bound on the smallest of its discs' terms
    /// (∞ if it found none), from terms it computed ([`Scratch::upper_m`]).
    upper: f64,
}

impl Scratch {
    /// After [`lower_gaps`] returned a minimum: an upper bound on the smallest term of its discs
    /// (each the value of an actual term or above one, ∞ if none was computed), whatever
    /// [`GapParams::gap_min_m`] was: with the static gaps' minimum, a bound on the rollout's
    /// exact smallest gap when the call's own answer was clipped by a lower `gap_min_m`.
    pub fn upper_m(&self) -> f64 {
        self.upper
    }
}

/// What [`lower_gaps`] needs besides the poses and the gaps.
#[derive(Debug, Clone, Copy)]
pub struct GapParams {
    /// The largest distance between consecutive robot poses, m.
    pub robot_step_m: f64,
    /// The larger of the safety margin and the touch gap, m.
    pub floor_m: f64,
    /// Growth of the predicted discs' radius, m/s.
    pub growth_mps: f64,
    /// Bounding box `[x_min, y_min, x_max, y_max]` of the robot poses, m.
    pub bbox_m: [f64; 4],
    /// Time between poses, s.
    pub dt_s: f64,
    /// Stop as soon as a term is found below this, m (`-∞`: never): the caller needs to know
    /// only whether some pose is below it (see [`lower_gaps`]).
    pub stop_below_m: f64,
    /// The smallest of the gaps on entry ([`min_of`] of them), m: the caller's, known while it
    /// wrote them — or any value below it: the answer is then the smaller of this and the exact
    /// smallest gap (terms that cannot come below it are left out too), a cheaper answer for a
    /// caller that needs the exact value only below a clip.
    pub gap_min_m: f64,
}

impl GapParams {
    #[inline]
    fn growth(&self, k: usize) -> f64 {
        self.growth_mps * (k + 1) as f64 * self.dt_s
    }
}

/// Lowers each `gap[k]` (static part already in) to the gap to the discs `rel` (indices into
/// `discs`, nearest first) at robot pose `path.at(k)` (computed where read), leaving out only
/// terms that cannot
/// change the verdict (see the module docs). When the discs share a radius, the squared
/// distances are reduced first and one square root taken per pose (√ of the min = min of √).
///
/// Returns `None`, with `gap` unfinished, if it stopped because a term is below
/// [`GapParams::stop_below_m`] (so some pose's gap is); otherwise the smallest gap after
/// lowering (the value of [`min_of`] of `gap`, from [`GapParams::gap_min_m`] and the terms
/// written; with a `gap_min_m` below the entry's smallest gap, the smaller of it and that
/// value). [`Scratch::upper_m`] then bounds the discs' smallest term from above.
pub fn lower_gaps(
    gap: &mut [f64],
    path: &PathForm<'_>,
    discs: &Discs,
    rel: &[usize],
    p: &GapParams,
    scratch: &mut Scratch,
) -> Option<f64> {
    let Some(&first) = rel.first() else {
        scratch.upper = f64::INFINITY;
        return Some(p.gap_min_m);
    };
    let kk = gap.len();
    let rr0 = discs.reach_m[first];
    let shared = discs.same_reach || rel.iter().all(|&j| discs.reach_m[j] == rr0);
    let mut u = p.gap_min_m;
    // the smallest gap so far (the smallest term written and the entry's)
    let mut low_all = p.gap_min_m;
    let Scratch {
        d2: d2o,
        blocks,
        grown,
        growth,
        bmid,
        bhalf,
        bgrow,
        mid_x,
        mid_y,
        live,
        dmid,
        dmin,
        bmax,
        seed,
        upper,
    } = scratch;
    // an upper bound on the smallest term: actual terms (or bounds above them) only
    let mut up = f64::INFINITY;
    if let Some((j, k)) = *seed
        && j < discs.reach_m.len()
        && k < kk
    {
        // an actual term of this rollout: a bound on its minimum from the start
        let (ox, oy) = discs.path(j);
        let [x, y] = path.at(k);
        let (dx, dy) = (x - ox[k], y - oy[k]);
        let term = (dx * dx + dy * dy).sqrt() - discs.reach_m[j] - p.growth(k);
        u = lt_min(u, term);
        up = term;
    }
    let mut nearest = (f64::INFINITY, None);
    // (one compare of what they were built for, where the blocks' count and last end took
    // several)
    if *grown != (p.growth_mps, p.dt_s, kk) {
        blocks.clear();
        blocks.extend(Blocks::new(kk).map(|b| Block {
            grow: p.growth(b.end - 1),
            ..b
        }));
        growth.clear();
        growth.extend((0..kk).map(|k| p.growth(k)));
        bmid.clear();
        bmid.extend(blocks.iter().map(|b| b.mid));
        bhalf.clear();
        bhalf.extend(blocks.iter().map(|b| b.half));
        bgrow.clear();
        bgrow.extend(blocks.iter().map(|b| b.grow));
        *bmax = (
            bgrow.iter().fold(0.0, |a, &g| lt_max(a, g)),
            bhalf.iter().fold(0.0, |a, &h| lt_max(a, h)),
        );
        *grown = (p.growth_mps, p.dt_s, kk);
        // the scratch the blocks size, sized with them (each call's entries are written before
        // they are read)
        let nb = blocks.len();
        mid_x.clear();
        mid_x.resize(nb, 0.0);
        mid_y.clear();
        mid_y.resize(nb, 0.0);
        d2o.clear();
        d2o.resize(kk, f64::INFINITY);
    }
    let nb = blocks.len();
    let (bhalf, bgrow) = (&bhalf[..nb], &bgrow[..nb]);
    let (mid_x, mid_y) = (&mut mid_x[..nb], &mut mid_y[..nb]);
    for ((ox, oy), &m) in mid_x.iter_mut().zip(mid_y.iter_mut()).zip(&bmid[..nb]) {
        [*ox, *oy] = path.at(m);
    }
    // pass 1: the middle pose of every block of every disc that can come within reach of the
    // rollout's box: its squared distance, and its term (an actual gap, so a bound on the minimum)
    let rb = p.bbox_m;
    // the discs whose box comes within reach of the rollout's, with the bound `t` of the start
    // (kept without a branch per disc: whether a box is near is unpredictable)
    let t = if u > p.floor_m { u } else { p.floor_m };
    // (`live` and `dmid` grown only, no fill: every entry in use is written first)
    if live.len() < rel.len() {
        live.resize(rel.len(), 0);
    }
    let mut n_live = 0;
    for &j in rel {
        let ob = discs.box_reach[j];
        let bx = lt_max(lt_max(ob[0] - rb[2], rb[0] - ob[2]), 0.0);
        let by = lt_max(lt_max(ob[1] - rb[3], rb[1] - ob[3]), 0.0);
        let reach = t + ob[4] + p.growth(kk - 1) + PRUNE_SLACK_M;
        live[n_live] = j;
        n_live += usize::from(bx * bx + by * by <= reach * reach);
    }
    let live = &live[..n_live];
    if dmid.len() < live.len() * nb {
        dmid.resize(live.len() * nb, 0.0);
    }
    dmin.clear();
    for (&j, out) in live.iter().zip(dmid.chunks_exact_mut(nb)) {
        let (mx, my) = discs.mids(j);
        let (mx, my) = (&mx[..nb], &my[..nb]);
        // two blocks at a time, a running minimum each (one chain of minima through all the
        // blocks kept the loop scalar; a minimum does not depend on the order), coordinate by
        // coordinate across the pair (the compiler's vectors)
        let mut lo = [f64::INFINITY; 2];
        let (o2, x2, y2) = (
            out.as_chunks_mut::<2>().0,
            mid_x.as_chunks::<2>().0,
            mid_y.as_chunks::<2>().0,
        );
        let (cx2, cy2) = (mx.as_chunks::<2>().0, my.as_chunks::<2>().0);
        for ((o, (x, y)), (cx, cy)) in o2
            .iter_mut()
            .zip(x2.iter().zip(y2))
            .zip(cx2.iter().zip(cy2))
        {
            let dx: [f64; 2] = std::array::from_fn(|l| x[l] - cx[l]);
            let dy: [f64; 2] = std::array::from_fn(|l| y[l] - cy[l]);
            *o = std::array::from_fn(|l| dx[l] * dx[l] + dy[l] * dy[l]);
            lo = std::array::from_fn(|l| lt_min(lo[l], o[l]));
        }
        if nb % 2 == 1 {
            let i = nb - 1;
            let (dx, dy) = (mid_x[i] - mx[i], mid_y[i] - my[i]);
            out[i] = dx * dx + dy * dy;
            lo[0] = lt_min(lo[0], out[i]);
        }
        let d2 = lt_min(lo[0], lo[1]);
        dmin.push(d2);
        // a term at a middle pose is at most this (growth ≥ 0)
        let at_mid = d2.sqrt() - discs.reach_m[j];
        if at_mid < p.stop_below_m {
            return None;
        }
        u = lt_min(u, at_mid);
        up = lt_min(up, at_mid);
    }
    // pass 2: the poses of the blocks whose bound does not clear `t`
    let stops = p.stop_below_m > f64::NEG_INFINITY;
    // (shared radius) the poses whose entries of `d2` are in use this call
    let mut span = (0, 0);
    for (n, &j) in live.iter().enumerate() {
        let rr = discs.reach_m[j];
        let st = p.robot_step_m + discs.step_m[j];
        let t = if u > p.floor_m { u } else { p.floor_m };
        let (ox, oy) = discs.path(j);
        let (mut low, mut low_at) = (f64::INFINITY, 0);
        let base = t + rr + PRUNE_SLACK_M;
        // no block's bound reaches when the nearest middle is beyond the largest reach (the
        // rounded sums are monotone in their terms, so each block's reach is at most this)
        let reach_max = base + bmax.0 + st * bmax.1;
        if dmin[n] > reach_max * reach_max {
            continue;
        }
        let d2s = &dmid[n * nb..(n + 1) * nb];
        if shared {
            // the poses from the first block whose bound does not clear `t` to the end of the
            // last (those between too: every term computed is exact, and terms beyond the
            // ones that can count change no verdict), their squared distances lowering `d2`
            // (the first and the last such block, found from either end: the blocks between
            // are done whatever their bounds)
            let (d2s, gs, hs) = (&d2s[..nb], &bgrow[..nb], &bhalf[..nb]);
            let within = |i: usize| {
                let reach = base + gs[i] + st * hs[i];
                d2s[i] <= reach * reach
            };
            let Some(fb) = (0..nb).find(|&i| within(i)) else {
                continue;
            };
            let lb = (fb..nb).rev().find(|&i| within(i)).unwrap_or(fb);
            let (a, e) = (blocks[fb].start, blocks[lb].end);
            // (`d2` in use over the ranges' hull: a range's poses outside it written, those
            // inside lowered, any gap between them and it ∞)
            let (poses, centres) = (path, (&ox[..kk], &oy[..kk]));
            if span.0 >= span.1 {
                low = lower_d2::<true>(d2o, a..e, poses, centres);
                span = (a, e);
            } else {
                let (h0, h1) = span;
                if a < h0 {
                    let m = e.min(h0);
                    low = lt_min(low, lower_d2::<true>(d2o, a..m, poses, centres));
                    d2o[m..h0].fill(f64::INFINITY);
                }
                if e > h1 {
                    let m = a.max(h1);
                    d2o[h1..m].fill(f64::INFINITY);
                    low = lt_min(low, lower_d2::<true>(d2o, m..e, poses, centres));
                }
                let (oa, oe) = (a.max(h0), e.min(h1));
                if oa < oe {
                    low = lt_min(low, lower_d2::<false>(d2o, oa..oe, poses, centres));
                }
                span = (h0.min(a), h1.max(e));
            }
            // the range's middle: near the nearest approach, the next rollout's first bound
            low_at = (a + e - 1) / 2;
        } else {
            // the blocks to do, as bits (a branch-free pass), 64 blocks at a time
            for chunk in (0..nb).step_by(64) {
                let top = (chunk + 64).min(nb);
                let mut mask = block_mask(
                    base,
                    st,
                    &bgrow[chunk..top],
                    &bhalf[chunk..top],
                    &d2s[chunk..top],
                );
                while mask != 0 {
                    let bi = chunk + mask.trailing_zeros() as usize;
                    mask &= mask - 1;
                    let b = &blocks[bi];
                    let r = b.start..b.end;
                    let mut blow = f64::INFINITY;
                    let centres = ox[r.clone()].iter().zip(&oy[r.clone()]);
                    for (k, (&cx, &cy)) in r.clone().zip(centres) {
                        let [x, y] = path.at(k);
                        let (dx, dy) = (x - cx, y - cy);
                        let g = (dx * dx + dy * dy).sqrt() - rr - growth[k];
                        gap[k] = lt_min(gap[k], g);
                        blow = lt_min(blow, g);
                    }
                    if blow < low {
                        (low, low_at) = (blow, b.mid);
                    }
                    // the block's smallest term is at most this (growth ≥ 0)
                    low_all = lt_min(low_all, blow);
                }
            }
        }
        // an upper bound on the final minimum (growth ≥ 0 only lowers the terms)
        let bound = if shared { low.sqrt() - rr } else { low };
        // some block's term below the stop: then this, the smallest of them (`√· − rr` is
        // monotone), is below it too; checked once per disc, not per block
        if stops && bound < p.stop_below_m {
            return None;
        }
        u = lt_min(u, bound);
        up = lt_min(up, bound);
        if bound < nearest.0 {
            nearest = (bound, Some((j, low_at)));
        }
    }
    if nearest.1.is_some() {
        *seed = nearest.1;
    }
    if shared {
        // the square roots of the terms that can count: below `t` now (the pass-2 argument
        // with the final bound; a block's growth is largest at its end)
        let t = if u > p.floor_m { u } else { p.floor_m };
        // (the blocks of the poses in the ranges' hull, whole: every range starts and ends
        // at a block's edge)
        let (lo_b, hi_b) = (span.0 / BLOCK_POSES, span.1.div_ceil(BLOCK_POSES));
        let d2b = d2o[..kk].as_chunks::<BLOCK_POSES>().0;
        for (bi, b) in blocks.iter().enumerate().take(hi_b).skip(lo_b) {
            let lim = t + rr0 + b.grow + PRUNE_SLACK_M;
            let lim2 = lim * lim;
            // (none of the block's poses when its smallest does not: most blocks)
            let smallest = match d2b.get(bi) {
                Some(d) => d.iter().fold(f64::INFINITY, |a, &x| lt_min(a, x)),
                None => d2o[b.start..b.end]
                    .iter()
                    .fold(f64::INFINITY, |a, &x| lt_min(a, x)),
            };
            if smallest > lim2 {
                continue;
            }
            for k in b.start..b.end {
                if d2o[k] <= lim2 {
                    let g = d2o[k].sqrt() - rr0 - growth[k];
                    gap[k] = lt_min(gap[k], g);
                    low_all = lt_min(low_all, g);
                }
            }
        }
    }
    *upper = up;
    Some(low_all)
}

/// The blocks (as bits, at most 64) whose bound does not clear the reach: block `i` with
/// middle squared distance `d2[i]`, growth `grow[i]` and largest index distance `half[i]` when
/// `d2[i] ≤ (base + grow[i] + step·half[i])²`.
#[inline(always)]
fn block_mask(base: f64, step: f64, grow: &[f64], half: &[f64], d2: &[f64]) -> u64 {
    let mut mask = 0u64;
    for (i, ((&g, &h), &d)) in grow.iter().zip(half).zip(d2).enumerate().take(64) {
        let reach = base + g + step * h;
        mask |= u64::from(d <= reach * reach) << i;
    }
    mask
}

/// Lowers (`SET`: sets) each `d2[k]`, `k` in `r`, to the squared distance from pose `k` of
/// `path` to centre `k`; returns the smallest of those distances.
#[inline(always)]
fn lower_d2<const SET: bool>(
    d2: &mut [f64],
    r: std::ops::Range<usize>,
    path: &PathForm<'_>,
    centres: (&[f64], &[f64]),
) -> f64 {
    // (each run's part: `path.lo` before the split, `path.hi` from it)
    let s = path.split.clamp(r.start, r.end);
    let (d_lo, d_hi) = d2[r.start..r.end].split_at_mut(s - r.start);
    let lo = if d_lo.is_empty() {
        f64::INFINITY
    } else {
        let c = (&centres.0[r.start..s], &centres.1[r.start..s]);
        lower_run::<SET>(d_lo, &path.lo, r.start, c)
    };
    if d_hi.is_empty() {
        return lo;
    }
    let hi = lower_run::<SET>(
        d_hi,
        &path.hi,
        s - path.split,
        (&centres.0[s..r.end], &centres.1[s..r.end]),
    );
    lt_min(lo, hi)
}

/// [`lower_d2`] for the poses `from, from + 1, …` of one run (as many as `d2` has; two lanes of
/// minima: the compiler's vectors).
#[inline(always)]
fn lower_run<const SET: bool>(
    d2: &mut [f64],
    run: &PoseRun<'_>,
    from: usize,
    centres: (&[f64], &[f64]),
) -> f64 {
    let n = d2.len();
    let (ta, tb) = (&run.a[from..from + n], &run.b[from..from + n]);
    let (cx, cy) = (&centres.0[..n], &centres.1[..n]);
    let ([bx, by], c) = (run.base, run.chord);
    let mut lo = [f64::INFINITY; 2];
    let (d2c, d2r) = d2.as_chunks_mut::<2>();
    let (xc, yc) = (ta.as_chunks::<2>().0, tb.as_chunks::<2>().0);
    let (cxc, cyc) = (cx.as_chunks::<2>().0, cy.as_chunks::<2>().0);
    for ((d, (a, b)), (ox, oy)) in d2c
        .iter_mut()
        .zip(xc.iter().zip(yc))
        .zip(cxc.iter().zip(cyc))
    {
        // (the pose as written elsewhere: base + chord·table)
        let dx: [f64; 2] = std::array::from_fn(|l| (bx + c * a[l]) - ox[l]);
        let dy: [f64; 2] = std::array::from_fn(|l| (by + c * b[l]) - oy[l]);
        let e: [f64; 2] = std::array::from_fn(|l| dx[l] * dx[l] + dy[l] * dy[l]);
        *d = if SET {
            e
        } else {
            std::array::from_fn(|l| lt_min(d[l], e[l]))
        };
        lo = std::array::from_fn(|l| lt_min(lo[l], e[l]));
    }
    if let Some(d) = d2r.first_mut() {
        let k = n - 1;
        let (dx, dy) = ((bx + c * ta[k]) - cx[k], (by + c * tb[k]) - cy[k]);
        let e = dx * dx + dy * dy;
        *d = if SET { e } else { lt_min(*d, e) };
        lo[0] = lt_min(lo[0], e);
    }
    lt_min(lo[0], lo[1])
}

/// The smallest of `xs` (`∞` if empty) for non-NaN values: the value of a fold with
/// [`lt_min`], in four independent lanes (a minimum does not depend on the order; only the
/// sign of a zero could, and no caller tells `-0.0` from `0.0`).
#[inline]
pub fn min_of(xs: &[f64]) -> f64 {
    let mut m = [f64::INFINITY; 4];
    let mut chunks = xs.chunks_exact(4);
    for c in &mut chunks {
        for (a, &x) in m.iter_mut().zip(c) {
            *a = lt_min(*a, x);
        }
    }
    let tail = chunks
        .remainder()
        .iter()
        .fold(f64::INFINITY, |a, &x| lt_min(a, x));
    lt_min(lt_min(lt_min(m[0], m[1]), lt_min(m[2], m[3])), tail)
}

/// `a.max(b)` for non-NaN operands, as one `maxsd`/`maxpd`.
#[inline(always)]
pub fn lt_max(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}

/// `a.min(b)` for non-NaN operands, as one `minsd`/`minpd`.
#[inline(always)]
pub fn lt_min(a: f64, b: f64) -> f64 {
    if a < b { a } else { b }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    /// What a rollout's verdict reads from its gaps: the minimum, the first pose below the
    /// margin and its gap, the first pose at or below the touch gap.
    fn verdict(gap: &[f64], margin: f64, hit: f64) -> (f64, Option<(usize, f64)>, Option<usize>) {
        let low = gap.iter().fold(f64::INFINITY, |a, &g| lt_min(a, g));
        let contact = gap.iter().position(|&g| g < margin).map(|k| (k, gap[k]));
        (low, contact, gap.iter().position(|&g| g <= hit))
    }

    #[test]
    fn a_straight_discs_box_is_its_scan_s_and_its_step_bound_holds() {
        let mut rng = crate::rng_from_seed(4);
        for n in 1..60 {
            let (x, y) = (rng.random_range(-20.0..20.0), rng.random_range(-20.0..20.0));
            let (vx, vy) = (rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let mut discs = Discs::default();
            discs.clear(n);
            for k in 1..=n {
                let t = k as f64 * 0.1;
                discs.x_m.push(x + vx * t);
                discs.y_m.push(y + vy * t);
            }
            // (the same centres closed twice: only their boxes and steps are compared)
            let scanned = discs.finish(0, 0.6, [x, y]);
            let bound = (vx * vx + vy * vy).sqrt() * 0.1 * (1.0 + 1e-9) + 1e-9;
            let straight = discs.finish_straight(0, 0.6, bound);
            assert_eq!(discs.bbox_m[straight], discs.bbox_m[scanned], "{n} poses");
            assert!(discs.step_m[scanned] <= bound, "{n} poses");
            // standing still: a step of 0
            for _ in 0..n {
                discs.x_m.push(x);
                discs.y_m.push(y);
            }
            let still = discs.finish_straight(n, 0.6, 1e-9);
            assert_eq!(discs.bbox_m[still], [x, y, x, y]);
        }
    }

    #[test]
    fn pruned_gaps_give_the_verdict_of_every_term_bit_for_bit() {
        let mut rng = crate::rng_from_seed(11);
        let mut scratch = Scratch::default();
        for trial in 0..400 {
            let kk = rng.random_range(1..60);
            let (margin, hit) = (0.2 - 1e-9, 0.02);
            let growth = if trial % 3 == 0 { 0.05 } else { 0.0 };
            // a robot arc and discs on straight lines around it
            let (mut x, mut y, mut th) = (0.0f64, 0.0f64, rng.random_range(-3.0f64..3.0));
            let (v, w) = (rng.random_range(0.0..0.5), rng.random_range(-0.7..0.7));
            let (mut px, mut py) = (Vec::new(), Vec::new());
            for _ in 0..kk {
                x += v * 0.1 * th.cos();
                y += v * 0.1 * th.sin();
                th += w * 0.1;
                px.push(x);
                py.push(y);
            }
            let mut discs = Discs::default();
            discs.clear(kk);
            let n = rng.random_range(1..12);
            let same = trial % 2 == 0;
            for _ in 0..n {
                let (ox, oy) = (rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
                let (vx, vy) = (rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5));
                let start = discs.x_m.len();
                for k in 1..=kk {
                    discs.x_m.push(ox + vx * 0.1 * k as f64);
                    discs.y_m.push(oy + vy * 0.1 * k as f64);
                }
                let rr = if same {
                    0.6
                } else {
                    rng.random_range(0.3..0.8)
                };
                discs.finish(start, rr, [ox, oy]);
            }
            let cap = 2.0;
            let stat: Vec<f64> = (0..kk).map(|_| rng.random_range(-0.1..cap)).collect();
            // every term, no pruning
            let mut full = stat.clone();
            let mut terms_min = f64::INFINITY;
            for j in 0..n {
                for k in 0..kk {
                    let (dx, dy) = (px[k] - discs.x_m[j * kk + k], py[k] - discs.y_m[j * kk + k]);
                    let g = (dx * dx + dy * dy).sqrt()
                        - discs.reach_m[j]
                        - growth * (k + 1) as f64 * 0.1;
                    full[k] = lt_min(full[k], g);
                    terms_min = lt_min(terms_min, g);
                }
            }
            let bb = px.iter().zip(&py).fold(
                [
                    f64::INFINITY,
                    f64::INFINITY,
                    f64::NEG_INFINITY,
                    f64::NEG_INFINITY,
                ],
                |b, (&x, &y)| [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)],
            );
            let p = GapParams {
                robot_step_m: v * 0.1 * (1.0 + 1e-12) + 1e-12,
                floor_m: lt_max(margin, hit),
                growth_mps: growth,
                bbox_m: bb,
                dt_s: 0.1,
                stop_below_m: f64::NEG_INFINITY,
                gap_min_m: min_of(&stat),
            };
            let rel: Vec<usize> = (0..n).collect();
            let mut gap = stat.clone();
            let path = PathForm::stored(&px, &py);
            let low = lower_gaps(&mut gap, &path, &discs, &rel, &p, &mut scratch);
            assert_eq!(low, Some(min_of(&gap)), "trial {trial}");
            assert_eq!(
                verdict(&gap, margin, hit),
                verdict(&full, margin, hit),
                "trial {trial}"
            );
            assert!(scratch.upper_m() >= terms_min, "trial {trial}");
            // clipped below the static minimum: the smaller of the clip and the exact minimum,
            // the same contact and touch, and still an upper bound on the discs' terms
            let clip = rng.random_range(0.0..cap);
            let mut gap = stat.clone();
            let clipped = GapParams {
                gap_min_m: lt_min(clip, min_of(&stat)),
                ..p
            };
            let low = lower_gaps(&mut gap, &path, &discs, &rel, &clipped, &mut scratch);
            assert_eq!(low, Some(lt_min(clip, min_of(&full))), "trial {trial}");
            let (_, contact, touch) = verdict(&full, margin, hit);
            assert_eq!(verdict(&gap, margin, hit).1, contact, "trial {trial}");
            assert_eq!(verdict(&gap, margin, hit).2, touch, "trial {trial}");
            assert!(scratch.upper_m() >= terms_min, "trial {trial}");
            // stopping early: only when some pose is in contact
            let mut gap = stat.clone();
            let stop = GapParams {
                stop_below_m: margin,
                ..p
            };
            match lower_gaps(&mut gap, &path, &discs, &rel, &stop, &mut scratch) {
                None => assert!(full.iter().any(|&g| g < margin), "trial {trial}"),
                Some(low) => {
                    assert_eq!(low, min_of(&gap), "trial {trial}");
                    assert_eq!(verdict(&gap, margin, hit), verdict(&full, margin, hit));
                }
            }
        }
    }
}
