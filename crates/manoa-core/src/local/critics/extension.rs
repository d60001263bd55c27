//! The clearance gate's extension of every rollout past its end (the robot continuing its arc
//! at the candidate's command), computed once per cycle.
//!
//! Each extension pose lies on the rollout's exact arc continued, in the chord form of
//! [`crate::local::RobotState::advanced`]: the chord headings (and so their sines and cosines)
//! depend on the yaw rate and the end heading only, which every candidate sharing a yaw rate
//! shares, so they and their prefix sums are computed once per distinct yaw rate (a window has
//! ~40) instead of once per candidate (~450), and each candidate's pose `k` is its end plus its
//! own chord length times the `k`-th prefix sum — the form of [`crate::local::Rollouts`] — with
//! its bounding box from the smallest and largest prefix sums. As in the rollouts, the sines and
//! cosines are advanced by a rotation by `ω·dt` rather than recomputed per pose; the poses are
//! within a few ulps of `RobotState::advanced`'s step after step (one `sin_cos` per pose was a
//! tenth of a fleet step; a running sum per candidate, with a branch per extreme, a tenth of what
//! was left).

use crate::local::rollout::{Rollouts, box_at, extend};

/// Extension poses of every rollout of one cycle (struct of arrays, `poses_per` per rollout, each
/// after a copy of its rollout's poses but the first), and the rollouts grouped by yaw rate.
#[derive(Debug, Clone, Default)]
pub struct Extension {
    poses_per: usize,
    /// The rollouts' poses after the first (`poses − 1` each), which lead each path.
    lead: usize,
    /// Each rollout's path: its poses after the first, then its extension poses (`lead +
    /// poses_per`), so that a critic reads them as one slice without copying them together.
    stride: usize,
    /// x of rollout `c`'s path pose `k` at `c · stride + k` (its extension pose `k` at
    /// `c · stride + lead + k`), m.
    pub x_m: Vec<f64>,
    /// y, same layout as `x_m`, m.
    pub y_m: Vec<f64>,
    /// Bounding box `[x_min, y_min, x_max, y_max]` of each rollout's poses and its extension, m.
    pub bbox_m: Vec<[f64; 4]>,
    /// The bounding box of all of them, m.
    pub all_m: [f64; 4],
    /// Each rollout's group: the rollouts of one `(ω, θ_end)`, the same arc at other speeds.
    pub group_of: Vec<usize>,
    /// Each group's rollouts, ascending.
    pub groups: Vec<Vec<usize>>,
    /// The bounding box of each group's `bbox_m`, m.
    pub group_bbox_m: Vec<[f64; 4]>,
    /// Per group (scratch): the prefix sums `Σ_{i≤k} cos φ_i`, `Σ_{i≤k} sin φ_i` of the
    /// extension's chord headings `φ_i`, `poses_per` each.
    /// Emptied member lists of groups no longer in use, kept for their allocations.
    spare: Vec<Vec<usize>>,
    cos: Vec<f64>,
    sin: Vec<f64>,
}

/// The empty box (the identity of [`union`]).
const EMPTY: [f64; 4] = [
    f64::INFINITY,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NEG_INFINITY,
];

/// The bounding box of two boxes `[x_min, y_min, x_max, y_max]`.
fn union(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0].min(b[0]),
        a[1].min(b[1]),
        a[2].max(b[2]),
        a[3].max(b[3]),
    ]
}

impl Extension {
    /// Recomputes the groups and the `poses_per` extension poses of every rollout of `ro` (none
    /// if 0).
    pub fn compute(&mut self, ro: &Rollouts, poses_per: usize) {
        let n = ro.len();
        let dt = ro.dt_s();
        self.poses_per = poses_per;
        let lead = ro.poses().saturating_sub(1);
        let stride = lead + poses_per;
        (self.lead, self.stride) = (lead, stride);
        // (grown only: the coarse and the fine stage alternate sizes, and a resize up refills)
        if self.x_m.len() < n * stride {
            self.x_m.resize(n * stride, 0.0);
            self.y_m.resize(n * stride, 0.0);
        }
        // each path's lead: the rollout's poses after the first, written here
        for c in 0..n {
            let at = c * stride;
            let (xs, ys) = (&mut self.x_m[at..at + lead], &mut self.y_m[at..at + lead]);
            ro.poses_into(c, 1, xs, ys);
        }
        self.bbox_m.clear();
        self.bbox_m.extend_from_slice(&ro.bbox_m);
        self.group(ro);
        for (g, members) in self.groups.iter().enumerate() {
            if poses_per == 0 {
                break;
            }
            // RobotState::advanced's chord headings θ_end + ω·dt/2 + i·ω·dt, once per group, and
            // the prefix sums of their cosines and sines with their smallest and largest
            let c0 = members[0];
            let (w, th) = (ro.omega_rps[c0], ro.theta_end_rad[c0]);
            let half = 0.5 * w * dt;
            self.cos.resize(poses_per, 0.0);
            self.sin.resize(poses_per, 0.0);
            let (cs, ss) = (&mut self.cos[..poses_per], &mut self.sin[..poses_per]);
            let (mut s, mut co) = (th + half).sin_cos();
            // (the rollouts' own `sinc(ω·dt/2)` and rotation by `ω·dt`: the same values)
            let (sc, (sr, cr)) = ro.slot_tables(g);
            let (mut ax, mut ay) = (0.0, 0.0);
            let mut ext = [
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ];
            for (c, s_) in cs.iter_mut().zip(ss.iter_mut()) {
                ax += co;
                ay += s;
                *c = ax;
                *s_ = ay;
                ext = extend(ext, ax, ay);
                let s2 = s * cr + co * sr;
                co = co * cr - s * sr;
                s = s2;
            }
            for &c in members {
                let chord = ro.v_mps[c] * dt * sc;
                let e = ro.end(c);
                let xs = &mut self.x_m[c * stride + lead..(c + 1) * stride];
                let ys = &mut self.y_m[c * stride + lead..(c + 1) * stride];
                for (xo, &a) in xs.iter_mut().zip(&self.cos) {
                    *xo = e[0] + chord * a;
                }
                for (yo, &a) in ys.iter_mut().zip(&self.sin) {
                    *yo = e[1] + chord * a;
                }
                // rounding is monotone: the extremes of e + chord·a are e + chord·(extreme a)
                // (swapped when the chord is negative), the same values as a scan of the poses
                let e = box_at(e, chord, ext);
                let b = ro.bbox_m[c];
                self.bbox_m[c] = [
                    b[0].min(e[0]),
                    b[1].min(e[1]),
                    b[2].max(e[2]),
                    b[3].max(e[3]),
                ];
            }
        }
        self.all_m = self.bbox_m.iter().fold(EMPTY, |a, &b| union(a, b));
        self.group_bbox_m.clear();
        self.group_bbox_m.resize(self.groups.len(), EMPTY);
        for (c, &g) in self.group_of.iter().enumerate() {
            self.group_bbox_m[g] = union(self.group_bbox_m[g], self.bbox_m[c]);
        }
    }

    /// Groups the rollouts by `(ω, θ_end)`: by the rollouts' yaw-rate slots (one `ω` bit for
    /// bit, so one end heading, `θ0 + ω·Δt`), numbered as they are.
    fn group(&mut self, ro: &Rollouts) {
        self.group_of.clear();
        for g in &mut self.groups {
            g.clear();
        }
        let groups = ro.slots();
        while self.groups.len() < groups {
            let list = self.spare.pop().unwrap_or_default();
            self.groups.push(list);
        }
        self.spare.extend(self.groups.drain(groups..));
        for c in 0..ro.len() {
            let g = ro.slot_of(c);
            self.groups[g].push(c);
            self.group_of.push(g);
        }
    }

    /// Extension x coordinates of rollout `c`, m.
    pub fn xs(&self, c: usize) -> &[f64] {
        &self.x_m[c * self.stride + self.lead..(c + 1) * self.stride]
    }

    /// Extension y coordinates of rollout `c`, m.
    pub fn ys(&self, c: usize) -> &[f64] {
        &self.y_m[c * self.stride + self.lead..(c + 1) * self.stride]
    }

    /// Rollout `c`'s path x coordinates: its poses after the first, then its extension, m.
    pub fn path_xs(&self, c: usize) -> &[f64] {
        &self.x_m[c * self.stride..(c + 1) * self.stride]
    }

    /// Rollout `c`'s path y coordinates: its poses after the first, then its extension, m.
    pub fn path_ys(&self, c: usize) -> &[f64] {
        &self.y_m[c * self.stride..(c + 1) * self.stride]
    }
}
