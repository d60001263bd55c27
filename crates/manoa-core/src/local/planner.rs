//! The local planner: window → rollouts → critics → command, and the `dwa()` / `idwa()`
//! presets.

use super::context::{LocalContext, Observation};
use super::critics::{
    ClearanceCritic, DangerZoneCritic, GoalDistanceCritic, HeadingCritic, PathFollowingCritic,
    VelocityCritic,
};
use super::evaluator::{Decision, Evaluator, Normalization};
use super::robot::RobotLimits;
use super::rollout::Rollouts;
use super::window::{DynamicWindow, WindowParams};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Which planner family.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PlannerKind {
    /// Classic DWA (Eq. 22): heading, clearance, velocity; moving obstacles as a snapshot.
    Dwa,
    /// IDWA (Eq. 47): DWA + path_following, goal_distance, danger_zone; obstacles predicted.
    Idwa,
}

impl PlannerKind {
    /// The paper's spelling: "DWA" or "IDWA".
    pub fn label(self) -> &'static str {
        match self {
            PlannerKind::Dwa => "DWA",
            PlannerKind::Idwa => "IDWA",
        }
    }

    /// Parses "dwa"/"idwa" (any case).
    pub fn parse(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "dwa" => Some(PlannerKind::Dwa),
            "idwa" => Some(PlannerKind::Idwa),
            _ => None,
        }
    }

    /// The critic names of this family, in evaluation order.
    pub fn critic_names(self) -> &'static [&'static str] {
        match self {
            PlannerKind::Dwa => &["clearance", "heading", "velocity"],
            PlannerKind::Idwa => &[
                "clearance",
                "heading",
                "velocity",
                "path_following",
                "goal_distance",
                "danger_zone",
            ],
        }
    }
}

/// Default DWA weights `(heading α, clearance β, velocity γ)`: Fox, Burgard & Thrun (1997),
/// α = 2, β = 0.2, γ = 0.2 (a published setting, not tuned here).
pub const DWA_WEIGHTS: [(&str, f64); 3] = [("heading", 2.0), ("clearance", 0.2), ("velocity", 0.2)];

/// Default IDWA weights α1…α6 (chosen on training seeds by `examples/table3_calibrate.rs`;
/// see `docs/paper-notes.md`).
pub const IDWA_WEIGHTS: [(&str, f64); 6] = [
    ("heading", 1.0),
    ("clearance", 2.0),
    ("velocity", 0.5),
    ("path_following", 1.0),
    ("goal_distance", 1.0),
    ("danger_zone", 3.0),
];

/// Options of the clearance gate that differ between the families (see
/// [`ClearanceCritic`]): classic DWA removes every rollout that meets an obstacle within `Δt`
/// (seen where it is now) and brakes when none is left; IDWA predicts the obstacles (with their
/// reflections), checks them 2 s past the rollout's end and, when no rollout is contact-free,
/// keeps the latest-contact tier.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GateOptions {
    /// [`ClearanceCritic::tiered`].
    pub tiered: bool,
    /// [`ClearanceCritic::tier_tolerance_s`], s.
    pub tier_tolerance_s: f64,
    /// [`ClearanceCritic::extension_s`], s.
    pub extension_s: f64,
    /// [`ClearanceCritic::reflect`].
    pub reflect: bool,
    /// [`ClearanceCritic::span_floor_m`] as a fraction of the clearance cap (IDWA 1, DWA 0).
    pub span_floor: f64,
}

impl GateOptions {
    /// The family's defaults.
    pub fn for_kind(kind: PlannerKind) -> Self {
        match kind {
            PlannerKind::Dwa => GateOptions {
                tiered: false,
                tier_tolerance_s: 0.0,
                extension_s: 0.0,
                reflect: false,
                span_floor: 0.0,
            },
            PlannerKind::Idwa => GateOptions {
                tiered: true,
                tier_tolerance_s: 0.0,
                extension_s: 2.0,
                reflect: true,
                span_floor: 1.0,
            },
        }
    }

    /// The clearance critic with these options and score cap `cap_m`.
    pub fn critic(&self, cap_m: f64) -> ClearanceCritic {
        let mut c = ClearanceCritic::new(cap_m);
        c.tiered = self.tiered;
        c.tier_tolerance_s = self.tier_tolerance_s.max(0.0);
        c.extension_s = self.extension_s.max(0.0);
        c.reflect = self.reflect;
        c.span_floor_m = self.span_floor.max(0.0) * cap_m;
        c
    }
}

/// Overrides of the clearance gate's [`GateOptions`] (missing ones keep the family's default).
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
}

impl GateParams {
    /// The family's defaults with these overrides; errors name `planner.gate.<key>`.
    pub fn resolve(&self, kind: PlannerKind) -> crate::Result<GateOptions> {
        let mut g = GateOptions::for_kind(kind);
        for (key, v, slot) in [
            (
                "planner.gate.tier_tolerance_s",
                self.tier_tolerance_s,
                &mut g.tier_tolerance_s,
            ),
            (
                "planner.gate.extension_s",
                self.extension_s,
                &mut g.extension_s,
            ),
            (
                "planner.gate.span_floor",
                self.span_floor,
                &mut g.span_floor,
            ),
        ] {
            if let Some(v) = v {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(crate::Error::param(key, v, "must be finite and ≥ 0"));
                }
                *slot = v;
            }
        }
        g.tiered = self.tiered.unwrap_or(g.tiered);
        g.reflect = self.reflect.unwrap_or(g.reflect);
        Ok(g)
    }
}

/// Planner parameters (the `planner` block of a scenario, minus the name).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerParams {
    /// Weights by critic name (missing ones take the preset's value; 0 disables).
    pub weights: BTreeMap<String, f64>,
    /// The dynamic window's sampling and prediction.
    pub window: WindowParams,
    /// Cap of the clearance term, m (default 2.0).
    pub clearance_cap_m: Option<f64>,
    /// Predict moving obstacles at constant velocity (default: false for DWA, true for IDWA).
    pub predict_obstacles: Option<bool>,
    /// Column normalization (default min–max).
    pub normalization: Normalization,
    /// β1 of Eq. 35 (default 0.5).
    pub beta_distance: Option<f64>,
    /// β2 of Eq. 35 (default 0.5).
    pub beta_angle: Option<f64>,
    /// Overrides of the clearance gate (default: the family's [`GateOptions`]).
    pub gate: GateParams,
}

/// A DWA-family local planner with reusable buffers.
#[derive(Debug)]
pub struct LocalPlanner {
    kind: PlannerKind,
    /// The robot's limits.
    pub limits: RobotLimits,
    /// Window parameters.
    pub window: WindowParams,
    /// Whether moving obstacles are predicted along the rollouts.
    pub predict_obstacles: bool,
    /// The critics and weights.
    pub evaluator: Evaluator,
    cmds: Vec<(f64, f64)>,
    rollouts: Rollouts,
    clearance_cap_m: f64,
}

impl LocalPlanner {
    /// Builds a planner of `kind` with `params`; errors name `planner.<key>`.
    pub fn new(
        kind: PlannerKind,
        limits: RobotLimits,
        params: &PlannerParams,
    ) -> crate::Result<Self> {
        params.window.validate("planner.window.")?;
        let cap = params.clearance_cap_m.unwrap_or(2.0);
        if !(cap.is_finite() && cap > 0.0) {
            return Err(crate::Error::param(
                "planner.clearance_cap_m",
                cap,
                "must be > 0",
            ));
        }
        let mut dz = DangerZoneCritic::default();
        for (k, v, slot) in [
            (
                "planner.beta_distance",
                params.beta_distance,
                &mut dz.beta_distance,
            ),
            ("planner.beta_angle", params.beta_angle, &mut dz.beta_angle),
        ] {
            if let Some(v) = v {
                if !v.is_finite() {
                    return Err(crate::Error::param(k, v, "must be finite"));
                }
                *slot = v;
            }
        }
        let names = kind.critic_names();
        let defaults: &[(&str, f64)] = match kind {
            PlannerKind::Dwa => &DWA_WEIGHTS,
            PlannerKind::Idwa => &IDWA_WEIGHTS,
        };
        for (k, &w) in &params.weights {
            if !names.contains(&k.as_str()) {
                return Err(crate::Error::param(
                    format!("planner.weights.{k}"),
                    w,
                    format!(
                        "unknown critic for {} (known: {})",
                        kind.label(),
                        names.join(", ")
                    ),
                ));
            }
            if !(w.is_finite() && w >= 0.0) {
                return Err(crate::Error::param(
                    format!("planner.weights.{k}"),
                    w,
                    "must be ≥ 0",
                ));
            }
        }
        let weight = |name: &str| {
            params.weights.get(name).copied().unwrap_or_else(|| {
                defaults
                    .iter()
                    .find(|(n, _)| *n == name)
                    .map_or(0.0, |x| x.1)
            })
        };
        let clearance = params.gate.resolve(kind)?.critic(cap);
        let mut ev = Evaluator::new(params.normalization)
            .with(Box::new(clearance), weight("clearance"))
            .with(Box::new(HeadingCritic), weight("heading"))
            .with(Box::new(VelocityCritic), weight("velocity"));
        if kind == PlannerKind::Idwa {
            ev = ev
                .with(Box::new(PathFollowingCritic), weight("path_following"))
                .with(Box::new(GoalDistanceCritic), weight("goal_distance"))
                .with(Box::new(dz), weight("danger_zone"));
        }
        Ok(LocalPlanner {
            kind,
            limits,
            window: params.window,
            predict_obstacles: params
                .predict_obstacles
                .unwrap_or(kind == PlannerKind::Idwa),
            evaluator: ev,
            cmds: Vec::new(),
            rollouts: Rollouts::default(),
            clearance_cap_m: cap,
        })
    }

    /// Replaces the clearance gate's options (see [`GateOptions`]).
    pub fn set_gate(&mut self, gate: GateOptions) {
        let w = self
            .evaluator
            .weights()
            .iter()
            .find(|(n, _)| *n == "clearance")
            .map_or(0.0, |x| x.1);
        self.evaluator
            .replace(Box::new(gate.critic(self.clearance_cap_m)), w);
    }

    /// The planner family.
    pub fn kind(&self) -> PlannerKind {
        self.kind
    }

    /// "DWA" or "IDWA".
    pub fn label(&self) -> &'static str {
        self.kind.label()
    }

    /// The rollouts of the last cycle.
    pub fn rollouts(&self) -> &Rollouts {
        &self.rollouts
    }

    /// One control cycle: the command for `obs` (and, if `record`, the full table).
    ///
    /// ```
    /// use manoa_core::GridMap;
    /// use manoa_core::local::{dwa, Observation, RobotLimits, RobotState, WindowParams};
    /// let map = GridMap::new(10, 10, 1.0).unwrap();
    /// let mut p = dwa(RobotLimits::default(), WindowParams::default());
    /// let obs = Observation {
    ///     map: &map,
    ///     state: RobotState::at_rest(2.0, 2.0, 0.0),
    ///     interim_start_m: [2.0, 2.0],
    ///     interim_goal_m: [8.0, 2.0],
    ///     obstacles: &[],
    /// };
    /// let d = p.command(&obs, false);
    /// assert!(!d.braking && d.v_mps > 0.0);
    /// ```
    pub fn command(&mut self, obs: &Observation<'_>, record: bool) -> Decision {
        let dt = self.window.dt_s;
        let win = DynamicWindow::new(&obs.state, &self.limits, dt);
        win.sample(
            self.window.v_resolution_mps,
            self.window.yaw_rate_resolution_rps,
            &mut self.cmds,
        );
        self.rollouts
            .generate(&obs.state, &self.cmds, self.window.steps(), dt);
        let ctx = LocalContext {
            map: obs.map,
            state: obs.state,
            limits: self.limits,
            interim_start_m: obs.interim_start_m,
            interim_goal_m: obs.interim_goal_m,
            obstacles: obs.obstacles,
            predict_obstacles: self.predict_obstacles,
            rollouts: &self.rollouts,
        };
        let out = self.evaluator.evaluate(&ctx, record);
        let (v, w, braking) = match out.best {
            Some(c) => (self.rollouts.v_mps[c], self.rollouts.omega_rps[c], false),
            None => {
                let (v, w) = self.limits.brake(&obs.state, dt);
                (v, w, true)
            }
        };
        Decision {
            v_mps: v,
            omega_rps: w,
            braking,
            candidates: self.cmds.len(),
            admissible: out.admissible,
            rejections: out.rejections,
            evaluation: out.evaluation,
        }
    }
}

/// Classic DWA (Eq. 22) with the default weights [`DWA_WEIGHTS`]; moving obstacles are seen
/// where they are at each cycle.
pub fn dwa(limits: RobotLimits, window: WindowParams) -> LocalPlanner {
    LocalPlanner::new(
        PlannerKind::Dwa,
        limits,
        &PlannerParams {
            window,
            ..Default::default()
        },
    )
    .expect("default DWA parameters are valid")
}

/// IDWA (Eq. 47) with the default weights [`IDWA_WEIGHTS`]; moving obstacles are predicted.
pub fn idwa(limits: RobotLimits, window: WindowParams) -> LocalPlanner {
    LocalPlanner::new(
        PlannerKind::Idwa,
        limits,
        &PlannerParams {
            window,
            ..Default::default()
        },
    )
    .expect("default IDWA parameters are valid")
}
