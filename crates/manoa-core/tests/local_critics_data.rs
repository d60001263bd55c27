//! Critics as data: `planner.critics.NAME.{weight, PARAM}` beside the older keys — the same
//! setting either way gives the same planner, both at once is an error naming both keys, and
//! unknown names are errors naming the key path and listing the known names.

use manoa_core::GridMap;
use manoa_core::local::{
    LocalPlanner, Observation, ObstacleView, ParamValue, PlannerKind, PlannerParams, RobotLimits,
    RobotState,
};
use std::collections::BTreeMap;

/// `planner.critics` from `[(critic, [(param, value)])]`.
fn critics(
    items: &[(&str, &[(&str, ParamValue)])],
) -> BTreeMap<String, BTreeMap<String, ParamValue>> {
    items
        .iter()
        .map(|(c, ps)| {
            (
                c.to_string(),
                ps.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            )
        })
        .collect()
}

fn planner(kind: PlannerKind, p: &PlannerParams) -> LocalPlanner {
    LocalPlanner::new(kind, RobotLimits::default(), p).unwrap()
}

fn err(kind: PlannerKind, p: &PlannerParams) -> String {
    LocalPlanner::new(kind, RobotLimits::default(), p)
        .unwrap_err()
        .to_string()
}

/// Twenty commands of a robot driving past a crossing disc; every decision's bits.
fn drive(mut p: LocalPlanner) -> Vec<(u64, u64, bool)> {
    let map = GridMap::new(10, 10, 1.0).unwrap();
    let mut s = RobotState::at_rest(2.0, 5.0, 0.0);
    let mut o = ObstacleView {
        x_m: 5.0,
        y_m: 2.0,
        vx_mps: 0.0,
        vy_mps: 0.4,
        radius_m: 0.3,
    };
    let mut out = Vec::new();
    for _ in 0..20 {
        let obs = Observation {
            map: &map,
            state: s,
            interim_start_m: [2.0, 5.0],
            interim_goal_m: [8.0, 5.0],
            obstacles: std::slice::from_ref(&o),
        };
        let d = p.command(&obs, false);
        out.push((d.v_mps.to_bits(), d.omega_rps.to_bits(), d.braking));
        s = s.advanced(d.v_mps, d.omega_rps, 0.1);
        o.y_m += o.vy_mps * 0.1;
    }
    out
}

#[test]
fn critics_key_and_older_keys_give_the_same_planner() {
    use ParamValue::{Bool, Number};
    let mut old = PlannerParams::default();
    old.weights.insert("danger_zone".into(), 1.5);
    old.gate.extension_s = Some(0.5);
    old.gate.tiered = Some(false);
    old.clearance_cap_m = Some(1.5);
    old.beta_angle = Some(0.25);
    let new = PlannerParams {
        critics: critics(&[
            (
                "danger_zone",
                &[("weight", Number(1.5)), ("beta_angle", Number(0.25))],
            ),
            (
                "clearance",
                &[
                    ("extension_s", Number(0.5)),
                    ("tiered", Bool(false)),
                    ("cap_m", Number(1.5)),
                ],
            ),
        ]),
        ..Default::default()
    };
    let (a, b) = (
        planner(PlannerKind::IdwaPlus, &old),
        planner(PlannerKind::IdwaPlus, &new),
    );
    assert_eq!(a.evaluator.weights(), b.evaluator.weights());
    let default = drive(planner(PlannerKind::IdwaPlus, &PlannerParams::default()));
    let (da, db) = (drive(a), drive(b));
    assert_eq!(da, db);
    // the overrides change something (else the comparison proves nothing)
    assert_ne!(da, default);
}

#[test]
fn presets_are_the_planners_critics_and_weights() {
    let p = planner(PlannerKind::Dwa, &PlannerParams::default());
    assert_eq!(
        p.evaluator.weights(),
        [("clearance", 0.2), ("heading", 2.0), ("velocity", 0.2)]
    );
    assert!(!p.escapes());
    let p = planner(PlannerKind::IdwaPlus, &PlannerParams::default());
    assert_eq!(p.evaluator.weights().len(), 6);
    assert!(p.escapes());
    assert_eq!(
        PlannerKind::Idwa.critic_names(),
        [
            "clearance",
            "heading",
            "velocity",
            "path_following",
            "goal_distance",
            "danger_zone"
        ]
    );
}

#[test]
fn a_registered_critic_joins_a_preset_with_a_weight() {
    let p = PlannerParams {
        critics: critics(&[("danger_zone", &[("weight", ParamValue::Number(1.0))])]),
        ..Default::default()
    };
    let w = planner(PlannerKind::Dwa, &p).evaluator.weights();
    assert_eq!(w.last(), Some(&("danger_zone", 1.0)));
    let p = PlannerParams {
        critics: critics(&[("danger_zone", &[("beta_angle", ParamValue::Number(1.0))])]),
        ..Default::default()
    };
    let e = err(PlannerKind::Dwa, &p);
    assert!(
        e.starts_with("planner.critics.danger_zone.weight = (missing): required: danger_zone is not in the dwa preset"),
        "{e}"
    );
}

#[test]
fn unknown_names_and_doubled_settings_are_errors_naming_the_keys() {
    use ParamValue::{Bool, Number};
    let with = |items: &[(&str, &[(&str, ParamValue)])]| PlannerParams {
        critics: critics(items),
        ..Default::default()
    };
    let e = err(PlannerKind::Idwa, &with(&[("teb", &[])]));
    assert_eq!(
        e,
        "planner.critics.teb = teb: unknown critic (known: clearance, heading, velocity, \
         path_following, goal_distance, danger_zone)"
    );
    let e = err(
        PlannerKind::Idwa,
        &with(&[("clearance", &[("tierd", Bool(true))])]),
    );
    assert_eq!(
        e,
        "planner.critics.clearance.tierd = true: unknown parameter of clearance (known: weight, \
         cap_m, tiered, tier_tolerance_s, extension_s, reflect, span_floor, growth_mps, escape)"
    );
    let e = err(
        PlannerKind::Idwa,
        &with(&[("heading", &[("gain", Number(1.0))])]),
    );
    assert_eq!(
        e,
        "planner.critics.heading.gain = 1: unknown parameter of heading (known: weight; no parameters)"
    );
    let e = err(
        PlannerKind::Idwa,
        &with(&[("clearance", &[("extension_s", Number(-1.0))])]),
    );
    assert_eq!(
        e,
        "planner.critics.clearance.extension_s = -1: must be finite and ≥ 0"
    );
    let e = err(
        PlannerKind::Idwa,
        &with(&[("clearance", &[("tiered", Number(1.0))])]),
    );
    assert_eq!(
        e,
        "planner.critics.clearance.tiered = 1: expected true or false"
    );
    let e = err(
        PlannerKind::Idwa,
        &with(&[("velocity", &[("weight", Number(-2.0))])]),
    );
    assert_eq!(e, "planner.critics.velocity.weight = -2: must be ≥ 0");
    // the same setting under both spellings
    let mut p = with(&[("velocity", &[("weight", Number(2.0))])]);
    p.weights.insert("velocity".into(), 1.0);
    let e = err(PlannerKind::Idwa, &p);
    assert_eq!(
        e,
        "planner.critics.velocity.weight = 2: planner.weights.velocity gives the same weight: \
         keep one of the two"
    );
    let mut p = with(&[("clearance", &[("extension_s", Number(1.0))])]);
    p.gate.extension_s = Some(1.0);
    let e = err(PlannerKind::IdwaPlus, &p);
    assert_eq!(
        e,
        "planner.critics.clearance.extension_s = 1: planner.gate.extension_s gives the same \
         parameter: keep one of the two"
    );
    let mut p = with(&[("danger_zone", &[("beta_distance", Number(1.0))])]);
    p.beta_distance = Some(1.0);
    let e = err(PlannerKind::Idwa, &p);
    assert!(
        e.contains("planner.beta_distance gives the same parameter"),
        "{e}"
    );
    // different settings of one critic under both spellings combine
    let mut p = with(&[("clearance", &[("tiered", Bool(false))])]);
    p.gate.extension_s = Some(1.0);
    p.weights.insert("clearance".into(), 1.0);
    assert!(LocalPlanner::new(PlannerKind::IdwaPlus, RobotLimits::default(), &p).is_ok());
}
