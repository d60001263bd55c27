//! The simulator against the independent trace verifier; determinism; several robots.

#[path = "../examples/scenes/mod.rs"]
mod scenes;

use manoa_core::GridMap;
use manoa_core::sim::scenario::run_scenario;
use manoa_core::sim::{Scenario, Trace, verify};
use scenes::table3::table3_trial;

fn check_against_verifier(lines: &[String], status: &str, length: f64) {
    let trace = Trace::parse(&lines.join("\n")).unwrap();
    let v = verify(&trace).unwrap();
    let r = &v.robots[0];
    assert_eq!(
        r.first_collision_step.is_some(),
        status == "collision",
        "{status}"
    );
    if status == "collision" {
        // the collision is at the last step, and only there
        assert_eq!(r.first_collision_step, Some(trace.steps.len() - 1));
    }
    assert_eq!(r.reached, Some(status == "reached"));
    assert!((r.path_length_m - length).abs() < 1e-9);
}

#[test]
fn simulator_agrees_with_the_trace_verifier() {
    let mut seen = std::collections::BTreeSet::new();
    for seed in 0..6u64 {
        for planner in ["DWA", "IDWA"] {
            let (rec, lines) = table3_trial(planner, 40, seed, true).unwrap();
            let lines = lines.unwrap();
            check_against_verifier(&lines, &rec.status, rec.path_length_m);
            seen.insert(rec.status.clone());
            // header: raw map and radii
            let t = Trace::parse(&lines.join("\n")).unwrap();
            assert_eq!(t.header.map.rows.len(), 22);
            assert_eq!(t.header.planner, planner);
            assert!((t.steps[0].t - 0.0).abs() < 1e-12);
            assert_eq!(
                t.steps.len(),
                (rec.moving_time_s / 0.1).round() as usize + 1
            );
        }
    }
    assert!(
        seen.contains("collision") && seen.contains("reached"),
        "{seen:?}"
    );
}

#[test]
fn same_seed_same_run_and_same_obstacles_for_both_planners() {
    let (a, ta) = table3_trial("IDWA", 20, 7, true).unwrap();
    let (b, tb) = table3_trial("IDWA", 20, 7, true).unwrap();
    assert_eq!(a, b);
    assert_eq!(ta, tb);
    let (_, td) = table3_trial("DWA", 20, 7, true).unwrap();
    let first =
        |l: &Option<Vec<String>>| Trace::parse(&l.as_ref().unwrap()[..2].join("\n")).unwrap();
    assert_eq!(first(&ta).steps[0].obstacles, first(&td).steps[0].obstacles);
    let (c, _) = table3_trial("IDWA", 20, 8, false).unwrap();
    assert_ne!(a, c);
}

const TWO_ROBOTS: &str = r#"{
  "map": {"width": 16, "height": 16, "coverage": 0.0, "seed": 1},
  "robots": [
    {"start": [2, 8, 0], "goal": [14, 8]},
    {"start": [14, 8.4, 3.14159], "goal": [2, 8.4]}
  ],
  "obstacles": {"count": 4, "radius_m": 0.3, "speed_mps": [0.1, 0.3], "seed": 5},
  "planner": {"name": "idwa"},
  "sim": {"max_time_s": 120}
}"#;

#[test]
fn several_robots_are_order_independent_and_verified() {
    let s = Scenario::from_json(TWO_ROBOTS).unwrap();
    let mut map = GridMap::new(16, 16, 1.0).unwrap();
    map.set_blocked(8, 2, true);
    let (out, lines) = run_scenario(&s, &map, true).unwrap();
    let lines = lines.unwrap();
    let t = Trace::parse(&lines.join("\n")).unwrap();
    let v = verify(&t).unwrap();
    for (i, r) in out.robots.iter().enumerate() {
        assert_eq!(
            v.robots[i].first_collision_step.is_some(),
            r.status.as_str() == "collision"
        );
        assert!((v.robots[i].path_length_m - r.path_length_m).abs() < 1e-9);
    }
    // swap the robots: the same outcomes, swapped
    let mut s2 = s.clone();
    s2.robots.swap(0, 1);
    let (out2, _) = run_scenario(&s2, &map, false).unwrap();
    assert_eq!(out.robots[0], out2.robots[1]);
    assert_eq!(out.robots[1], out2.robots[0]);
}

#[test]
fn episodes_end_at_the_time_limit() {
    let text = TWO_ROBOTS.replace("\"max_time_s\": 120", "\"max_time_s\": 2");
    let s = Scenario::from_json(&text).unwrap();
    let map = GridMap::new(16, 16, 1.0).unwrap();
    let (out, _) = run_scenario(&s, &map, false).unwrap();
    assert_eq!(out.steps, 20);
    assert!(out.robots.iter().all(|r| r.status.as_str() == "timeout"));
    assert!((out.robots[0].moving_time_s - 2.0).abs() < 1e-9);
}

#[test]
fn verifier_flags_a_touching_disc() {
    let text = r#"{"map":{"width":3,"height":2,"resolution":1.0,"rows":["...",".@."]},"robot_radius_m":0.5,"obstacle_radius_m":0.2,"dt_s":0.1}
{"t":0.0,"robots":[[0.5,1.5,0.0,0.0,0.0]],"obstacles":[[2.5,1.5]]}
{"t":0.1,"robots":[[1.5,1.6,0.0,0.0,0.0]],"obstacles":[[2.5,1.5]]}"#;
    let v = verify(&Trace::parse(text).unwrap()).unwrap();
    // step 0 touches the border (x − r = 0); step 1 is 0.6 above the blocked square
    assert_eq!(v.robots[0].first_collision_step, Some(0));
    assert!((v.robots[0].path_length_m - 1.0f64.hypot(0.1)).abs() < 1e-12);
}
