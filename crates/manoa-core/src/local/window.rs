//! The dynamic window (paper Eq. 21) and its sampling.

use super::robot::{RobotLimits, RobotState};
use serde::{Deserialize, Serialize};

/// Sampling and prediction parameters of the window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WindowParams {
    /// Linear-speed sampling step, m/s (chosen: 0.01 as PythonRobotics).
    pub v_resolution_mps: f64,
    /// Yaw-rate sampling step, rad/s (chosen: 1°/s).
    pub yaw_rate_resolution_rps: f64,
    /// Prediction time `Δt` of every rollout, s (3 s, usual).
    pub predict_time_s: f64,
    /// Control period and rollout sampling step, s (0.1 s, usual).
    pub dt_s: f64,
}

impl Default for WindowParams {
    fn default() -> Self {
        WindowParams {
            v_resolution_mps: 0.01,
            yaw_rate_resolution_rps: 1f64.to_radians(),
            predict_time_s: 3.0,
            dt_s: 0.1,
        }
    }
}

impl WindowParams {
    /// Number of rollout steps, `round(predict_time_s / dt_s)` (at least 1); a rollout has
    /// `steps() + 1` poses including the current one.
    pub fn steps(&self) -> usize {
        ((self.predict_time_s / self.dt_s).round() as usize).max(1)
    }

    /// Checks every field (finite, > 0, `dt_s ≤ predict_time_s`); errors name `prefix.field`.
    pub fn validate(&self, prefix: &str) -> crate::Result<()> {
        for (k, v) in [
            ("v_resolution_mps", self.v_resolution_mps),
            ("yaw_rate_resolution_rps", self.yaw_rate_resolution_rps),
            ("predict_time_s", self.predict_time_s),
            ("dt_s", self.dt_s),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(crate::Error::param(
                    format!("{prefix}{k}"),
                    v,
                    "must be > 0",
                ));
            }
        }
        if self.dt_s > self.predict_time_s {
            return Err(crate::Error::param(
                format!("{prefix}dt_s"),
                self.dt_s,
                "must be ≤ predict_time_s",
            ));
        }
        Ok(())
    }
}

/// The dynamic window of Eq. 21: the admissible speed ranges for the next control period.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynamicWindow {
    /// Lowest linear speed, m/s.
    pub v_min_mps: f64,
    /// Highest linear speed, m/s.
    pub v_max_mps: f64,
    /// Lowest yaw rate, rad/s.
    pub omega_min_rps: f64,
    /// Highest yaw rate, rad/s.
    pub omega_max_rps: f64,
}

impl DynamicWindow {
    /// Eq. 21: `v_min ≤ v ≤ v_max` (`v_min` = [`RobotLimits::min_speed_mps`], 0 in the paper's
    /// configuration; below 0 the window admits reversing), `|ω| ≤ ω_max`, and `v`, `ω` within
    /// `a·dt` of the current values. A current value outside the limits (never produced by the
    /// planner) is first clamped, so the window is never empty.
    ///
    /// ```
    /// use manoa_core::local::{DynamicWindow, RobotLimits, RobotState};
    /// let lim = RobotLimits::default();
    /// let w = DynamicWindow::new(&RobotState::at_rest(0.0, 0.0, 0.0), &lim, 0.1);
    /// assert_eq!(w.v_min_mps, 0.0);
    /// assert!((w.v_max_mps - 0.05).abs() < 1e-12);
    /// ```
    pub fn new(state: &RobotState, limits: &RobotLimits, dt_s: f64) -> Self {
        let v_lo = limits.min_speed_mps.min(0.0);
        let v = state.v_mps.clamp(v_lo, limits.max_speed_mps);
        let w = state
            .omega_rps
            .clamp(-limits.max_yaw_rate_rps, limits.max_yaw_rate_rps);
        let dv = limits.max_accel_mps2 * dt_s;
        let dw = limits.max_yaw_accel_rps2 * dt_s;
        DynamicWindow {
            v_min_mps: (v - dv).max(v_lo),
            v_max_mps: (v + dv).min(limits.max_speed_mps),
            omega_min_rps: (w - dw).max(-limits.max_yaw_rate_rps),
            omega_max_rps: (w + dw).min(limits.max_yaw_rate_rps),
        }
    }

    /// Samples the window: every multiple of the resolution inside each range, plus the
    /// range's end points (so `ω = 0` is sampled whenever it is admissible, and the
    /// extremes always are). Appends `(v, ω)` pairs to `out` (cleared first), `v` outer.
    ///
    /// ```
    /// use manoa_core::local::DynamicWindow;
    /// let w = DynamicWindow { v_min_mps: 0.0, v_max_mps: 1.0, omega_min_rps: -0.4, omega_max_rps: 0.4 };
    /// let mut out = Vec::new();
    /// w.sample(0.01, 0.01, &mut out);
    /// assert_eq!(out.len(), 101 * 81);
    /// ```
    pub fn sample(&self, v_res: f64, omega_res: f64, out: &mut Vec<(f64, f64)>) {
        out.clear();
        let mut vs = Vec::new();
        let mut ws = Vec::new();
        axis(self.v_min_mps, self.v_max_mps, v_res, &mut vs);
        axis(self.omega_min_rps, self.omega_max_rps, omega_res, &mut ws);
        for &v in &vs {
            for &w in &ws {
                out.push((v, w));
            }
        }
    }
}

/// Multiples of `res` in `[lo, hi]` plus the end points, ascending, without near-duplicates.
fn axis(lo: f64, hi: f64, res: f64, out: &mut Vec<f64>) {
    let eps = 1e-9 * res.max(1e-12);
    out.push(lo);
    let k0 = (lo / res - 1e-9).ceil() as i64;
    let k1 = (hi / res + 1e-9).floor() as i64;
    for k in k0..=k1 {
        let x = k as f64 * res;
        if x > lo + eps && x < hi - eps {
            out.push(x);
        }
    }
    if hi > lo + eps {
        out.push(hi);
    }
}
