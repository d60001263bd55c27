//! The clearance gate's extension of every rollout past its end (the robot continuing its arc
//! at the candidate's command), computed once per cycle.
//!
//! Each extension pose is the one [`RobotState::advanced`] gives, step after step, from the
//! rollout's end — bit for bit: the chord headings (and so their sines and cosines) depend on the
//! yaw rate and the end heading only, which every candidate sharing a yaw rate shares, so they
//! are computed once per distinct yaw rate (a window has ~40) instead of once per candidate
//! (~450), and each candidate only adds its own chord length times them.

use crate::local::robot::{sinc, wrap_angle};
use crate::local::rollout::Rollouts;

/// Extension poses of every rollout of one cycle (struct of arrays, `poses_per` per rollout).
#[derive(Debug, Clone, Default)]
pub struct Extension {
    poses_per: usize,
    /// x of extension pose `k` of rollout `c` at `c · poses_per + k`, m.
    pub x_m: Vec<f64>,
    /// y, same layout as `x_m`, m.
    pub y_m: Vec<f64>,
    /// Bounding box `[x_min, y_min, x_max, y_max]` of each rollout's poses and its extension, m.
    pub bbox_m: Vec<[f64; 4]>,
    /// Per distinct `(ω, θ_end)` (scratch): their bits, and the cosines and sines of the
    /// extension's chord headings, `poses_per` each.
    keys: Vec<(u64, u64)>,
    cos: Vec<f64>,
    sin: Vec<f64>,
}

impl Extension {
    /// Recomputes the `poses_per` extension poses of every rollout of `ro` (none if 0).
    pub fn compute(&mut self, ro: &Rollouts, poses_per: usize) {
        let n = ro.len();
        let dt = ro.dt_s();
        self.poses_per = poses_per;
        self.x_m.resize(n * poses_per, 0.0);
        self.y_m.resize(n * poses_per, 0.0);
        self.bbox_m.clear();
        self.bbox_m.extend_from_slice(&ro.bbox_m);
        if poses_per == 0 {
            return;
        }
        self.keys.clear();
        self.cos.clear();
        self.sin.clear();
        let mut hint = 0;
        for c in 0..n {
            let (w, th) = (ro.omega_rps[c], ro.theta_end_rad[c]);
            let key = (w.to_bits(), th.to_bits());
            let slot = if self.keys.get(hint) == Some(&key) {
                hint
            } else if let Some(s) = self.keys.iter().position(|k| *k == key) {
                s
            } else {
                // RobotState::advanced's headings: θ_end first (unwrapped), then wrapped
                let half = 0.5 * w * dt;
                let mut theta = th;
                for _ in 0..poses_per {
                    let (s, co) = (theta + half).sin_cos();
                    self.cos.push(co);
                    self.sin.push(s);
                    theta = wrap_angle(theta + w * dt);
                }
                self.keys.push(key);
                self.keys.len() - 1
            };
            hint = slot + 1;
            let half = 0.5 * w * dt;
            let chord = ro.v_mps[c] * dt * sinc(half);
            let e = ro.end(c);
            let (mut x, mut y) = (e[0], e[1]);
            let mut bb = ro.bbox_m[c];
            let (cs, ss) = (
                &self.cos[slot * poses_per..(slot + 1) * poses_per],
                &self.sin[slot * poses_per..(slot + 1) * poses_per],
            );
            let xs = &mut self.x_m[c * poses_per..(c + 1) * poses_per];
            let ys = &mut self.y_m[c * poses_per..(c + 1) * poses_per];
            for k in 0..poses_per {
                x += chord * cs[k];
                y += chord * ss[k];
                xs[k] = x;
                ys[k] = y;
                bb = [bb[0].min(x), bb[1].min(y), bb[2].max(x), bb[3].max(y)];
            }
            self.bbox_m[c] = bb;
        }
    }

    /// Extension x coordinates of rollout `c`, m.
    pub fn xs(&self, c: usize) -> &[f64] {
        &self.x_m[c * self.poses_per..(c + 1) * self.poses_per]
    }

    /// Extension y coordinates of rollout `c`, m.
    pub fn ys(&self, c: usize) -> &[f64] {
        &self.y_m[c * self.poses_per..(c + 1) * self.poses_per]
    }
}
