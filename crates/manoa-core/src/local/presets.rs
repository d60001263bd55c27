//! The local planners' presets as data: each a list of (critic, weight, parameters) in
//! evaluation order, and the prediction of moving obstacles it assumes.
//!
//! * `dwa` — classic DWA (Eq. 22): heading, clearance, velocity with Fox, Burgard & Thrun
//!   (1997)'s weights α = 2, β = 0.2, γ = 0.2 (a published setting, not tuned here); moving
//!   obstacles as a snapshot.
//! * `idwa` — the paper's IDWA (Eq. 47): DWA's terms + path_following, goal_distance and
//!   danger_zone with α1…α6 chosen on training seeds by `examples/table3_calibrate.rs` (see
//!   `docs/paper-notes.md`); obstacles predicted at constant velocity; the classic admissibility
//!   rule with the clearance column's span floor (our reading of Eq. 47's normalization).
//! * `idwa-plus` — IDWA+ (ours): IDWA + the clearance gate of
//!   [`clearance_gate`](super::critics::clearance_gate) (time-to-contact tiers, a 2 s extension
//!   past the rollout, escape). Every preset scores the window's full lattice unless the
//!   scenario asks for coarse-to-fine sampling (`planner.window.refine`, [`crate::local::Refine`]).
//!
//! A parameter a line leaves out takes the critic's own default (its file's `build`). The
//! evaluation order matters only to the last bit of the weighted sum: it is the order here.

use super::critics::{CriticParams, ParamValue};
use super::predict::Predict;
use super::window::RefineSetting;

/// One line of a preset: a critic by registry name, its weight and the parameters that differ
/// from the critic's defaults.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PresetCritic {
    /// The critic's registry name ([`super::critics::CRITICS`]).
    pub critic: &'static str,
    /// Its weight (≥ 0; 0 disables it unless it is a gate).
    pub weight: f64,
    /// Its parameters that differ from the critic's defaults.
    pub params: &'static [(&'static str, ParamValue)],
}

/// A local planner preset.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// The registry name, as scenario files spell it: "dwa", "idwa", "idwa-plus".
    pub name: &'static str,
    /// The tables' spelling: "DWA", "IDWA", "IDWA+".
    pub label: &'static str,
    /// The default prediction of moving obstacles.
    pub predict: Predict,
    /// The critics, in evaluation order.
    pub critics: &'static [PresetCritic],
    /// Coarse-to-fine sampling of the window when the scenario does not say
    /// (`planner.window.refine`; [`crate::local::Refine`]): off for DWA and IDWA (the paper's
    /// full lattice), `auto` for IDWA+ — on while a robot drives a timed plan, off otherwise
    /// (`docs/paper-notes.md`, "Coarse-to-fine sampling" and "… on timed plans").
    pub refine: Option<RefineSetting>,
}

impl Preset {
    /// The critics' names, in evaluation order.
    pub fn critic_names(&self) -> Vec<&'static str> {
        self.critics.iter().map(|c| c.critic).collect()
    }

    /// The parameters of this preset's line for `critic` (keys `preset <name>`), if it has one.
    pub fn params_of(&self, critic: &str) -> Option<CriticParams> {
        let line = self.critics.iter().find(|c| c.critic == critic)?;
        let mut p = CriticParams::default();
        for &(name, v) in line.params {
            p.set(name, v, format!("preset {}", self.name));
        }
        Some(p)
    }
}

const fn line(
    critic: &'static str,
    weight: f64,
    params: &'static [(&'static str, ParamValue)],
) -> PresetCritic {
    PresetCritic {
        critic,
        weight,
        params,
    }
}

use ParamValue::{Bool, Number};

/// IDWA's clearance line: the span floor of Eq. 47's normalization (1 × the cap), not a part of
/// the gate — with plain min–max a robot at rest 1 m from a wall never starts
/// (`docs/paper-notes.md`, "Eq. 22 / Eq. 47").
const IDWA_CLEARANCE: &[(&str, ParamValue)] = &[("span_floor", Number(1.0))];

/// IDWA+'s clearance line: the span floor and our gate (tiers, 2 s extension, escape).
const IDWA_PLUS_CLEARANCE: &[(&str, ParamValue)] = &[
    ("span_floor", Number(1.0)),
    ("tiered", Bool(true)),
    ("extension_s", Number(2.0)),
    ("escape", Bool(true)),
];

/// Classic DWA (Eq. 22).
pub const DWA: Preset = Preset {
    name: "dwa",
    label: "DWA",
    predict: Predict::Snapshot,
    critics: &[
        line("clearance", 0.2, &[]),
        line("heading", 2.0, &[]),
        line("velocity", 0.2, &[]),
    ],
    refine: None,
};

/// The paper's IDWA (Eq. 47).
pub const IDWA: Preset = Preset {
    name: "idwa",
    label: "IDWA",
    predict: Predict::ConstantVelocity,
    critics: &[
        line("clearance", 2.0, IDWA_CLEARANCE),
        line("heading", 1.0, &[]),
        line("velocity", 0.5, &[]),
        line("path_following", 1.0, &[]),
        line("goal_distance", 1.0, &[]),
        line("danger_zone", 3.0, &[]),
    ],
    refine: None,
};

/// IDWA+ (ours): IDWA's critics and weights with our clearance gate.
pub const IDWA_PLUS: Preset = Preset {
    name: "idwa-plus",
    label: "IDWA+",
    predict: Predict::ConstantVelocity,
    critics: &[
        line("clearance", 2.0, IDWA_PLUS_CLEARANCE),
        line("heading", 1.0, &[]),
        line("velocity", 0.5, &[]),
        line("path_following", 1.0, &[]),
        line("goal_distance", 1.0, &[]),
        line("danger_zone", 3.0, &[]),
    ],
    refine: Some(RefineSetting::Auto),
};

/// Every preset.
pub const PRESETS: [Preset; 3] = [DWA, IDWA, IDWA_PLUS];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::local::critics::find;

    #[test]
    fn every_preset_line_names_a_registered_critic_with_known_parameters() {
        for p in PRESETS {
            for c in p.critics {
                let def = find(c.critic).unwrap_or_else(|| panic!("{}: {}", p.name, c.critic));
                for (k, _) in c.params {
                    assert!(def.params.contains(k), "{}: {}.{k}", p.name, c.critic);
                }
                assert!((def.build)(&p.params_of(c.critic).unwrap()).is_ok());
            }
        }
        let names: Vec<&str> = PRESETS.iter().map(|p| p.name).collect();
        assert_eq!(names, crate::local::LOCAL_PLANNER_NAMES);
    }
}
