//! Rollouts: every candidate `(v, ω)` driven at constant command over the prediction time,
//! stored in flat, reusable buffers (struct of arrays).
//!
//! Each rollout has `steps + 1` poses, the current pose first, spaced `dt_s` apart, on the
//! **exact** unicycle arc (the chord form of [`RobotState::advanced`], with the heading's
//! sine and cosine advanced by a rotation instead of recomputed per pose, once per distinct
//! yaw rate and shared by every speed).
//!
//! A constant-command rollout's poses are not stored: pose `k` is `x0 + chord · (Σcos, Σsin)_k`
//! from its yaw rate's prefix sums, computed where a critic reads them ([`Rollouts::pose_run`],
//! the formula; the clearance gate reads a few blocks of each path) or written where it wants
//! them ([`Rollouts::poses_into`]); the ends are kept. A ramped rollout's poses are stored.

use super::pose_form::PoseRun;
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
    /// Ramped rollouts only ([`Rollouts::generate_ramped`]): x of every pose, m, candidate
    /// `c`'s pose `k` at `c · poses + k`.
    x_m: Vec<f64>,
    /// Ramped rollouts only: y of every pose, m (same layout as `x_m`).
    y_m: Vec<f64>,
    /// Whether the rollouts are ramped (their poses stored), else at constant command.
    ramped: bool,
    /// The first pose of every rollout (the robot's position), m.
    origin_m: [f64; 2],
    /// Constant command: each candidate's chord length per step, `v·dt·sinc(ω·dt/2)`, m.
    chord_m: Vec<f64>,
    /// Each candidate's last pose, m.
    end_m: Vec<[f64; 2]>,
    /// Heading at the rollout's end (unwrapped: `θ0 + ω·Δt`), rad.
    pub theta_end_rad: Vec<f64>,
    /// Axis-aligned bounding box `[x_min, y_min, x_max, y_max]` of each rollout's poses, m.
    pub bbox_m: Vec<[f64; 4]>,
    /// Per distinct yaw rate (scratch): `ω`, and the prefix sums `Σ_{i<k} cos φ_i`,
    /// `Σ_{i<k} sin φ_i` of the chord headings `φ_i = θ0 + ω·dt/2 + i·ω·dt`, `poses` each.
    tab_w: Vec<f64>,
    /// Per distinct yaw rate: `sinc(ω·dt/2)`.
    tab_sinc: Vec<f64>,
    /// Per distinct yaw rate: `(sin, cos)` of `ω·dt`, the rotation of one step.
    tab_rot: Vec<(f64, f64)>,
    /// Each candidate's distinct yaw rate (its slot in the per-yaw-rate tables, numbered in
    /// the order the candidates first use them).
    slot_of: Vec<usize>,
    /// Per distinct yaw rate (scratch): the smallest and largest prefix sums
    /// `[min Σcos, max Σcos, min Σsin, max Σsin]`, from which every candidate of that yaw rate has
    /// its bounding box (`x0 + chord·a` is monotone in `a`).
    tab_ext: Vec<[f64; 4]>,
    /// The prefix sums of the distinct yaw rates, `poses` each (grown only: every slot in use is
    /// written in full).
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
        let p = self.reset(cmds.len(), steps, dt_s, state);
        let t_total = steps as f64 * dt_s;
        // The headings along an arc depend on ω only, so every candidate sharing ω (the
        // window is v outer, ω inner) reuses the same prefix sums of chord directions:
        // pose k = x0 + chord(v, ω) · Σ_{i<k} (cos φ_i, sin φ_i).
        self.tab_ext.clear();
        let mut hint = 0;
        let (x0, y0) = (state.x_m, state.y_m);
        // the per-candidate columns in passes of their own (loops the compiler vectorizes,
        // where a push each per candidate checked the capacity four times)
        self.v_mps.extend(cmds.iter().map(|c| c.0));
        self.omega_rps.extend(cmds.iter().map(|c| c.1));
        self.peak_speed_mps.extend(cmds.iter().map(|c| c.0.abs()));
        (self.theta_end_rad).extend(cmds.iter().map(|c| state.theta_rad + c.1 * t_total));
        for (c, &(v, w)) in cmds.iter().enumerate() {
            let (slot, new) = self.slot(w, hint, dt_s);
            self.slot_of[c] = slot;
            if new {
                let half = 0.5 * w * dt_s;
                let (mut s, mut co) = (state.theta_rad + half).sin_cos();
                let (sr, cr) = self.tab_rot[slot];
                let (mut ax, mut ay) = (0.0, 0.0);
                let k = slot;
                // (grown only, no fill: the slot is written in full below)
                if self.tab_c.len() < (k + 1) * p {
                    self.tab_c.resize((k + 1) * p, 0.0);
                    self.tab_s.resize((k + 1) * p, 0.0);
                }
                let tc = &mut self.tab_c[k * p..(k + 1) * p];
                let ts = &mut self.tab_s[k * p..(k + 1) * p];
                tc[0] = 0.0;
                ts[0] = 0.0;
                // the smallest and largest prefix sums, as the scan goes (the sums start at 0 at
                // pose 0; the values only: one `minsd`/`maxsd` each, where the poses of the
                // extremes cost a compare and two selects)
                let mut ext = [0.0f64; 4];
                for (c, s_) in tc[1..].iter_mut().zip(&mut ts[1..]) {
                    ax += co;
                    ay += s;
                    *c = ax;
                    *s_ = ay;
                    ext = extend(ext, ax, ay);
                    let s2 = s * cr + co * sr;
                    co = co * cr - s * sr;
                    s = s2;
                }
                self.tab_ext.push(ext);
            }
            hint = slot + 1;
            let chord = v * dt_s * self.tab_sinc[slot];
            self.chord_m.push(chord);
            // (the last pose, as `poses_into` writes it)
            let last = (slot + 1) * p - 1;
            (self.end_m).push([x0 + chord * self.tab_c[last], y0 + chord * self.tab_s[last]]);
            // rounding is monotone: the extremes of x0 + chord·a are x0 + chord·(extreme a)
            // (swapped when the chord is negative), the same arithmetic as the pose there, so the
            // same values as a scan of the poses
            self.bbox_m
                .push(box_at([x0, y0], chord, self.tab_ext[slot]));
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
        let p = self.reset(cmds.len(), steps, dt_s, state);
        self.ramped = true;
        self.x_m.resize(cmds.len() * p, 0.0);
        self.y_m.resize(cmds.len() * p, 0.0);
        let t_total = steps as f64 * dt_s;
        let dv = accel_mps2.max(0.0) * dt_s;
        let v0 = state.v_mps;
        let mut hint = 0;
        for (c, &(v, w)) in cmds.iter().enumerate() {
            self.v_mps.push(v);
            self.omega_rps.push(w);
            self.peak_speed_mps.push(v.abs().max(v0.abs()));
            self.theta_end_rad.push(state.theta_rad + w * t_total);
            let (slot, _) = self.slot(w, hint, dt_s);
            self.slot_of[c] = slot;
            hint = slot + 1;
            let sc = self.tab_sinc[slot] * dt_s;
            let (mut s, mut co) = (state.theta_rad + 0.5 * w * dt_s).sin_cos();
            let (sr, cr) = self.tab_rot[slot];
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
            self.end_m.push([x, y]);
            self.bbox_m.push(bb);
        }
    }

    /// Empties the per-candidate buffers for `n` candidates of `steps` steps of `dt_s` from
    /// `state`; returns the poses per rollout.
    fn reset(&mut self, n: usize, steps: usize, dt_s: f64, state: &RobotState) -> usize {
        let p = steps + 1;
        self.poses = p;
        self.dt_s = dt_s;
        self.ramped = false;
        self.origin_m = [state.x_m, state.y_m];
        self.chord_m.clear();
        self.end_m.clear();
        self.v_mps.clear();
        self.omega_rps.clear();
        self.peak_speed_mps.clear();
        self.theta_end_rad.clear();
        self.bbox_m.clear();
        self.tab_w.clear();
        self.tab_sinc.clear();
        self.tab_rot.clear();
        self.slot_of.clear();
        self.slot_of.resize(n, 0);
        p
    }

    /// The slot of yaw rate `w` in the per-yaw-rate tables: `hint` if it holds `w` (the usual
    /// case, inline), else [`Rollouts::find_slot`]'s (the bool: whether the slot is new).
    #[inline(always)]
    fn slot(&mut self, w: f64, hint: usize, dt_s: f64) -> (usize, bool) {
        if (self.tab_w.get(hint)).is_some_and(|t| t.to_bits() == w.to_bits()) {
            (hint, false)
        } else {
            self.find_slot(w, dt_s)
        }
    }

    /// The slot of yaw rate `w` among every earlier one (a later stage's candidates come as the
    /// winner first, then its neighbourhood row by row, so a row's first `ω` follows another),
    /// or a new one with `sinc(ω·dt/2)` and the rotation's sine and cosine (the bool: whether it
    /// is new).
    #[inline(never)]
    fn find_slot(&mut self, w: f64, dt_s: f64) -> (usize, bool) {
        match (self.tab_w.iter()).position(|t| t.to_bits() == w.to_bits()) {
            Some(k) => (k, false),
            None => {
                self.tab_w.push(w);
                self.tab_sinc.push(sinc(0.5 * w * dt_s));
                self.tab_rot.push((w * dt_s).sin_cos());
                (self.tab_w.len() - 1, true)
            }
        }
    }

    /// Candidate `c`'s yaw-rate slot: candidates of one slot share `ω` (bit for bit) and so
    /// their end heading.
    pub fn slot_of(&self, c: usize) -> usize {
        self.slot_of[c]
    }

    /// The number of distinct yaw rates (slots).
    pub fn slots(&self) -> usize {
        self.tab_w.len()
    }

    /// Slot `k`'s `sinc(ω·dt/2)` and the sine and cosine of `ω·dt`.
    pub fn slot_tables(&self, k: usize) -> (f64, (f64, f64)) {
        (self.tab_sinc[k], self.tab_rot[k])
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

    /// Writes candidate `c`'s poses `from, from + 1, …` into `xs` and `ys` (as many as they hold,
    /// at most to the last pose), m.
    #[inline]
    pub fn poses_into(&self, c: usize, from: usize, xs: &mut [f64], ys: &mut [f64]) {
        let p = self.poses;
        let (a, b) = (c * p + from, (c + 1) * p);
        if self.ramped {
            let n = xs.len().min(ys.len()).min(b - a);
            xs[..n].copy_from_slice(&self.x_m[a..a + n]);
            ys[..n].copy_from_slice(&self.y_m[a..a + n]);
            return;
        }
        let k = self.slot_of[c] * p;
        let (o, chord) = (self.origin_m, self.chord_m[c]);
        let sums = (&self.tab_c[k + from..k + p], &self.tab_s[k + from..k + p]);
        scaled(xs, ys, o, chord, sums);
    }

    /// Candidate `c`'s poses after the first as a formula: its pose `k + 1` is the run's pose
    /// `k` (the values [`Rollouts::poses_into`] writes, bit for bit).
    #[inline(always)]
    pub fn pose_run(&self, c: usize) -> PoseRun<'_> {
        let p = self.poses;
        if self.ramped {
            let (a, b) = (
                &self.x_m[c * p + 1..(c + 1) * p],
                &self.y_m[c * p + 1..(c + 1) * p],
            );
            return PoseRun::stored(a, b);
        }
        let k = self.slot_of[c] * p;
        PoseRun {
            a: &self.tab_c[k + 1..k + p],
            b: &self.tab_s[k + 1..k + p],
            base: self.origin_m,
            chord: self.chord_m[c],
        }
    }

    /// Candidate `c`'s pose `k`, m.
    pub fn pose(&self, c: usize, k: usize) -> [f64; 2] {
        let (mut x, mut y) = ([0.0], [0.0]);
        self.poses_into(c, k, &mut x, &mut y);
        [x[0], y[0]]
    }

    /// End point `x_end` of candidate `c`, m.
    pub fn end(&self, c: usize) -> [f64; 2] {
        self.end_m[c]
    }
}

/// `xs[k] = o[0] + chord·a[k]` and `ys[k] = o[1] + chord·b[k]`, `(a, b) = sums` (as many as the
/// shortest has), in one loop. Not inlined: as a function's arguments the slices are known not
/// to overlap, so the vector loop needs no run-time overlap test (inlined, the buffers of one
/// struct could have overlapped as far as the compiler knew).
#[inline(never)]
fn scaled(xs: &mut [f64], ys: &mut [f64], o: [f64; 2], chord: f64, sums: (&[f64], &[f64])) {
    for ((x, y), (&a, &b)) in (xs.iter_mut().zip(ys.iter_mut())).zip(sums.0.iter().zip(sums.1)) {
        *x = o[0] + chord * a;
        *y = o[1] + chord * b;
    }
}

/// The extremes `[min a, max a, min b, max b]` after seeing `(a, b)` too (non-NaN values).
#[inline(always)]
pub(crate) fn extend(e: [f64; 4], a: f64, b: f64) -> [f64; 4] {
    // (`x < y ? x : y`: one `minsd`, as `f64::min` for these values without the NaN checks)
    let min = |x: f64, y: f64| if x < y { x } else { y };
    let max = |x: f64, y: f64| if x > y { x } else { y };
    [min(e[0], a), max(e[1], a), min(e[2], b), max(e[3], b)]
}

/// The bounding box `[x_min, y_min, x_max, y_max]` of the points `o + chord·(a_k, b_k)` whose
/// prefix sums `(a_k, b_k)` have the extremes `e` ([`extend`]): `fl(o + fl(chord·a))` is monotone
/// in `a` (increasing for `chord ≥ 0`, else decreasing), so each extreme of the points is the
/// point's arithmetic at an extreme of the sums — the same value as a scan of the points.
#[inline]
pub(crate) fn box_at(o: [f64; 2], chord: f64, e: [f64; 4]) -> [f64; 4] {
    let [a_lo, a_hi, b_lo, b_hi] = if chord >= 0.0 {
        e
    } else {
        [e[1], e[0], e[3], e[2]]
    };
    [
        o[0] + chord * a_lo,
        o[1] + chord * b_lo,
        o[0] + chord * a_hi,
        o[1] + chord * b_hi,
    ]
}
