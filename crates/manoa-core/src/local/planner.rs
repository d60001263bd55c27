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

/// Which local planner: the paper's two and our variant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlannerKind {
    /// Classic DWA (Eq. 22): heading, clearance, velocity; moving obstacles as a snapshot.
    Dwa,
    /// IDWA as the paper describes it (Eq. 47): DWA + path_following, goal_distance,
    /// danger_zone; obstacles predicted at constant velocity; the classic admissibility rule,
    /// no gate of ours.
    Idwa,
    /// IDWA+ (ours): IDWA + our clearance gate (time-to-contact tiers, a 2 s extension past the
    /// rollout); obstacles predicted at constant velocity (reflections off the known map only
    /// with `predict: reflect`).
    IdwaPlus,
}

/// The registry names of the local planners, as scenario files spell them.
pub const LOCAL_PLANNER_NAMES: [&str; 3] = ["dwa", "idwa", "idwa-plus"];

impl PlannerKind {
    /// The tables' spelling: "DWA", "IDWA" or "IDWA+".
    pub fn label(self) -> &'static str {
        match self {
            PlannerKind::Dwa => "DWA",
            PlannerKind::Idwa => "IDWA",
            PlannerKind::IdwaPlus => "IDWA+",
        }
    }

    /// The registry name: "dwa", "idwa" or "idwa-plus".
    pub fn name(self) -> &'static str {
        match self {
            PlannerKind::Dwa => "dwa",
            PlannerKind::Idwa => "idwa",
            PlannerKind::IdwaPlus => "idwa-plus",
        }
    }

    /// Parses a name or label: "dwa", "idwa", "idwa-plus" / "idwa+" (any case).
    pub fn parse(name: &str) -> Option<Self> {
        match name.to_ascii_lowercase().as_str() {
            "dwa" => Some(PlannerKind::Dwa),
            "idwa" => Some(PlannerKind::Idwa),
            "idwa-plus" | "idwa+" => Some(PlannerKind::IdwaPlus),
            _ => None,
        }
    }

    /// Whether the planner has IDWA's three terms (IDWA and IDWA+).
    pub fn has_idwa_terms(self) -> bool {
        self != PlannerKind::Dwa
    }

    /// The default prediction of moving obstacles.
    pub fn default_predict(self) -> Predict {
        match self {
            PlannerKind::Dwa => Predict::Snapshot,
            _ => Predict::ConstantVelocity,
        }
    }

    /// The critic names of this family, in evaluation order.
    pub fn critic_names(self) -> &'static [&'static str] {
        match self {
            PlannerKind::Dwa => &["clearance", "heading", "velocity"],
            PlannerKind::Idwa | PlannerKind::IdwaPlus => &[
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

/// How a local planner predicts the moving obstacles along its rollouts: what it knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Predict {
    /// Where they are now (classic DWA's snapshot).
    Snapshot,
    /// Straight on at their current velocity: what a robot with a tracker knows.
    ConstantVelocity,
    /// At their velocity with reflections off the known map's border and blocked cells: the
    /// simulator's own rule, an oracle (IDWA+'s clearance gate only; never a default).
    Reflect,
}

impl Predict {
    /// The scenario spelling: "snapshot", "constant_velocity" or "reflect".
    pub fn as_str(self) -> &'static str {
        match self {
            Predict::Snapshot => "snapshot",
            Predict::ConstantVelocity => "constant_velocity",
            Predict::Reflect => "reflect",
        }
    }
}

/// Options of the clearance gate that differ between the planners (see
/// [`ClearanceCritic`]): classic DWA and the paper's IDWA remove every rollout that meets an
/// obstacle within `Δt` and brake when none is left; IDWA+ also checks the obstacles 2 s past
/// the rollout's end and keeps the latest-contact tier when no rollout is contact-free. IDWA and
/// IDWA+ floor the clearance column's normalization span (our reading of Eq. 47's
/// normalization), DWA does not.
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
    /// [`ClearanceCritic::growth_mps`], m/s.
    pub growth_mps: f64,
    /// Escape (IDWA+, ours): when no candidate of the window is free of contact over the
    /// horizon, the planner also scores speed *targets* across the robot's whole speed range
    /// (every [`ESCAPE_V_STEP_MPS`]), each rolled out ramping to its target at the acceleration
    /// limit ([`Rollouts::generate_ramped`]), and commands the first step toward the best. The
    /// one-step window alone cannot see that a robot at rest escapes an approaching obstacle by
    /// accelerating: its slow rollouts all meet it, and it stood still until hit.
    pub escape: bool,
}

/// The speed step of the escape targets, m/s ([`GateOptions::escape`]).
pub const ESCAPE_V_STEP_MPS: f64 = 0.05;

impl GateOptions {
    /// The planner's defaults: no gate for DWA and IDWA (IDWA with the span floor of its
    /// normalization), ours for IDWA+.
    pub fn for_kind(kind: PlannerKind) -> Self {
        match kind {
            PlannerKind::Dwa => GateOptions {
                tiered: false,
                tier_tolerance_s: 0.0,
                extension_s: 0.0,
                reflect: false,
                span_floor: 0.0,
                growth_mps: 0.0,
                escape: false,
            },
            // the span floor is our reading of the normalization of IDWA's clearance term (Eq. 47),
            // not a part of the gate: with plain min–max a robot at rest 1 m from a wall never
            // starts (see docs/paper-notes.md, "Eq. 22 / Eq. 47")
            PlannerKind::Idwa => GateOptions {
                tiered: false,
                tier_tolerance_s: 0.0,
                extension_s: 0.0,
                reflect: false,
                span_floor: 1.0,
                growth_mps: 0.0,
                escape: false,
            },
            PlannerKind::IdwaPlus => GateOptions {
                tiered: true,
                tier_tolerance_s: 0.0,
                extension_s: 2.0,
                reflect: false,
                span_floor: 1.0,
                growth_mps: 0.0,
                escape: true,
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
        c.growth_mps = self.growth_mps.max(0.0);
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
    /// [`GateOptions::growth_mps`]: growth of the predicted obstacles' radius, m/s (≥ 0).
    pub growth_mps: Option<f64>,
    /// [`GateOptions::escape`]: when nothing in the window is free of contact, also score
    /// ramped speed targets across the whole speed range.
    pub escape: Option<bool>,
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
            (
                "planner.gate.growth_mps",
                self.growth_mps,
                &mut g.growth_mps,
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
        g.escape = self.escape.unwrap_or(g.escape);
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
    /// Predict moving obstacles at constant velocity (default: false for DWA, true for IDWA and
    /// IDWA+); an older spelling of `predict` (`false` = snapshot, `true` = constant velocity).
    pub predict_obstacles: Option<bool>,
    /// How moving obstacles are predicted (default: [`PlannerKind::default_predict`]);
    /// `reflect` also sets the gate's `reflect`.
    pub predict: Option<Predict>,
    /// Column normalization (default min–max).
    pub normalization: Normalization,
    /// β1 of Eq. 35 (default 0.5).
    pub beta_distance: Option<f64>,
    /// β2 of Eq. 35 (default 0.5).
    pub beta_angle: Option<f64>,
    /// Overrides of the clearance gate (default: the family's [`GateOptions`]).
    pub gate: GateParams,
}

impl PlannerParams {
    /// The prediction: `predict`, else `predict_obstacles`, else the planner's default; the
    /// two keys must agree when both are given (errors name `planner.predict`).
    pub fn resolve_predict(&self, kind: PlannerKind) -> crate::Result<Predict> {
        let old = self.predict_obstacles.map(|p| {
            if p {
                Predict::ConstantVelocity
            } else {
                Predict::Snapshot
            }
        });
        match (self.predict, old) {
            (Some(p), Some(o)) if (p == Predict::Snapshot) != (o == Predict::Snapshot) => {
                Err(crate::Error::param(
                    "planner.predict",
                    p.as_str(),
                    format!(
                        "contradicts planner.predict_obstacles = {}",
                        self.predict_obstacles.unwrap_or(false)
                    ),
                ))
            }
            (Some(p), _) => Ok(p),
            (None, Some(o)) => Ok(o),
            (None, None) => Ok(kind.default_predict()),
        }
    }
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
    /// [`GateOptions::escape`].
    escape: bool,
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
            PlannerKind::Idwa | PlannerKind::IdwaPlus => &IDWA_WEIGHTS,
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
        let predict = params.resolve_predict(kind)?;
        let mut gate = params.gate.resolve(kind)?;
        if params.predict.is_some() {
            gate.reflect = predict == Predict::Reflect;
        }
        let clearance = gate.critic(cap);
        let mut ev = Evaluator::new(params.normalization)
            .with(Box::new(clearance), weight("clearance"))
            .with(Box::new(HeadingCritic), weight("heading"))
            .with(Box::new(VelocityCritic), weight("velocity"));
        if kind.has_idwa_terms() {
            ev = ev
                .with(Box::new(PathFollowingCritic), weight("path_following"))
                .with(Box::new(GoalDistanceCritic), weight("goal_distance"))
                .with(Box::new(dz), weight("danger_zone"));
        }
        Ok(LocalPlanner {
            kind,
            limits,
            window: params.window,
            predict_obstacles: predict != Predict::Snapshot,
            evaluator: ev,
            cmds: Vec::new(),
            rollouts: Rollouts::default(),
            clearance_cap_m: cap,
            escape: gate.escape,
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
        self.escape = gate.escape;
    }

    /// Whether the planner escapes when threatened ([`GateOptions::escape`]).
    pub fn escapes(&self) -> bool {
        self.escape
    }

    /// The planner family.
    pub fn kind(&self) -> PlannerKind {
        self.kind
    }

    /// "DWA", "IDWA" or "IDWA+".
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
        let ctx = context(obs, self.limits, self.predict_obstacles, &self.rollouts);
        let mut out = self.evaluator.evaluate(&ctx, record);
        let mut ramped = false;
        let threatened = out.threatened;
        if self.escape && out.threatened {
            // escape: add ramped targets across the speed range (see GateOptions::escape)
            let v_lo = self.limits.min_speed_mps.min(0.0);
            let v_hi = self.limits.max_speed_mps;
            let k0 = (v_lo / ESCAPE_V_STEP_MPS - 1e-9).ceil() as i64;
            let k1 = (v_hi / ESCAPE_V_STEP_MPS + 1e-9).floor() as i64;
            let mut ws: Vec<f64> = Vec::new();
            for &(_, w) in &self.cmds {
                if ws.last().is_none_or(|&l: &f64| l.to_bits() != w.to_bits()) && !ws.contains(&w) {
                    ws.push(w);
                }
            }
            let n0 = self.cmds.len();
            for k in k0..=k1 {
                let v = k as f64 * ESCAPE_V_STEP_MPS;
                if v < win.v_min_mps - 1e-9 || v > win.v_max_mps + 1e-9 {
                    for &w in &ws {
                        self.cmds.push((v, w));
                    }
                }
            }
            if self.cmds.len() > n0 {
                self.rollouts.generate_ramped(
                    &obs.state,
                    &self.cmds,
                    self.window.steps(),
                    dt,
                    self.limits.max_accel_mps2,
                );
                let ctx = context(obs, self.limits, self.predict_obstacles, &self.rollouts);
                out = self.evaluator.evaluate(&ctx, record);
                ramped = true;
            }
        }
        let (v, w, braking) = match out.best {
            // a ramped target: its first step (the window's nearest speed)
            Some(c) if ramped => (
                self.rollouts.v_mps[c].clamp(win.v_min_mps, win.v_max_mps),
                self.rollouts.omega_rps[c],
                false,
            ),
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
            threatened,
            candidates: self.cmds.len(),
            admissible: out.admissible,
            rejections: out.rejections,
            evaluation: out.evaluation,
        }
    }
}

/// What the critics read in one cycle: the observation, the robot's limits, the rollouts.
fn context<'a>(
    obs: &Observation<'a>,
    limits: RobotLimits,
    predict_obstacles: bool,
    rollouts: &'a Rollouts,
) -> LocalContext<'a> {
    LocalContext {
        map: obs.map,
        state: obs.state,
        limits,
        interim_start_m: obs.interim_start_m,
        interim_goal_m: obs.interim_goal_m,
        obstacles: obs.obstacles,
        predict_obstacles,
        rollouts,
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

/// The paper's IDWA (Eq. 47) with the default weights [`IDWA_WEIGHTS`]; moving obstacles are
/// predicted at constant velocity.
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

/// IDWA+ (ours): IDWA with our clearance gate ([`GateOptions::for_kind`]); moving obstacles
/// predicted at constant velocity.
pub fn idwa_plus(limits: RobotLimits, window: WindowParams) -> LocalPlanner {
    LocalPlanner::new(
        PlannerKind::IdwaPlus,
        limits,
        &PlannerParams {
            window,
            ..Default::default()
        },
    )
    .expect("default IDWA+ parameters are valid")
}
