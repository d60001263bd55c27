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
    /// Coarse-to-fine sampling (ours, [`Refine`]): `true` (the preset's steps or
    /// [`DEFAULT_REFINE`]), `false`, the coarse steps or `"auto"` ([`RefineSetting::Auto`]); when
    /// not given, the preset's ([`crate::local::presets::Preset::refine`]: `auto` for IDWA+, off
    /// for DWA and IDWA).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refine: Option<RefineSetting>,
}

/// The steps of [`Refine`] that `refine: true` (and `"auto"`) mean when the preset gives none:
/// 0.03 m/s and 5°/s, two stages (chosen; with the fine defaults about 60 candidates a cycle
/// instead of about 450, `docs/paper-notes.md`, "Coarse-to-fine sampling"; three stages, the
/// option [`Refine::middle`], cost fewer but lost doorway runs, "… in three stages").
pub const DEFAULT_REFINE: Refine = Refine {
    v_resolution_mps: 0.03,
    yaw_rate_resolution_rps: 5.0 * std::f64::consts::PI / 180.0,
    middle: None,
};

/// `planner.window.refine` as a scenario spells it: `true` / `false`, the coarse steps, or
/// `"auto"`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RefineSetting {
    /// On with the preset's steps (or [`DEFAULT_REFINE`]), or off.
    Switch(bool),
    /// On with these steps.
    Steps(Refine),
    /// `"auto"`: on ([`DEFAULT_REFINE`]'s steps) while the robot drives a timed plan of
    /// prioritized coordination — its conflicts with the other robots are resolved by the plans,
    /// so the window's coarse lattice is enough — and off otherwise, where the fine lattice is
    /// what lets two robots negotiate a head-on meeting (`docs/paper-notes.md`, "Coarse-to-fine
    /// sampling on timed plans"). IDWA+'s default.
    Auto,
}

impl Serialize for RefineSetting {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            RefineSetting::Switch(b) => s.serialize_bool(*b),
            RefineSetting::Steps(r) => r.serialize(s),
            RefineSetting::Auto => s.serialize_str("auto"),
        }
    }
}

/// Coarse-to-fine sampling as a planner applies it ([`WindowParams::resolve_refine`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RefineMode {
    /// The coarse steps in every cycle, if on.
    pub always: Option<Refine>,
    /// The coarse steps while the robot drives a timed plan ([`RefineSetting::Auto`]), if on.
    pub on_plan: Option<Refine>,
}

/// Coarse-to-fine sampling of the window (ours, `planner.window.refine`): far fewer candidates
/// than the full lattice, with its resolution near the winner.
///
/// Stage 1 samples the window at these coarse steps (every multiple inside each range plus the
/// end points, as [`DynamicWindow::sample`]) and scores them as usual. When no stage-1
/// candidate is free of contact over the horizon, or none is admissible, the full fine lattice
/// decides the cycle (the planner's escape and braking included), as without refinement.
/// Otherwise each later stage — the [`Refine::middle`] steps if given, then the fine lattice
/// ([`WindowParams::v_resolution_mps`], [`WindowParams::yaw_rate_resolution_rps`]) — samples its
/// lattice within half of the previous stage's step of that stage's winner (each axis), scores
/// those candidates (none an earlier stage scored) together with the winner (first, so it keeps
/// a tie), normalizing each column with stage 1's scales (the window's spread, not the
/// neighbourhood's), and the best of them is the next stage's centre; the last stage's is the
/// command. The result differs from the full lattice's only where the full lattice's best lies
/// outside the neighbourhoods searched (`docs/paper-notes.md`, "Coarse-to-fine sampling").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Refine {
    /// Stage 1's linear-speed step, m/s (≥ the fine step).
    pub v_resolution_mps: f64,
    /// Stage 1's yaw-rate step, rad/s (≥ the fine step).
    pub yaw_rate_resolution_rps: f64,
    /// The steps of a stage between stage 1 and the fine lattice (each between the two), if
    /// any: three stages instead of two.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub middle: Option<RefineSteps>,
}

/// The lattice steps of one stage of [`Refine`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RefineSteps {
    /// Linear-speed step, m/s.
    pub v_resolution_mps: f64,
    /// Yaw-rate step, rad/s.
    pub yaw_rate_resolution_rps: f64,
}

impl RefineSteps {
    /// The steps `[m/s, rad/s]`.
    pub fn steps(&self) -> [f64; 2] {
        [self.v_resolution_mps, self.yaw_rate_resolution_rps]
    }
}

impl Refine {
    /// Stage 1's steps `[m/s, rad/s]`.
    pub fn coarse(&self) -> [f64; 2] {
        [self.v_resolution_mps, self.yaw_rate_resolution_rps]
    }

    /// The steps of the stages after stage 1, `[m/s, rad/s]` each: the middle one if any, then
    /// `fine`.
    pub fn later_stages(&self, fine: [f64; 2]) -> impl Iterator<Item = [f64; 2]> {
        self.middle.map(|m| m.steps()).into_iter().chain([fine])
    }
}

impl Default for WindowParams {
    fn default() -> Self {
        WindowParams {
            v_resolution_mps: 0.01,
            yaw_rate_resolution_rps: 1f64.to_radians(),
            predict_time_s: 3.0,
            dt_s: 0.1,
            refine: None,
        }
    }
}

impl WindowParams {
    /// When coarse-to-fine sampling is on and with which coarse steps: [`WindowParams::refine`]
    /// over the preset's `preset` (the preset's when `refine` is not given; `true` and `"auto"`
    /// take the preset's steps, else [`DEFAULT_REFINE`]).
    pub fn resolve_refine(&self, preset: Option<RefineSetting>) -> RefineMode {
        let steps = match preset {
            Some(RefineSetting::Steps(r)) => r,
            _ => DEFAULT_REFINE,
        };
        let off = RefineMode {
            always: None,
            on_plan: None,
        };
        match self.refine.or(preset) {
            None | Some(RefineSetting::Switch(false)) => off,
            Some(RefineSetting::Switch(true)) => RefineMode {
                always: Some(steps),
                ..off
            },
            Some(RefineSetting::Steps(r)) => RefineMode {
                always: Some(r),
                ..off
            },
            Some(RefineSetting::Auto) => RefineMode {
                on_plan: Some(steps),
                ..off
            },
        }
    }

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
        if let Some(RefineSetting::Steps(r)) = self.refine {
            let names = ["v_resolution_mps", "yaw_rate_resolution_rps"];
            let fine = [self.v_resolution_mps, self.yaw_rate_resolution_rps];
            for a in 0..2 {
                let (k, v) = (names[a], r.coarse()[a]);
                if !(v.is_finite() && v >= fine[a]) {
                    return Err(crate::Error::param(
                        format!("{prefix}refine.{k}"),
                        v,
                        format!("must be ≥ {prefix}{k} ({})", fine[a]),
                    ));
                }
                if let Some(m) = r.middle {
                    let mv = m.steps()[a];
                    if !(mv.is_finite() && mv >= fine[a] && mv <= v) {
                        return Err(crate::Error::param(
                            format!("{prefix}refine.middle.{k}"),
                            mv,
                            format!(
                                "must be between {prefix}{k} ({}) and {prefix}refine.{k} ({v})",
                                fine[a]
                            ),
                        ));
                    }
                }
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

impl DynamicWindow {
    /// A later stage of [`Refine`]: appends to `out` (not cleared) the samples of the window —
    /// multiples of `res` inside each range plus its end points, as [`DynamicWindow::sample`] —
    /// within `half` (`[m/s, rad/s]`) of `centre` on each axis, except `centre` itself.
    ///
    /// ```
    /// use manoa_core::local::DynamicWindow;
    /// let w = DynamicWindow { v_min_mps: 0.0, v_max_mps: 0.1, omega_min_rps: -0.4, omega_max_rps: 0.4 };
    /// let mut out = vec![(0.05, 0.0)];
    /// w.sample_near((0.05, 0.0), [0.015, 0.025], [0.01, 0.01], &mut out);
    /// assert_eq!(out.len(), 3 * 5); // v 0.04…0.06, ω −0.02…0.02; the centre once
    /// ```
    pub fn sample_near(
        &self,
        centre: (f64, f64),
        half: [f64; 2],
        res: [f64; 2],
        out: &mut Vec<(f64, f64)>,
    ) {
        // `axis(lo, hi, res)`'s values within `h` of `c`, in its order: its multiples of `res`
        // only from near `c - h` to near `c + h` (the same `k · res`, the same tests)
        let near = |lo: f64, hi: f64, c: f64, h: f64, res: f64| {
            let eps = 1e-9 * res.max(1e-12);
            let keep = |x: f64| (x - c).abs() <= h + eps;
            let k0 = (lo / res - 1e-9).ceil() as i64;
            let k1 = (hi / res + 1e-9).floor() as i64;
            let ka = k0.max(((c - h) / res).floor() as i64 - 1);
            let kb = k1.min(((c + h) / res).ceil() as i64 + 1);
            let mut all = Vec::with_capacity((kb - ka).clamp(0, 64) as usize + 3);
            if keep(lo) {
                all.push(lo);
            }
            for k in ka..=kb {
                let x = k as f64 * res;
                if x > lo + eps && x < hi - eps && keep(x) {
                    all.push(x);
                }
            }
            if hi > lo + eps && keep(hi) {
                all.push(hi);
            }
            all
        };
        let vs = near(self.v_min_mps, self.v_max_mps, centre.0, half[0], res[0]);
        let ws = near(
            self.omega_min_rps,
            self.omega_max_rps,
            centre.1,
            half[1],
            res[1],
        );
        let (ev, ew) = (1e-9 * res[0].max(1e-12), 1e-9 * res[1].max(1e-12));
        for &v in &vs {
            for &w in &ws {
                if (v - centre.0).abs() > ev || (w - centre.1).abs() > ew {
                    out.push((v, w));
                }
            }
        }
    }
}

impl<'de> Deserialize<'de> for RefineSetting {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = RefineSetting;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str(
                    "true, false, \"auto\" or {v_resolution_mps, yaw_rate_resolution_rps[, middle]}",
                )
            }
            fn visit_bool<E: serde::de::Error>(self, b: bool) -> Result<Self::Value, E> {
                Ok(RefineSetting::Switch(b))
            }
            fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Self::Value, E> {
                if v == "auto" {
                    Ok(RefineSetting::Auto)
                } else {
                    Err(E::invalid_value(serde::de::Unexpected::Str(v), &self))
                }
            }
            fn visit_map<M: serde::de::MapAccess<'de>>(
                self,
                m: M,
            ) -> Result<Self::Value, M::Error> {
                Refine::deserialize(serde::de::value::MapAccessDeserializer::new(m))
                    .map(RefineSetting::Steps)
            }
        }
        d.deserialize_any(V)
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

#[cfg(test)]
mod tests {
    use super::*;
    use rand::RngExt;

    #[test]
    fn sample_near_gives_the_whole_axis_filtered_near_the_centre() {
        let mut rng = crate::rng_from_seed(5);
        for _ in 0..2000 {
            let v_min = rng.random_range(-0.3..0.2);
            let w_min = rng.random_range(-1.5..0.0);
            let w = DynamicWindow {
                v_min_mps: v_min,
                v_max_mps: v_min + rng.random_range(0.0..0.6),
                omega_min_rps: w_min,
                omega_max_rps: w_min + rng.random_range(0.0..3.0),
            };
            let res = [rng.random_range(0.001..0.05), rng.random_range(0.005..0.2)];
            let mut half = [
                res[0] * rng.random_range(0.5..4.0),
                res[1] * rng.random_range(0.5..4.0),
            ];
            let mut centre = (
                rng.random_range(w.v_min_mps..=w.v_max_mps),
                rng.random_range(w.omega_min_rps..=w.omega_max_rps),
            );
            if rng.random_bool(0.5) {
                // as in the refine stage: a centre on the axis, a half-width of whole steps
                let on = |x: f64, r: f64| (x / r).round() * r;
                centre = (on(centre.0, res[0]), on(centre.1, res[1]));
                half = [
                    res[0] * rng.random_range(1..4) as f64,
                    res[1] * rng.random_range(1..4) as f64,
                ];
            }
            let mut got = Vec::new();
            w.sample_near(centre, half, res, &mut got);
            // the reference: every value of the axis, kept when near the centre
            let near = |lo, hi, c: f64, h, res: f64| {
                let mut all = Vec::new();
                axis(lo, hi, res, &mut all);
                let eps = 1e-9 * res.max(1e-12);
                all.retain(|&x| (x - c).abs() <= h + eps);
                all
            };
            let vs = near(w.v_min_mps, w.v_max_mps, centre.0, half[0], res[0]);
            let ws = near(w.omega_min_rps, w.omega_max_rps, centre.1, half[1], res[1]);
            let (ev, ew) = (1e-9 * res[0], 1e-9 * res[1]);
            let want: Vec<(f64, f64)> = vs
                .iter()
                .flat_map(|&v| ws.iter().map(move |&w| (v, w)))
                .filter(|&(v, w)| (v - centre.0).abs() > ev || (w - centre.1).abs() > ew)
                .collect();
            assert_eq!(got, want, "{w:?} {centre:?} {half:?} {res:?}");
        }
    }
}
