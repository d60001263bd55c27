//! The clearance gate's extension of every rollout past its end (the robot continuing its arc
//! at the candidate's command), computed once per cycle.
//!
//! Each extension pose lies on the rollout's exact arc continued, in the chord form of
//! [`crate::local::RobotState::advanced`]: the chord headings (and so their sines and cosines)
//! depend on the yaw rate and the end heading only, which every candidate sharing a yaw rate
//! shares, so they and their prefix sums are computed once per distinct yaw rate (a window has
//! ~40) instead of once per candidate (~450), and each candidate's pose `k` is its end plus its
//! own chord length times the `k`-th prefix sum — the form of [`crate::local::Rollouts`], read
//! as a formula where the gate needs a pose ([`Extension::path`]), not stored — with its
//! bounding box from the smallest and largest prefix sums. As in the rollouts, the sines and
//! cosines are advanced by a rotation by `ω·dt` rather than recomputed per pose; the poses are
//! within a few ulps of `RobotState::advanced`'s step after step (one `sin_cos` per pose was a
//! tenth of a fleet step; a running sum per candidate, with a branch per extreme, a tenth of what
//! was left).

use crate::local::pose_form::{PathForm, PoseRun};
use crate::local::rollout::{Rollouts, box_at, extend};

/// Extension poses of every rollout of one cycle (`poses_per` per rollout, as a formula:
/// [`Extension::path`]), and the rollouts grouped by yaw rate.
#[derive(Debug, Clone, Default)]
pub struct Extension {
    poses_per: usize,
    /// The rollouts' poses after the first (`poses − 1` each), which lead each path.
    lead: usize,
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
    /// Emptied member lists of groups no longer in use, kept for their allocations.
    spare: Vec<Vec<usize>>,
    /// Per group: the prefix sums `Σ_{i≤k} cos φ_i`, `Σ_{i≤k} sin φ_i` of the extension's chord
    /// headings `φ_i`, `poses_per` each (grown only: every group in use is written in full).
    cos: Vec<f64>,
    sin: Vec<f64>,
    /// Per rollout: the extension's chord length per step, `v·dt·sinc(ω·dt/2)`, m.
    chord_m: Vec<f64>,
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
        self.lead = ro.poses().saturating_sub(1);
        self.bbox_m.clear();
        self.bbox_m.extend_from_slice(&ro.bbox_m);
        self.chord_m.clear();
        self.chord_m.resize(n, 0.0);
        self.group(ro);
        let pp = poses_per;
        if self.cos.len() < self.groups.len() * pp {
            self.cos.resize(self.groups.len() * pp, 0.0);
            self.sin.resize(self.groups.len() * pp, 0.0);
        }
        for (g, members) in self.groups.iter().enumerate() {
            if poses_per == 0 {
                break;
            }
            // RobotState::advanced's chord headings θ_end + ω·dt/2 + i·ω·dt, once per group, and
            // the prefix sums of their cosines and sines with their smallest and largest
            let c0 = members[0];
            let (w, th) = (ro.omega_rps[c0], ro.theta_end_rad[c0]);
            let half = 0.5 * w * dt;
            let cs = &mut self.cos[g * pp..(g + 1) * pp];
            let ss = &mut self.sin[g * pp..(g + 1) * pp];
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
                // (the poses `e + chord·a` are read where needed, `Extension::path`)
                let chord = ro.v_mps[c] * dt * sc;
                self.chord_m[c] = chord;
                // rounding is monotone: the extremes of e + chord·a are e + chord·(extreme a)
                // (swapped when the chord is negative), the same values as a scan of the poses
                let e = box_at(ro.end(c), chord, ext);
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

    /// Rollout `c`'s path of `ro` (the rollouts this was computed for): its poses after the
    /// first, then its extension poses (from [`PathForm::split`] on), as a formula.
    #[inline(always)]
    pub fn path<'a>(&'a self, ro: &'a Rollouts, c: usize) -> PathForm<'a> {
        let (g, pp) = (self.group_of[c], self.poses_per);
        let (a, b) = if pp == 0 {
            (&[][..], &[][..])
        } else {
            (
                &self.cos[g * pp..(g + 1) * pp],
                &self.sin[g * pp..(g + 1) * pp],
            )
        };
        PathForm {
            lo: ro.pose_run(c),
            hi: PoseRun {
                a,
                b,
                base: ro.end(c),
                chord: self.chord_m[c],
            },
            split: self.lead,
        }
    }
}
