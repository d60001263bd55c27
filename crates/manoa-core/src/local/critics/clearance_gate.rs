//! The clearance critic's admissibility gate beyond the classic rule (IDWA+, ours): its options
//! and their parsing, the time-to-contact tiers and the escape targets.
//!
//! Classic DWA and the paper's IDWA remove every rollout that meets an obstacle within `Δt` and
//! brake when none is left (Fox, Burgard & Thrun 1997's admissible velocities, the rule in
//! [`super::clearance`]). IDWA+ also checks the moving obstacles 2 s past the rollout's end
//! (`extension_s`, poses from [`super::extension`]), keeps the latest-contact tier when no rollout
//! is contact-free ([`keep_latest_tier`]) and, when nothing in the window is free of contact,
//! scores ramped speed targets across the whole speed range ([`escape_targets`]). IDWA and IDWA+
//! floor the clearance column's normalization span (`span_floor`, our reading of Eq. 47's
//! normalization, see `docs/paper-notes.md`), DWA does not. The presets' values are data
//! ([`crate::local::presets`]); the parameters are read here ([`GateOptions::from_params`]).

use super::Score;
use super::params::{CriticParams, ParamValue, non_negative};
use serde::{Deserialize, Serialize};

/// The gate's parameter names, as `planner.critics.clearance.<name>` and `planner.gate.<name>`
/// spell them.
pub const GATE_PARAMS: [&str; 7] = [
    "tiered",
    "tier_tolerance_s",
    "extension_s",
    "reflect",
    "span_floor",
    "growth_mps",
    "escape",
];

/// The speed step of the escape targets, m/s ([`GateOptions::escape`]).
pub const ESCAPE_V_STEP_MPS: f64 = 0.05;

/// A gap at or below this is a touch for the time-to-contact tiers, m.
pub const HIT_GAP_M: f64 = 0.02;

/// Options of the clearance gate that differ between the planners (see the module docs and
/// [`super::clearance::ClearanceCritic`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GateOptions {
    /// [`super::clearance::ClearanceCritic::tiered`].
    pub tiered: bool,
    /// [`super::clearance::ClearanceCritic::tier_tolerance_s`], s.
    pub tier_tolerance_s: f64,
    /// [`super::clearance::ClearanceCritic::extension_s`], s.
    pub extension_s: f64,
    /// Predict the moving obstacles with their reflections off the map (when the planner
    /// predicts them at all): the cycle's shared [`crate::local::Prediction`] is then
    /// [`crate::local::Predict::Reflect`] (the planner reads this option).
    pub reflect: bool,
    /// [`super::clearance::ClearanceCritic::span_floor_m`] as a fraction of the clearance cap (IDWA 1, DWA 0).
    pub span_floor: f64,
    /// [`super::clearance::ClearanceCritic::growth_mps`], m/s.
    pub growth_mps: f64,
    /// Escape (IDWA+, ours): when no candidate of the window is free of contact over the
    /// horizon, the planner also scores speed *targets* across the robot's whole speed range
    /// (every [`ESCAPE_V_STEP_MPS`], [`escape_targets`]), each rolled out ramping to its target
    /// at the acceleration limit ([`crate::local::Rollouts::generate_ramped`]), and commands the
    /// first step toward the best. The one-step window alone cannot see that a robot at rest
    /// escapes an approaching obstacle by accelerating: its slow rollouts all meet it, and it
    /// stood still until hit.
    pub escape: bool,
}

impl Default for GateOptions {
    /// The classic rule: no tiers, no extension, no reflections, no span floor, no escape.
    fn default() -> Self {
        GateOptions {
            tiered: false,
            tier_tolerance_s: 0.0,
            extension_s: 0.0,
            reflect: false,
            span_floor: 0.0,
            growth_mps: 0.0,
            escape: false,
        }
    }
}

impl GateOptions {
    /// The gate's options from the clearance critic's parameters (unset ones: the classic rule,
    /// [`GateOptions::default`]); errors name the key that gave the value.
    pub fn from_params(p: &CriticParams) -> crate::Result<Self> {
        let d = GateOptions::default();
        Ok(GateOptions {
            tiered: p.flag("tiered", d.tiered)?,
            tier_tolerance_s: p.number("tier_tolerance_s", d.tier_tolerance_s, non_negative)?,
            extension_s: p.number("extension_s", d.extension_s, non_negative)?,
            reflect: p.flag("reflect", d.reflect)?,
            span_floor: p.number("span_floor", d.span_floor, non_negative)?,
            growth_mps: p.number("growth_mps", d.growth_mps, non_negative)?,
            escape: p.flag("escape", d.escape)?,
        })
    }
}

/// The older spelling of the gate's overrides, `planner.gate.<name>` (missing ones keep the
/// preset's value); the same parameters as `planner.critics.clearance.<name>`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct GateParams {
    /// [`GateOptions::tiered`]: when no rollout is contact-free, keep the latest-contact tier.
    pub tiered: Option<bool>,
    /// [`GateOptions::tier_tolerance_s`], s (≥ 0).
    pub tier_tolerance_s: Option<f64>,
    /// [`GateOptions::extension_s`]: obstacles checked this long past the rollout's end, s (≥ 0).
    pub extension_s: Option<f64>,
    /// [`GateOptions::reflect`]: predict obstacles with their reflections off the map.
    pub reflect: Option<bool>,
    /// [`GateOptions::span_floor`]: the clearance column's smallest normalization span, as a
    /// fraction of the clearance cap (≥ 0).
    pub span_floor: Option<f64>,
    /// [`GateOptions::growth_mps`]: growth of the predicted obstacles' radius, m/s (≥ 0).
    pub growth_mps: Option<f64>,
    /// [`GateOptions::escape`]: when nothing in the window is free of contact, also score
    /// ramped speed targets across the whole speed range.
    pub escape: Option<bool>,
}

impl GateParams {
    /// The overrides given, as `(name, value)` in [`GATE_PARAMS`]' order.
    pub fn given(&self) -> Vec<(&'static str, ParamValue)> {
        let b = |v: Option<bool>| v.map(ParamValue::Bool);
        let n = |v: Option<f64>| v.map(ParamValue::Number);
        [
            ("tiered", b(self.tiered)),
            ("tier_tolerance_s", n(self.tier_tolerance_s)),
            ("extension_s", n(self.extension_s)),
            ("reflect", b(self.reflect)),
            ("span_floor", n(self.span_floor)),
            ("growth_mps", n(self.growth_mps)),
            ("escape", b(self.escape)),
        ]
        .into_iter()
        .filter_map(|(k, v)| v.map(|v| (k, v)))
        .collect()
    }
}

/// The time-to-contact tiers (`tiered`): when no rollout keeps the margin (every `tiers[c].0`,
/// the first contact time, finite), keep those that never touch (gap > [`HIT_GAP_M`],
/// `tiers[c].1` infinite), else those whose first touch comes latest (within `tolerance_s`),
/// scored by their minimum gap over the horizon `tiers[c].2` (capped at `cap_m`) — unless even
/// the latest touch comes within the braking time `brake_s` (then every rollout is illegal:
/// maximum braking). Does nothing when some rollout is contact-free.
pub fn keep_latest_tier(
    out: &mut [Score],
    tiers: &[(f64, f64, f64)],
    brake_s: f64,
    tolerance_s: f64,
    cap_m: f64,
) {
    if tiers.is_empty() || !tiers.iter().all(|t| t.0.is_finite()) {
        return;
    }
    let latest = tiers.iter().fold(0.0f64, |a, t| a.max(t.1));
    for (o, &(_, t, deep)) in out.iter_mut().zip(tiers) {
        let keep = if latest.is_infinite() {
            t.is_infinite()
        } else {
            latest > brake_s + 1e-9 && t >= latest - tolerance_s - 1e-9
        };
        *o = if keep {
            Score::Value(deep.min(cap_m))
        } else {
            Score::Illegal("collision")
        };
    }
}

/// The escape's extra commands ([`GateOptions::escape`]): appends to `cmds` every speed target
/// `k · ESCAPE_V_STEP_MPS` in `[min(v_min, 0), v_max]` (m/s, the robot's range) outside the
/// window's `[win_v_min, win_v_max]`, at each distinct yaw rate of the window's commands;
/// returns whether any was added.
pub fn escape_targets(
    cmds: &mut Vec<(f64, f64)>,
    range_mps: (f64, f64),
    window_mps: (f64, f64),
) -> bool {
    let (v_lo, v_hi) = (range_mps.0.min(0.0), range_mps.1);
    let k0 = (v_lo / ESCAPE_V_STEP_MPS - 1e-9).ceil() as i64;
    let k1 = (v_hi / ESCAPE_V_STEP_MPS + 1e-9).floor() as i64;
    let mut ws: Vec<f64> = Vec::new();
    for &(_, w) in cmds.iter() {
        if ws.last().is_none_or(|&l: &f64| l.to_bits() != w.to_bits()) && !ws.contains(&w) {
            ws.push(w);
        }
    }
    let n0 = cmds.len();
    for k in k0..=k1 {
        let v = k as f64 * ESCAPE_V_STEP_MPS;
        if v < window_mps.0 - 1e-9 || v > window_mps.1 + 1e-9 {
            for &w in &ws {
                cmds.push((v, w));
            }
        }
    }
    cmds.len() > n0
}
