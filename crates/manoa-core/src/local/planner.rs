//! The local planner: window → rollouts → critics → command; its critics, weights and
//! parameters from a preset ([`crate::local::presets`]) with the scenario's overrides.

use super::context::{LocalContext, Observation};
use super::critics::clearance_gate::{GateOptions, GateParams, escape_targets};
use super::critics::{self, ClearanceCritic, CriticDef, CriticParams, ParamValue, clearance};
use super::evaluator::{Decision, Evaluator, Normalization, Outcome};
pub use super::predict::Predict;
use super::prediction::Prediction;
use super::presets::{self, Preset};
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
    /// The preset of this planner (its critics, weights, parameters and prediction).
    pub fn preset(self) -> &'static Preset {
        match self {
            PlannerKind::Dwa => &presets::DWA,
            PlannerKind::Idwa => &presets::IDWA,
            PlannerKind::IdwaPlus => &presets::IDWA_PLUS,
        }
    }

    /// The tables' spelling: "DWA", "IDWA" or "IDWA+".
    pub fn label(self) -> &'static str {
        self.preset().label
    }

    /// The registry name: "dwa", "idwa" or "idwa-plus".
    pub fn name(self) -> &'static str {
        self.preset().name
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

    /// The default prediction of moving obstacles (the preset's).
    pub fn default_predict(self) -> Predict {
        self.preset().predict
    }

    /// The critic names of this preset, in evaluation order.
    pub fn critic_names(self) -> Vec<&'static str> {
        self.preset().critic_names()
    }

    /// The preset's clearance gate (its clearance line, [`crate::local::presets`]).
    pub fn gate(self) -> GateOptions {
        let p = self.preset().params_of("clearance").unwrap_or_default();
        GateOptions::from_params(&p).expect("the presets' gate parameters are valid")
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
    /// Overrides of the clearance gate (default: the preset's [`GateOptions`]); the older
    /// spelling of `critics.clearance.<name>`.
    pub gate: GateParams,
    /// Critics by name, each `{weight: W, PARAM: V, ...}`: the preset's critics' weights and
    /// parameters, or a registered critic the preset does not run (then `weight` is required),
    /// appended after the preset's in the order of [`critics::CRITICS`]. See
    /// [`PlannerParams::resolve_critics`] for how it combines with the other keys.
    pub critics: BTreeMap<String, BTreeMap<String, ParamValue>>,
}

/// One critic of a planner, resolved: its registry entry, weight and parameters.
#[derive(Debug, Clone)]
pub struct ResolvedCritic {
    /// The registry entry.
    pub def: &'static CriticDef,
    /// The weight (≥ 0).
    pub weight: f64,
    /// The key that gave the weight, if not the preset (`planner.weights.<name>` or
    /// `planner.critics.<name>.weight`).
    pub weight_key: Option<String>,
    /// The parameters (each with the key that gave it).
    pub params: CriticParams,
}

/// Whether `key` was given by the scenario (not by a preset).
fn user_key(key: Option<&str>) -> Option<&str> {
    key.filter(|k| k.starts_with("planner."))
}

impl PlannerParams {
    /// The planner's critics: the preset's lines in order, then the overrides — `weights`,
    /// `clearance_cap_m` (= `critics.clearance.cap_m`), `beta_distance` / `beta_angle`
    /// (= `critics.danger_zone.<name>`), `gate.<name>` (= `critics.clearance.<name>`) and
    /// `critics`. The same setting given under both spellings is an error naming both keys;
    /// `predict`, when given, sets the clearance gate's `reflect` whatever else says (as
    /// before `critics`). Errors name the key (`planner.critics.NAME.PARAM`) and list the known
    /// names. A flat key whose critic the preset does not run (DWA's `beta_distance`) is
    /// checked and has no effect, as before.
    pub fn resolve_critics(&self, kind: PlannerKind) -> crate::Result<Vec<ResolvedCritic>> {
        let preset = kind.preset();
        let mut list: Vec<ResolvedCritic> = Vec::with_capacity(preset.critics.len());
        for line in preset.critics {
            list.push(ResolvedCritic {
                def: critics::find(line.critic).expect("preset critics are registered"),
                weight: line.weight,
                weight_key: None,
                params: preset.params_of(line.critic).unwrap_or_default(),
            });
        }
        let names = preset.critic_names();
        for (k, &w) in &self.weights {
            let key = format!("planner.weights.{k}");
            let Some(c) = list.iter_mut().find(|c| c.def.name == k) else {
                return Err(crate::Error::param(
                    key,
                    w,
                    format!(
                        "unknown critic for {} (known: {})",
                        kind.label(),
                        names.join(", ")
                    ),
                ));
            };
            if !(w.is_finite() && w >= 0.0) {
                return Err(crate::Error::param(key, w, "must be ≥ 0"));
            }
            c.weight = w;
            c.weight_key = Some(key);
        }
        // the flat keys of older scenarios: (critic, parameter, value, key)
        let mut flat: Vec<(&str, &str, ParamValue, String)> = Vec::new();
        let num = |v: Option<f64>| v.map(ParamValue::Number);
        for (critic, name, v, key) in [
            (
                "clearance",
                "cap_m",
                num(self.clearance_cap_m),
                "clearance_cap_m",
            ),
            (
                "danger_zone",
                "beta_distance",
                num(self.beta_distance),
                "beta_distance",
            ),
            (
                "danger_zone",
                "beta_angle",
                num(self.beta_angle),
                "beta_angle",
            ),
        ] {
            if let Some(v) = v {
                flat.push((critic, name, v, format!("planner.{key}")));
            }
        }
        for (name, v) in self.gate.given() {
            flat.push(("clearance", name, v, format!("planner.gate.{name}")));
        }
        for (critic, name, v, key) in flat {
            match list.iter_mut().find(|c| c.def.name == critic) {
                Some(c) => c.params.set(name, v, key),
                None => {
                    // not run by this preset: checked, as before, and dropped
                    let mut p = CriticParams::default();
                    p.set(name, v, key);
                    let def = critics::find(critic).expect("registered");
                    (def.build)(&p)?;
                }
            }
        }
        for (name, values) in &self.critics {
            let path = format!("planner.critics.{name}");
            let Some(def) = critics::find(name) else {
                return Err(crate::Error::param(
                    path,
                    name,
                    format!("unknown critic (known: {})", critics::names().join(", ")),
                ));
            };
            let k = match list.iter().position(|c| c.def.name == def.name) {
                Some(k) => k,
                None => {
                    if !values.contains_key("weight") {
                        return Err(crate::Error::param(
                            format!("{path}.weight"),
                            "(missing)",
                            format!(
                                "required: {name} is not in the {} preset (its critics: {})",
                                preset.name,
                                names.join(", ")
                            ),
                        ));
                    }
                    list.push(ResolvedCritic {
                        def,
                        weight: 0.0,
                        weight_key: None,
                        params: CriticParams::default(),
                    });
                    list.len() - 1
                }
            };
            let c = &mut list[k];
            for (param, &v) in values {
                let key = format!("{path}.{param}");
                if param == "weight" {
                    let w = match v {
                        ParamValue::Number(w) if w.is_finite() && w >= 0.0 => w,
                        ParamValue::Number(_) => {
                            return Err(crate::Error::param(key, v, "must be ≥ 0"));
                        }
                        ParamValue::Bool(_) => {
                            return Err(crate::Error::param(key, v, "expected a number"));
                        }
                    };
                    if let Some(other) = &c.weight_key {
                        return Err(crate::Error::param(
                            key,
                            v,
                            format!("{other} gives the same weight: keep one of the two"),
                        ));
                    }
                    c.weight = w;
                    c.weight_key = Some(key);
                    continue;
                }
                if !def.params.contains(&param.as_str()) {
                    let known = if def.params.is_empty() {
                        "weight; no parameters".to_string()
                    } else {
                        format!("weight, {}", def.params.join(", "))
                    };
                    return Err(crate::Error::param(
                        key,
                        v,
                        format!("unknown parameter of {name} (known: {known})"),
                    ));
                }
                if let Some(other) = user_key(c.params.key(param)) {
                    return Err(crate::Error::param(
                        key,
                        v,
                        format!("{other} gives the same parameter: keep one of the two"),
                    ));
                }
                c.params.set(param, v, key);
            }
        }
        if let Some(p) = self.predict {
            // `predict: reflect` is the gate's `reflect` (and any other value clears it)
            if let Some(c) = list.iter_mut().find(|c| c.def.name == "clearance") {
                c.params.set(
                    "reflect",
                    ParamValue::Bool(p == Predict::Reflect),
                    "planner.predict",
                );
            }
        }
        Ok(list)
    }

    /// The clearance gate's options after every override (the classic rule if the planner
    /// runs no clearance critic).
    pub fn resolve_gate(&self, kind: PlannerKind) -> crate::Result<GateOptions> {
        let list = self.resolve_critics(kind)?;
        match list.iter().find(|c| c.def.name == clearance::DEF.name) {
            Some(c) => GateOptions::from_params(&c.params),
            None => Ok(GateOptions::default()),
        }
    }

    /// The gate's extension past the rollout, s (0 if the parameters are invalid), and the key
    /// that gave it (`planner.gate.extension_s` when a preset did).
    pub fn gate_extension(&self, kind: PlannerKind) -> (f64, String) {
        let key = self.resolve_critics(kind).ok().and_then(|list| {
            let c = list
                .into_iter()
                .find(|c| c.def.name == clearance::DEF.name)?;
            user_key(c.params.key("extension_s")).map(str::to_string)
        });
        let s = self.resolve_gate(kind).map_or(0.0, |g| g.extension_s);
        (
            s,
            key.unwrap_or_else(|| "planner.gate.extension_s".to_string()),
        )
    }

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
    /// The critics and weights.
    pub evaluator: Evaluator,
    cmds: Vec<(f64, f64)>,
    rollouts: Rollouts,
    /// The later stages of [`crate::local::Refine`]: one stage's commands and rollouts, and
    /// the commands scored so far this cycle.
    fine_cmds: Vec<(f64, f64)>,
    fine: Rollouts,
    seen_cmds: Vec<(f64, f64)>,
    /// How the moving obstacles are predicted: the scenario's `predict` (or the preset's),
    /// `reflect` when the gate's [`GateOptions::reflect`] is on and obstacles are predicted.
    predict: Predict,
    /// The cycle's shared prediction, and how many poses the critics read of it.
    prediction: Prediction,
    prediction_poses: usize,
    clearance_cap_m: f64,
    /// [`GateOptions::escape`].
    escape: bool,
    /// Coarse-to-fine sampling's coarse steps this cycle, if on ([`WindowParams::resolve_refine`]).
    refine: Option<crate::local::Refine>,
    /// When coarse-to-fine sampling is on ([`LocalPlanner::follow_plan`] sets `refine` from it).
    refine_mode: crate::local::RefineMode,
}

impl LocalPlanner {
    /// Builds a planner of `kind` with `params`; errors name `planner.<key>`.
    pub fn new(
        kind: PlannerKind,
        limits: RobotLimits,
        params: &PlannerParams,
    ) -> crate::Result<Self> {
        params.window.validate("planner.window.")?;
        let predict = params.resolve_predict(kind)?;
        let list = params.resolve_critics(kind)?;
        let mut ev = Evaluator::new(params.normalization);
        let mut cap = clearance::DEFAULT_CAP_M;
        for c in &list {
            if c.def.name == clearance::DEF.name {
                cap = clearance::cap_m(&c.params)?;
            }
            ev = ev.with((c.def.build)(&c.params)?, c.weight);
        }
        let escape = ev.escapes();
        let reflect = match list.iter().find(|c| c.def.name == clearance::DEF.name) {
            Some(c) => GateOptions::from_params(&c.params)?.reflect,
            None => false,
        };
        let refine_mode = params.window.resolve_refine(kind.preset().refine);
        let mut p = LocalPlanner {
            kind,
            limits,
            window: params.window,
            evaluator: ev,
            cmds: Vec::new(),
            rollouts: Rollouts::default(),
            fine_cmds: Vec::new(),
            fine: Rollouts::default(),
            seen_cmds: Vec::new(),
            predict,
            prediction: Prediction::default(),
            prediction_poses: 0,
            clearance_cap_m: cap,
            escape,
            refine: refine_mode.always,
            refine_mode,
        };
        p.set_prediction(predict, reflect);
        Ok(p)
    }

    /// The effective prediction from the planner's and the gate's `reflect`, and the poses the
    /// critics read.
    fn set_prediction(&mut self, predict: Predict, reflect: bool) {
        self.predict = match predict {
            Predict::Snapshot => Predict::Snapshot,
            _ if reflect => Predict::Reflect,
            p => p,
        };
        self.prediction_poses = self
            .evaluator
            .predicted_poses(self.window.steps(), self.window.dt_s);
    }

    /// How the moving obstacles are predicted along the rollouts (snapshot, constant velocity
    /// or reflected).
    pub fn predict(&self) -> Predict {
        self.predict
    }

    /// Whether moving obstacles are predicted along the rollouts (not a snapshot).
    pub fn predicts_obstacles(&self) -> bool {
        self.predict != Predict::Snapshot
    }

    /// Replaces the clearance gate's options (see [`GateOptions`]).
    pub fn set_gate(&mut self, gate: GateOptions) {
        let w = self
            .evaluator
            .weights()
            .iter()
            .find(|(n, _)| *n == "clearance")
            .map_or(0.0, |x| x.1);
        self.evaluator.replace(
            Box::new(ClearanceCritic::with_gate(&gate, self.clearance_cap_m)),
            w,
        );
        self.escape = gate.escape;
        // the planner's own prediction (`reflect` only ever came from the gate)
        let base = match self.predict {
            Predict::Reflect => Predict::ConstantVelocity,
            p => p,
        };
        self.set_prediction(base, gate.reflect);
    }

    /// The coarse steps of coarse-to-fine sampling, if on ([`crate::local::Refine`]).
    pub fn refine(&self) -> Option<crate::local::Refine> {
        self.refine
    }

    /// Tells the planner whether its robot drives a timed plan this cycle (prioritized
    /// coordination): with [`crate::local::RefineSetting::Auto`] coarse-to-fine sampling is on
    /// exactly then; otherwise nothing changes.
    pub fn follow_plan(&mut self, on_plan: bool) {
        if let Some(r) = self.refine_mode.on_plan {
            self.refine = on_plan.then_some(r);
        }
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
        let fine_res = [
            self.window.v_resolution_mps,
            self.window.yaw_rate_resolution_rps,
        ];
        let coarse = self.refine.map_or(fine_res, |r| r.coarse());
        win.sample(coarse[0], coarse[1], &mut self.cmds);
        self.rollouts
            .generate(&obs.state, &self.cmds, self.window.steps(), dt);
        self.prediction.compute(
            obs.map,
            obs.obstacles,
            self.predict,
            self.prediction_poses,
            dt,
        );
        let ctx = context(obs, self.limits, &self.prediction, &self.rollouts);
        let mut out = self.evaluator.evaluate(&ctx, record);
        let fell_back = self.refine.is_some() && (out.threatened || out.best.is_none());
        if fell_back {
            // nothing on the coarse lattice free of contact (or admissible): the full lattice
            // decides this cycle, escape and braking included, as without refinement
            win.sample(fine_res[0], fine_res[1], &mut self.cmds);
            self.rollouts
                .generate(&obs.state, &self.cmds, self.window.steps(), dt);
            let ctx = context(obs, self.limits, &self.prediction, &self.rollouts);
            out = self.evaluator.evaluate(&ctx, record);
        }
        let mut ramped = false;
        let threatened = out.threatened;
        if self.escape && out.threatened {
            // escape: add ramped targets across the speed range (see GateOptions::escape)
            let range = (self.limits.min_speed_mps, self.limits.max_speed_mps);
            if escape_targets(&mut self.cmds, range, (win.v_min_mps, win.v_max_mps)) {
                self.rollouts.generate_ramped(
                    &obs.state,
                    &self.cmds,
                    self.window.steps(),
                    dt,
                    self.limits.max_accel_mps2,
                );
                let ctx = context(obs, self.limits, &self.prediction, &self.rollouts);
                out = self.evaluator.evaluate(&ctx, record);
                ramped = true;
            }
        }
        let mut candidates = self.cmds.len();
        let mut fine_best: Option<(f64, f64)> = None;
        if let (Some(refine), Some(c), false, false, false) =
            (self.refine, out.best, ramped, threatened, fell_back)
        {
            // the later stages of coarse-to-fine sampling (Refine): each the next lattice within
            // half the previous stage's step of its winner, scored with stage 1's scales
            let mut centre = (self.rollouts.v_mps[c], self.rollouts.omega_rps[c]);
            let mut prev = coarse;
            let mut seen = std::mem::take(&mut self.seen_cmds);
            seen.clear();
            seen.extend_from_slice(&self.cmds);
            let scales = self.evaluator.scales().to_vec();
            for res in refine.later_stages(fine_res) {
                self.fine_cmds.clear();
                self.fine_cmds.push(centre);
                let half = [prev[0] / 2.0, prev[1] / 2.0];
                prev = res;
                win.sample_near(centre, half, res, &mut self.fine_cmds);
                // none that an earlier stage scored already
                let mut k = 0;
                self.fine_cmds.retain(|c| {
                    k += 1;
                    k == 1 || !seen.contains(c)
                });
                if self.fine_cmds.len() > 1 {
                    candidates += self.fine_cmds.len() - 1;
                    seen.extend_from_slice(&self.fine_cmds[1..]);
                    self.fine
                        .generate(&obs.state, &self.fine_cmds, self.window.steps(), dt);
                    let ctx = context(obs, self.limits, &self.prediction, &self.fine);
                    let fine = self.evaluator.evaluate_scaled(&ctx, record, Some(&scales));
                    if fine.best.is_some() {
                        out = merge_stages(out, fine);
                        let b = out.best.expect("a winner");
                        centre = (self.fine.v_mps[b], self.fine.omega_rps[b]);
                        fine_best = Some(centre);
                    }
                }
            }
            self.seen_cmds = seen;
        }
        let (v, w, braking) = match (fine_best, out.best) {
            (Some((v, w)), _) => (v, w, false),
            // a ramped target: its first step (the window's nearest speed)
            (None, Some(c)) if ramped => (
                self.rollouts.v_mps[c].clamp(win.v_min_mps, win.v_max_mps),
                self.rollouts.omega_rps[c],
                false,
            ),
            (None, Some(c)) => (self.rollouts.v_mps[c], self.rollouts.omega_rps[c], false),
            (None, None) => {
                let (v, w) = self.limits.brake(&obs.state, dt);
                (v, w, true)
            }
        };
        Decision {
            v_mps: v,
            omega_rps: w,
            braking,
            threatened,
            candidates,
            admissible: out.admissible,
            rejections: out.rejections,
            evaluation: out.evaluation,
        }
    }
}

/// The outcome of coarse-to-fine sampling after one more stage, from the outcome so far
/// (`first`: stage 1's, or the stages' before merged) and the next stage's (`second`): the next
/// stage's winner (an index into its candidates, the previous winner being its first), both
/// outcomes' admissible candidates and rejections (the previous winner once), and the record's
/// rows of both (the next stage's after the earlier ones, without the repeated winner).
fn merge_stages(first: Outcome, second: Outcome) -> Outcome {
    let mut rejections = first.rejections;
    for (name, reason, n) in second.rejections {
        match rejections
            .iter_mut()
            .find(|(n2, r2, _)| *n2 == name && *r2 == reason)
        {
            Some(e) => e.2 += n,
            None => rejections.push((name, reason, n)),
        }
    }
    rejections.sort();
    let evaluation = match (first.evaluation, second.evaluation) {
        (Some(mut a), Some(b)) => {
            let base = a.rows.len();
            let w1 = a.winner;
            a.rows.extend(b.rows.into_iter().skip(1));
            a.winner = match b.winner {
                Some(0) | None => w1,
                Some(r) => Some(base + r - 1),
            };
            Some(a)
        }
        (a, _) => a,
    };
    Outcome {
        best: second.best,
        admissible: first.admissible + second.admissible.saturating_sub(1),
        rejections,
        evaluation,
        threatened: first.threatened,
    }
}

/// What the critics read in one cycle: the observation, the robot's limits, the rollouts.
fn context<'a>(
    obs: &Observation<'a>,
    limits: RobotLimits,
    prediction: &'a Prediction,
    rollouts: &'a Rollouts,
) -> LocalContext<'a> {
    LocalContext {
        map: obs.map,
        state: obs.state,
        limits,
        interim_start_m: obs.interim_start_m,
        interim_goal_m: obs.interim_goal_m,
        obstacles: obs.obstacles,
        prediction,
        rollouts,
    }
}

/// Classic DWA (Eq. 22), the preset [`presets::DWA`]; moving obstacles are seen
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

/// The paper's IDWA (Eq. 47), the preset [`presets::IDWA`]; moving obstacles are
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

/// IDWA+ (ours), the preset [`presets::IDWA_PLUS`]: IDWA with our clearance gate; moving obstacles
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
