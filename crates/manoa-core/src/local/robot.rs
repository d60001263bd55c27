//! The unicycle robot: state, limits and the exact constant-command motion.
//!
//! Motion model: the robot drives at constant linear speed `v` and yaw rate `ω` over each
//! step. We integrate the **exact closed-form arc** (not Euler steps as PythonRobotics does),
//! written as a chord so that it stays well conditioned as `ω → 0`: over a step `dt` the robot
//! moves `v·dt·sinc(ω·dt/2)` along the mid-step heading `θ + ω·dt/2`, then its heading becomes
//! `θ + ω·dt`.

use serde::{Deserialize, Serialize};

/// The state of a unicycle robot in the world frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotState {
    /// x position in metres.
    pub x_m: f64,
    /// y position in metres.
    pub y_m: f64,
    /// Heading in radians, counter-clockwise from the x axis.
    pub theta_rad: f64,
    /// Linear speed in metres per second.
    pub v_mps: f64,
    /// Yaw rate in radians per second (counter-clockwise positive).
    pub omega_rps: f64,
}

impl RobotState {
    /// A robot at rest at `(x_m, y_m)` with heading `theta_rad`.
    pub fn at_rest(x_m: f64, y_m: f64, theta_rad: f64) -> Self {
        RobotState {
            x_m,
            y_m,
            theta_rad,
            v_mps: 0.0,
            omega_rps: 0.0,
        }
    }

    /// The state after driving at the command `(v_mps, omega_rps)` for `dt_s` seconds (exact
    /// arc); the new state's `v`, `ω` are the command and its heading is wrapped to `[−π, π)`.
    ///
    /// ```
    /// use manoa_core::local::RobotState;
    /// let s = RobotState::at_rest(0.0, 0.0, 0.0).advanced(1.0, std::f64::consts::FRAC_PI_2, 1.0);
    /// // a quarter circle of radius 2/π
    /// let r = 2.0 / std::f64::consts::PI;
    /// assert!((s.x_m - r).abs() < 1e-12 && (s.y_m - r).abs() < 1e-12);
    /// ```
    pub fn advanced(&self, v_mps: f64, omega_rps: f64, dt_s: f64) -> RobotState {
        let half = 0.5 * omega_rps * dt_s;
        let chord = v_mps * dt_s * sinc(half);
        let (s, c) = (self.theta_rad + half).sin_cos();
        RobotState {
            x_m: self.x_m + chord * c,
            y_m: self.y_m + chord * s,
            theta_rad: wrap_angle(self.theta_rad + omega_rps * dt_s),
            v_mps,
            omega_rps,
        }
    }

    /// Position `[x, y]` in metres.
    pub fn position(&self) -> [f64; 2] {
        [self.x_m, self.y_m]
    }
}

/// `sin(x)/x`, with the limit 1 at 0 (series below 1e-4).
#[inline]
pub fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// Wraps an angle in radians to `[−π, π)`.
///
/// ```
/// use manoa_core::local::wrap_angle;
/// assert!((wrap_angle(3.0 * std::f64::consts::PI) + std::f64::consts::PI).abs() < 1e-12);
/// assert_eq!(wrap_angle(0.5), 0.5);
/// ```
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    if (-PI..PI).contains(&a) {
        a
    } else {
        let r = (a + PI).rem_euclid(TAU) - PI;
        if r >= PI { r - TAU } else { r }
    }
}

/// Kinematic and geometric limits of a robot (Eq. 21's bounds and the footprint).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RobotLimits {
    /// Maximum linear speed `v_max`, m/s (chosen: 0.5).
    pub max_speed_mps: f64,
    /// Minimum linear speed `v_min`, m/s: 0 (the paper's Eq. 21, forward only); below 0 the
    /// robot may reverse down to this speed (ours, for backing out of a deadlock).
    pub min_speed_mps: f64,
    /// Maximum yaw rate `ω_max`, rad/s (chosen: 40°/s as PythonRobotics).
    pub max_yaw_rate_rps: f64,
    /// Maximum linear acceleration (and deceleration) `a_v,max`, m/s² (chosen: 0.5).
    pub max_accel_mps2: f64,
    /// Maximum yaw acceleration `a_ω,max`, rad/s² (chosen: 200°/s²).
    pub max_yaw_accel_rps2: f64,
    /// Radius of the robot's disc footprint, m (chosen: 0.3).
    pub radius_m: f64,
    /// Safety distance `r_obstacle` of the paper (Eqs. 29, 32, 39), m: 0.2 (paper).
    pub safety_distance_m: f64,
}

impl Default for RobotLimits {
    fn default() -> Self {
        RobotLimits {
            max_speed_mps: 0.5,
            min_speed_mps: 0.0,
            max_yaw_rate_rps: 40f64.to_radians(),
            max_accel_mps2: 0.5,
            max_yaw_accel_rps2: 200f64.to_radians(),
            radius_m: 0.3,
            safety_distance_m: 0.2,
        }
    }
}

impl RobotLimits {
    /// Checks every field (finite, positive; radius and safety distance ≥ 0; `min_speed_mps` in
    /// `[−max_speed_mps, 0]`); the error names `prefix.field`.
    pub fn validate(&self, prefix: &str) -> crate::Result<()> {
        let pos = [
            ("max_speed_mps", self.max_speed_mps),
            ("max_yaw_rate_rps", self.max_yaw_rate_rps),
            ("max_accel_mps2", self.max_accel_mps2),
            ("max_yaw_accel_rps2", self.max_yaw_accel_rps2),
        ];
        for (k, v) in pos {
            if !(v.is_finite() && v > 0.0) {
                return Err(crate::Error::param(
                    format!("{prefix}{k}"),
                    v,
                    "must be > 0",
                ));
            }
        }
        for (k, v) in [
            ("radius_m", self.radius_m),
            ("safety_distance_m", self.safety_distance_m),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(crate::Error::param(
                    format!("{prefix}{k}"),
                    v,
                    "must be ≥ 0",
                ));
            }
        }
        let v = self.min_speed_mps;
        if !(v.is_finite() && v <= 0.0 && v >= -self.max_speed_mps) {
            return Err(crate::Error::param(
                format!("{prefix}min_speed_mps"),
                v,
                "must be in [−max_speed_mps, 0]",
            ));
        }
        Ok(())
    }

    /// The braking command from `state`: `v` toward 0 by at most `a·dt` (from either side, so a
    /// reversing robot brakes too), `ω` toward 0 by at most `a_ω·dt` (used when no candidate is
    /// admissible).
    pub fn brake(&self, state: &RobotState, dt_s: f64) -> (f64, f64) {
        let dv = self.max_accel_mps2 * dt_s;
        let v = if state.v_mps > 0.0 {
            (state.v_mps - dv).max(0.0)
        } else {
            (state.v_mps + dv).min(0.0)
        };
        let dw = self.max_yaw_accel_rps2 * dt_s;
        let w = if state.omega_rps > 0.0 {
            (state.omega_rps - dw).max(0.0)
        } else {
            (state.omega_rps + dw).min(0.0)
        };
        (v, w)
    }
}
