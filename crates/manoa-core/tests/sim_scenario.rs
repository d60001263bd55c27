//! Scenario parsing and validation: errors name the key.

use manoa_core::GridMap;
use manoa_core::sim::Scenario;

const BASE: &str = r#"{
  "map": "maps/empty.map",
  "robots": [{"start": [1, 1, 0], "goal": [9, 9]}],
  "obstacles": {"count": 3, "radius_m": 0.3, "speed_mps": 0.2, "seed": 1},
  "planner": {"name": "dwa", "weights": {"heading": 1.0}},
  "sim": {"dt_s": 0.1, "max_time_s": 100, "goal_tolerance_m": 0.5}
}"#;

fn err(text: &str) -> String {
    Scenario::from_json(text).unwrap_err().to_string()
}

#[test]
fn valid_scenario_parses() {
    let s = Scenario::from_json(BASE).unwrap();
    assert_eq!(s.robots[0].goal, [9.0, 9.0]);
    let map = GridMap::new(10, 10, 1.0).unwrap();
    let w = s.build_world(&map).unwrap();
    assert_eq!(w.obstacles.len(), 3);
}

#[test]
fn bad_values_name_the_key() {
    let e = err(&BASE.replace(r#""goal": [9, 9]}"#, r#""goal": [9, 9], "radius_m": -1}"#));
    assert_eq!(e, "robots[0].radius_m = -1: must be ≥ 0");
    let e = err(&BASE.replace(r#""speed_mps": 0.2"#, r#""speed_mps": [0.5, 0.2]"#));
    assert!(e.starts_with("obstacles.speed_mps"), "{e}");
    let e = err(&BASE.replace(r#""name": "dwa""#, r#""name": "teb""#));
    assert!(e.starts_with("planner.name = teb"), "{e}");
    let e = err(&BASE.replace(r#""heading": 1.0"#, r#""danger_zone": 1.0"#));
    assert!(e.starts_with("planner.weights.danger_zone"), "{e}");
    let e = err(&BASE.replace(r#""max_time_s": 100"#, r#""max_time_s": -5"#));
    assert!(e.starts_with("sim.max_time_s = -5"), "{e}");
    let e = err(&BASE.replace(r#""seed": 1}"#, r#""seed": 1, "colour": "red"}"#));
    assert!(e.contains("unknown field `colour`"), "{e}");
}

#[test]
fn start_inside_an_obstacle_is_an_error() {
    let s = Scenario::from_json(BASE).unwrap();
    let mut map = GridMap::new(10, 10, 1.0).unwrap();
    map.set_blocked(1, 1, true);
    let e = s.build_world(&map).unwrap_err().to_string();
    assert!(
        e.starts_with("robots[0].start (1, 1): inside an obstacle"),
        "{e}"
    );
}

#[test]
fn too_many_obstacles_is_an_error() {
    let s = Scenario::from_json(&BASE.replace(r#""count": 3"#, r#""count": 400"#)).unwrap();
    let map = GridMap::new(10, 10, 1.0).unwrap();
    let e = s.build_world(&map).unwrap_err().to_string();
    assert!(e.starts_with("obstacles.count = 400"), "{e}");
}
