//! Coarse-to-fine sampling (`planner.window.refine`, ours): stage 1 on a coarse lattice, then an
//! optional middle lattice and the fine one, each near the previous stage's winner, every stage
//! scored with stage 1's column scales.

use manoa_core::GridMap;
use manoa_core::local::{
    LocalPlanner, Observation, ObstacleView, PlannerKind, PlannerParams, Refine, RefineSetting,
    RefineSteps, RobotLimits, RobotState, WindowParams,
};
use manoa_core::rng_from_seed;
use rand::RngExt;

const COARSE: Refine = Refine {
    v_resolution_mps: 0.03,
    yaw_rate_resolution_rps: 0.0873,
    middle: None,
};

/// A planner with `refine` on at those steps, or off (the full lattice).
fn planner(kind: PlannerKind, refine: Option<Refine>) -> LocalPlanner {
    let params = PlannerParams {
        window: WindowParams {
            refine: Some(refine.map_or(RefineSetting::Switch(false), RefineSetting::Steps)),
            ..WindowParams::default()
        },
        ..Default::default()
    };
    LocalPlanner::new(kind, RobotLimits::default(), &params).unwrap()
}

/// One cycle's robot state, the discs it senses and its interim goal.
type Cycle = (RobotState, Vec<ObstacleView>, [f64; 2]);

/// Random cycles: a robot somewhere in a 12 m room with a pillar, moving, among 0–6 discs.
fn cycles(n: usize) -> (GridMap, Vec<Cycle>) {
    let mut map = GridMap::new(24, 24, 0.5).unwrap();
    for j in 10..14 {
        for i in 10..14 {
            map.set_blocked(i, j, true);
        }
    }
    let mut rng = rng_from_seed(7);
    let mut out = Vec::new();
    while out.len() < n {
        let (x, y) = (rng.random_range(1.0..11.0), rng.random_range(1.0..11.0));
        if map.clearance_m(x, y) < 0.6 {
            continue;
        }
        let mut s = RobotState::at_rest(x, y, rng.random_range(-3.1..3.1));
        s.v_mps = rng.random_range(0.0..0.5);
        s.omega_rps = rng.random_range(-0.5..0.5);
        let obstacles: Vec<ObstacleView> = (0..rng.random_range(0..7usize))
            .map(|_| ObstacleView {
                x_m: x + rng.random_range(-3.0..3.0),
                y_m: y + rng.random_range(-3.0..3.0),
                vx_mps: rng.random_range(-0.3..0.3),
                vy_mps: rng.random_range(-0.3..0.3),
                radius_m: 0.3,
            })
            .filter(|o| (o.x_m - x).hypot(o.y_m - y) > 0.9)
            .collect();
        let goal = [rng.random_range(1.0..11.0), rng.random_range(1.0..11.0)];
        out.push((s, obstacles, goal));
    }
    (map, out)
}

fn observe<'a>(map: &'a GridMap, c: &'a Cycle) -> Observation<'a> {
    Observation {
        map,
        state: c.0,
        interim_start_m: c.0.position(),
        interim_goal_m: c.2,
        obstacles: &c.1,
    }
}

/// On the fine lattice: a multiple of the fine step, or an end of the window's range.
fn on_fine_lattice(x: f64, res: f64, ends: [f64; 2]) -> bool {
    ((x / res).round() * res - x).abs() < 1e-9 || ends.iter().any(|e| (e - x).abs() < 1e-12)
}

#[test]
fn coarse_equal_to_fine_changes_nothing() {
    let (map, cs) = cycles(40);
    let fine = WindowParams::default();
    let same = Refine {
        v_resolution_mps: fine.v_resolution_mps,
        yaw_rate_resolution_rps: fine.yaw_rate_resolution_rps,
        middle: None,
    };
    for kind in [PlannerKind::Dwa, PlannerKind::Idwa, PlannerKind::IdwaPlus] {
        let (mut a, mut b) = (planner(kind, None), planner(kind, Some(same)));
        for c in &cs {
            let (da, db) = (
                a.command(&observe(&map, c), false),
                b.command(&observe(&map, c), false),
            );
            assert_eq!(
                (da.v_mps, da.omega_rps, da.braking),
                (db.v_mps, db.omega_rps, db.braking)
            );
            assert_eq!(da.candidates, db.candidates);
        }
    }
}

#[test]
fn refined_commands_are_fine_and_the_best_of_both_stages() {
    refined_commands_are_fine_and_the_best(COARSE);
}

#[test]
fn three_stages_give_fine_commands_the_best_of_every_stage() {
    refined_commands_are_fine_and_the_best(Refine {
        v_resolution_mps: 0.06,
        yaw_rate_resolution_rps: 15f64.to_radians(),
        middle: Some(RefineSteps {
            v_resolution_mps: 0.03,
            yaw_rate_resolution_rps: 5f64.to_radians(),
        }),
    });
}

#[test]
fn a_middle_stage_equal_to_the_coarse_one_changes_nothing() {
    let (map, cs) = cycles(40);
    let middle = Refine {
        middle: Some(RefineSteps {
            v_resolution_mps: COARSE.v_resolution_mps,
            yaw_rate_resolution_rps: COARSE.yaw_rate_resolution_rps,
        }),
        ..COARSE
    };
    let (mut a, mut b) = (
        planner(PlannerKind::IdwaPlus, Some(COARSE)),
        planner(PlannerKind::IdwaPlus, Some(middle)),
    );
    for c in &cs {
        let (da, db) = (
            a.command(&observe(&map, c), false),
            b.command(&observe(&map, c), false),
        );
        assert_eq!(
            (da.v_mps, da.omega_rps, da.candidates),
            (db.v_mps, db.omega_rps, db.candidates)
        );
    }
}

/// The commands of coarse-to-fine sampling at `steps` against the full lattice's.
fn refined_commands_are_fine_and_the_best(steps: Refine) {
    let (map, cs) = cycles(60);
    let fine = WindowParams::default();
    let lim = RobotLimits::default();
    let mut refined_off_coarse = 0;
    let mut fallbacks = 0;
    for kind in [PlannerKind::Idwa, PlannerKind::IdwaPlus] {
        let (mut full, mut fast) = (planner(kind, None), planner(kind, Some(steps)));
        for c in &cs {
            let df = full.command(&observe(&map, c), false);
            let d = fast.command(&observe(&map, c), true);
            if d.candidates == df.candidates {
                // nothing on the coarse lattice free of contact (or admissible): the full
                // lattice decided, escape and braking included
                assert_eq!((d.v_mps, d.omega_rps), (df.v_mps, df.omega_rps));
                assert_eq!(d.candidates, df.candidates);
                fallbacks += 1;
                continue;
            }
            assert!(!d.braking && !d.threatened);
            if df.threatened {
                continue;
            }
            // far fewer candidates than the full lattice
            assert!(
                4 * d.candidates < df.candidates,
                "{} vs {}",
                d.candidates,
                df.candidates
            );
            let ev = d.evaluation.as_ref().expect("recorded");
            let w = ev.winner.expect("a winner");
            // the command is the record's winner, and the best total of both stages' rows
            assert_eq!(
                (ev.rows[w].v_mps, ev.rows[w].omega_rps),
                (d.v_mps, d.omega_rps)
            );
            assert!(ev.rows.iter().all(|r| r.total <= ev.rows[w].total));
            assert_eq!(ev.rows.len(), d.admissible);
            // stage 1's winner, on the coarse lattice, or a stage-2 command on the fine one (or
            // a window end)
            let win = manoa_core::local::DynamicWindow::new(&c.0, &lim, fine.dt_s);
            let v_ends = [win.v_min_mps, win.v_max_mps];
            let w_ends = [win.omega_min_rps, win.omega_max_rps];
            let coarse = on_fine_lattice(d.v_mps, steps.v_resolution_mps, v_ends)
                && on_fine_lattice(d.omega_rps, steps.yaw_rate_resolution_rps, w_ends);
            let finer = on_fine_lattice(d.v_mps, fine.v_resolution_mps, v_ends)
                && on_fine_lattice(d.omega_rps, fine.yaw_rate_resolution_rps, w_ends);
            assert!(coarse || finer, "{} {}", d.v_mps, d.omega_rps);
            refined_off_coarse += usize::from(!coarse);
        }
    }
    // stage 2 does choose commands the coarse lattice does not hold; some cycles fall back
    assert!(refined_off_coarse > 0);
    assert!(fallbacks > 0);
}

#[test]
fn a_coarse_step_below_the_fine_one_is_refused_by_name() {
    let w = WindowParams {
        refine: Some(RefineSetting::Steps(Refine {
            v_resolution_mps: 0.005,
            yaw_rate_resolution_rps: 0.1,
            middle: None,
        })),
        ..WindowParams::default()
    };
    let e = w.validate("planner.window.").unwrap_err().to_string();
    assert!(
        e.starts_with("planner.window.refine.v_resolution_mps = 0.005"),
        "{e}"
    );
    let nan = WindowParams {
        refine: Some(RefineSetting::Steps(Refine {
            v_resolution_mps: 0.03,
            yaw_rate_resolution_rps: f64::NAN,
            middle: None,
        })),
        ..WindowParams::default()
    };
    let e = nan.validate("planner.window.").unwrap_err().to_string();
    assert!(e.contains("refine.yaw_rate_resolution_rps"), "{e}");
}

#[test]
fn refine_is_off_unless_asked_for() {
    let p = |kind, refine| {
        let params = PlannerParams {
            window: WindowParams {
                refine,
                ..WindowParams::default()
            },
            ..Default::default()
        };
        LocalPlanner::new(kind, RobotLimits::default(), &params)
            .unwrap()
            .refine()
    };
    let on = Some(manoa_core::local::DEFAULT_REFINE);
    assert_eq!(p(PlannerKind::IdwaPlus, None), None); // auto, and no timed plan
    assert_eq!(
        p(PlannerKind::IdwaPlus, Some(RefineSetting::Switch(true))),
        on
    );
    assert_eq!(p(PlannerKind::Idwa, None), None);
    assert_eq!(p(PlannerKind::Dwa, None), None);
    assert_eq!(
        p(PlannerKind::IdwaPlus, Some(RefineSetting::Switch(false))),
        None
    );
    assert_eq!(p(PlannerKind::Idwa, Some(RefineSetting::Switch(true))), on);
    let json = r#"{"refine": false}"#;
    let w: WindowParams = serde_json::from_str(json).unwrap();
    assert_eq!(w.refine, Some(RefineSetting::Switch(false)));
    let json = r#"{"refine": {"v_resolution_mps": 0.05, "yaw_rate_resolution_rps": 0.1}}"#;
    let w: WindowParams = serde_json::from_str(json).unwrap();
    assert!(matches!(w.refine, Some(RefineSetting::Steps(_))));
    let w: WindowParams = serde_json::from_str(r#"{"refine": "auto"}"#).unwrap();
    assert_eq!(w.refine, Some(RefineSetting::Auto));
    assert_eq!(serde_json::to_string(&w.refine).unwrap(), r#""auto""#);
}

#[test]
fn auto_refines_only_while_the_robot_drives_a_timed_plan() {
    let planner = |kind: PlannerKind, refine: Option<RefineSetting>| {
        let params = PlannerParams {
            window: WindowParams {
                refine,
                ..Default::default()
            },
            ..Default::default()
        };
        LocalPlanner::new(kind, RobotLimits::default(), &params).unwrap()
    };
    let on = Some(manoa_core::local::DEFAULT_REFINE);
    // IDWA+'s default is auto; the paper's IDWA and DWA keep the full lattice
    for (kind, setting, on_plan, off_plan) in [
        (PlannerKind::IdwaPlus, None, on, None),
        (PlannerKind::IdwaPlus, Some(RefineSetting::Auto), on, None),
        (PlannerKind::Idwa, Some(RefineSetting::Auto), on, None),
        (PlannerKind::Idwa, None, None, None),
        (PlannerKind::Dwa, None, None, None),
        (
            PlannerKind::IdwaPlus,
            Some(RefineSetting::Switch(true)),
            on,
            on,
        ),
        (
            PlannerKind::IdwaPlus,
            Some(RefineSetting::Switch(false)),
            None,
            None,
        ),
    ] {
        let mut p = planner(kind, setting);
        assert_eq!(p.refine(), off_plan, "{kind:?} {setting:?} at the start");
        p.follow_plan(true);
        assert_eq!(p.refine(), on_plan, "{kind:?} {setting:?} on a plan");
        p.follow_plan(false);
        assert_eq!(p.refine(), off_plan, "{kind:?} {setting:?} off the plan");
    }
}

#[test]
fn a_refine_that_is_neither_a_switch_nor_steps_is_refused_with_the_spellings() {
    let e = serde_json::from_str::<WindowParams>(r#"{"refine": "yes"}"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains(
            "true, false, \"auto\" or {v_resolution_mps, yaw_rate_resolution_rps[, middle]}"
        ),
        "{e}"
    );
    let e = serde_json::from_str::<WindowParams>(r#"{"refine": {"v_resolution_mps": 0.03}}"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("yaw_rate_resolution_rps"), "{e}");
}

#[test]
fn a_middle_step_outside_fine_and_coarse_is_refused_by_name() {
    let with_middle = |v: f64| WindowParams {
        refine: Some(RefineSetting::Steps(Refine {
            middle: Some(RefineSteps {
                v_resolution_mps: v,
                yaw_rate_resolution_rps: 0.05,
            }),
            ..COARSE
        })),
        ..WindowParams::default()
    };
    assert!(with_middle(0.02).validate("planner.window.").is_ok());
    for bad in [0.005, 0.04, f64::NAN] {
        let e = with_middle(bad)
            .validate("planner.window.")
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("planner.window.refine.middle.v_resolution_mps"),
            "{e}"
        );
    }
    // and as a scenario spells it
    let w: WindowParams = serde_json::from_str(
        r#"{"refine": {"v_resolution_mps": 0.06, "yaw_rate_resolution_rps": 0.26,
            "middle": {"v_resolution_mps": 0.03, "yaw_rate_resolution_rps": 0.087}}}"#,
    )
    .unwrap();
    let Some(RefineSetting::Steps(r)) = w.refine else {
        panic!("steps")
    };
    assert_eq!(r.middle.map(|m| m.v_resolution_mps), Some(0.03));
}
