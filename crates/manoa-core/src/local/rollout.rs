//! Rollouts: every candidate `(v, ω)` driven at constant command over the prediction time,
//! stored in flat, reusable buffers (struct of arrays).
//!
//! Each rollout has `steps + 1` poses, the current pose first, spaced `dt_s` apart, on the
//! **exact** unicycle arc (the chord form of [`RobotState::advanced`], with the heading's
//! sine and cosine advanced by a rotation instead of recomputed per pose, once per distinct
//! yaw rate and shared by every speed).

use super::robot::{RobotState, sinc};

/// All rollouts of one control cycle (struct of arrays). Buffers are reused between cycles.
#[derive(Debug, Clone, Default)]
pub struct Rollouts {
    poses: usize,
    dt_s: f64,
    /// Linear speed of each candidate, m/s.
    pub v_mps: Vec<f64>,
    /// Yaw rate of each candidate, rad/s.
    pub omega_rps: Vec<f64>,
    /// The largest `|speed|` along each rollout, m/s: `|v|` at constant command; a ramped
    /// rollout ([`Rollouts::generate_ramped`]) starts at the robot's speed.
    pub peak_speed_mps: Vec<f64>,
    /// x of every pose, m: candidate `c`'s pose `k` at `c · poses + k`.
    pub x_m: Vec<f64>,
    /// y of every pose, m (same layout as `x_m`).
    pub y_m: Vec<f64>,
    /// Heading at the rollout's end (unwrapped: `θ0 + ω·Δt`), rad.
    pub theta_end_rad: Vec<f64>,
    /// Axis-aligned bounding box `[x_min, y_min, x_max, y_max]` of each rollout's poses, m.
    pub bbox_m: Vec<[f64; 4]>,
    /// Per distinct yaw rate (scratch): `ω`, and the prefix sums `Σ_{i<k} cos φ_i`,
    /// `Σ_{i<k} sin φ_i` of the chord headings `φ_i = θ0 + ω·dt/2 + i·ω·dt`, `poses` each.
    tab_w: Vec<f64>,
    /// Per distinct yaw rate (scratch): `sinc(ω·dt/2)`.
    tab_sinc: Vec<f64>,
    /// Per distinct yaw rate (scratch): the poses of the smallest and largest prefix sums
    /// `[argmin Σcos, argmax Σcos, argmin Σsin, argmax Σsin]` — where every candidate of that
    /// yaw rate has its bounding box (`x0 + chord·a` is monotone in `a`).
    tab_ext: Vec<[usize; 4]>,
    tab_c: Vec<f64>,
    tab_s: Vec<f64>,
}

impl Rollouts {
    /// Recomputes all rollouts from `state` for the candidates `cmds`, `steps` steps of `dt_s`.
    ///
    /// ```
    /// use manoa_core::local::{Rollouts, RobotState};
    /// let mut r = Rollouts::default();
    /// r.generate(&RobotState::at_rest(0.0, 0.0, 0.0), &[(1.0, 0.0)], 30, 0.1);
    /// assert_eq!(r.poses(), 31);
    /// assert!((r.end(0)[0] - 3.0).abs() < 1e-12);
    /// ```
    pub fn generate(&mut self, state: &RobotState, cmds: &[(f64, f64)], steps: usize, dt_s: f64) {
        let p = self.reset(cmds.len(), steps, dt_s);
        let t_total = steps as f64 * dt_s;
        // The headings along an arc depend on ω only, so every candidate sharing ω (the
        // window is v outer, ω inner) reuses the same prefix sums of chord directions:
        // pose k = x0 + chord(v, ω) · Σ_{i<k} (cos φ_i, sin φ_i).
        self.tab_w.clear();
        self.tab_sinc.clear();
        self.tab_ext.clear();
        self.tab_c.clear();
        self.tab_s.clear();
        let mut hint = 0;
        let (x0, y0) = (state.x_m, state.y_m);
        for (c, &(v, w)) in cmds.iter().enumerate() {
            self.v_mps.push(v);
            self.omega_rps.push(w);
            self.peak_speed_mps.push(v.abs());
            self.theta_end_rad.push(state.theta_rad + w * t_total);
            let same = |k: usize| {
                self.tab_w
                    .get(k)
                    .is_some_and(|t| t.to_bits() == w.to_bits())
            };
            let slot = if same(hint) {
                hint
            } else if same(0) {
                0
            } else {
                let half = 0.5 * w * dt_s;
                let (mut s, mut co) = (state.theta_rad + half).sin_cos();
                let (sr, cr) = (w * dt_s).sin_cos();
                let (mut ax, mut ay) = (0.0, 0.0);
                self.tab_w.push(w);
                self.tab_sinc.push(sinc(0.5 * w * dt_s));
                let k = self.tab_w.len() - 1;
                self.tab_c.resize((k + 1) * p, 0.0);
                self.tab_s.resize((k + 1) * p, 0.0);
                let tc = &mut self.tab_c[k * p..];
                let ts = &mut self.tab_s[k * p..];
                // the first smallest and largest prefix sums, as the scan goes (the sums
                // start at 0 at pose 0)
                let mut ext = Extremes::starting(0.0, 0.0, 0);
                for i in 1..p {
                    ax += co;
                    ay += s;
                    tc[i] = ax;
                    ts[i] = ay;
                    ext.see(ax, ay, i);
                    let s2 = s * cr + co * sr;
                    co = co * cr - s * sr;
                    s = s2;
                }
                tc[0] = 0.0;
                ts[0] = 0.0;
                self.tab_ext.push(ext.at(true));
                k
            };
            hint = slot + 1;
            let chord = v * dt_s * self.tab_sinc[slot];
            let cs = &self.tab_c[slot * p..(slot + 1) * p];
            let ss = &self.tab_s[slot * p..(slot + 1) * p];
            let xs = &mut self.x_m[c * p..(c + 1) * p];
            let ys = &mut self.y_m[c * p..(c + 1) * p];
            for (x, &a) in xs.iter_mut().zip(cs) {
                *x = x0 + chord * a;
            }
            for (y, &a) in ys.iter_mut().zip(ss) {
                *y = y0 + chord * a;
            }
            // rounding is monotone: the extremes of x0 + chord·a lie at a's (swapped when the
            // chord is negative), the same values as a scan of the poses
            let [i0, i1, j0, j1] = Extremes::swapped(self.tab_ext[slot], chord >= 0.0);
            self.bbox_m.push([xs[i0], ys[j0], xs[i1], ys[j1]]);
        }
    }

    /// Like [`Rollouts::generate`], but each candidate `(v, ω)` is a *target*: the speed ramps
    /// from the robot's `state.v_mps` toward `v` by at most `accel_mps2 · dt_s` per step (the
    /// robot's acceleration limit), the yaw rate is `ω` from the first step (a yaw acceleration
    /// of ~200°/s² reaches any window's yaw rate within one or two steps). A target within one
    /// step of the current speed is reached at the first step: the constant-command rollout.
    /// Each pose is [`RobotState::advanced`]'s chord step at that step's speed.
    ///
    /// ```
    /// use manoa_core::local::{Rollouts, RobotState};
    /// let mut r = Rollouts::default();
    /// r.generate_ramped(&RobotState::at_rest(0.0, 0.0, 0.0), &[(0.5, 0.0)], 30, 0.1, 0.5);
    /// // 1 s of ramp (0.25 m) then 2 s at 0.5 m/s, less the first step's lag
    /// assert!((r.end(0)[0] - 1.275).abs() < 1e-9);
    /// ```
    pub fn generate_ramped(
        &mut self,
        state: &RobotState,
        cmds: &[(f64, f64)],
        steps: usize,
        dt_s: f64,
        accel_mps2: f64,
    ) {
        let p = self.reset(cmds.len(), steps, dt_s);
        let t_total = steps as f64 * dt_s;
        let dv = accel_mps2.max(0.0) * dt_s;
        let v0 = state.v_mps;
        for (c, &(v, w)) in cmds.iter().enumerate() {
            self.v_mps.push(v);
            self.omega_rps.push(w);
            self.peak_speed_mps.push(v.abs().max(v0.abs()));
            self.theta_end_rad.push(state.theta_rad + w * t_total);
            let sc = sinc(0.5 * w * dt_s) * dt_s;
            let (mut s, mut co) = (state.theta_rad + 0.5 * w * dt_s).sin_cos();
            let (sr, cr) = (w * dt_s).sin_cos();
            let (mut x, mut y) = (state.x_m, state.y_m);
            let mut speed = v0;
            let xs = &mut self.x_m[c * p..(c + 1) * p];
            let ys = &mut self.y_m[c * p..(c + 1) * p];
            xs[0] = x;
            ys[0] = y;
            let mut bb = [x, y, x, y];
            for k in 1..p {
                speed += (v - speed).clamp(-dv, dv);
                x += speed * sc * co;
                y += speed * sc * s;
                xs[k] = x;
                ys[k] = y;
                bb = [bb[0].min(x), bb[1].min(y), bb[2].max(x), bb[3].max(y)];
                let s2 = s * cr + co * sr;
                co = co * cr - s * sr;
                s = s2;
            }
            self.bbox_m.push(bb);
        }
    }

    /// Empties the per-candidate buffers and sizes the poses for `n` candidates of `steps`
    /// steps of `dt_s`; returns the poses per rollout.
    fn reset(&mut self, n: usize, steps: usize, dt_s: f64) -> usize {
        let p = steps + 1;
        self.poses = p;
        self.dt_s = dt_s;
        self.v_mps.clear();
        self.omega_rps.clear();
        self.peak_speed_mps.clear();
        self.theta_end_rad.clear();
        self.bbox_m.clear();
        self.x_m.resize(n * p, 0.0);
        self.y_m.resize(n * p, 0.0);
        p
    }

    /// Number of candidates.
    pub fn len(&self) -> usize {
        self.v_mps.len()
    }

    /// Whether there are no candidates.
    pub fn is_empty(&self) -> bool {
        self.v_mps.is_empty()
    }

    /// Poses per rollout (`steps + 1`).
    pub fn poses(&self) -> usize {
        self.poses
    }

    /// Time between poses, s.
    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Duration of a rollout `Δt`, s.
    pub fn horizon_s(&self) -> f64 {
        (self.poses.saturating_sub(1)) as f64 * self.dt_s
    }

    /// Candidate `c`'s x coordinates (m), one per pose.
    pub fn xs(&self, c: usize) -> &[f64] {
        &self.x_m[c * self.poses..(c + 1) * self.poses]
    }

    /// Candidate `c`'s y coordinates (m), one per pose.
    pub fn ys(&self, c: usize) -> &[f64] {
        &self.y_m[c * self.poses..(c + 1) * self.poses]
    }

    /// End point `x_end` of candidate `c`, m.
    pub fn end(&self, c: usize) -> [f64; 2] {
        let i = (c + 1) * self.poses - 1;
        [self.x_m[i], self.y_m[i]]
    }
}

/// The first smallest and largest of two running sequences (a scan's prefix sums) and where
/// they are, found without branches (the comparisons of prefix sums of sines and cosines are
/// unpredictable: as branches they were a fifth of the extension's time).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Extremes {
    lo: [f64; 2],
    hi: [f64; 2],
    at_lo: [usize; 2],
    at_hi: [usize; 2],
}

impl Default for Extremes {
    /// Nothing seen yet.
    fn default() -> Self {
        Extremes {
            lo: [f64::INFINITY; 2],
            hi: [f64::NEG_INFINITY; 2],
            at_lo: [0; 2],
            at_hi: [0; 2],
        }
    }
}

impl Extremes {
    /// Having seen `(a, b)` at `i`.
    pub(crate) fn starting(a: f64, b: f64, i: usize) -> Self {
        Extremes {
            lo: [a, b],
            hi: [a, b],
            at_lo: [i; 2],
            at_hi: [i; 2],
        }
    }

    /// Sees `(a, b)` at `i` (after every earlier index): a strictly smaller or larger value
    /// moves the extreme, so each is the first.
    #[inline(always)]
    pub(crate) fn see(&mut self, a: f64, b: f64, i: usize) {
        for (k, x) in [a, b].into_iter().enumerate() {
            let lt = x < self.lo[k];
            let gt = x > self.hi[k];
            self.lo[k] = if lt { x } else { self.lo[k] };
            self.at_lo[k] = if lt { i } else { self.at_lo[k] };
            self.hi[k] = if gt { x } else { self.hi[k] };
            self.at_hi[k] = if gt { i } else { self.at_hi[k] };
        }
    }

    /// `[argmin a, argmax a, argmin b, argmax b]`, or, when `!up` (a negative factor turns
    /// them round), `[argmax a, argmin a, argmax b, argmin b]`.
    pub(crate) fn at(&self, up: bool) -> [usize; 4] {
        Self::swapped(
            [self.at_lo[0], self.at_hi[0], self.at_lo[1], self.at_hi[1]],
            up,
        )
    }

    /// `e` as given when `up`, else each pair swapped.
    #[inline]
    pub(crate) fn swapped(e: [usize; 4], up: bool) -> [usize; 4] {
        if up { e } else { [e[1], e[0], e[3], e[2]] }
    }
}
