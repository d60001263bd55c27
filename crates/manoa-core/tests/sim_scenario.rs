//! Scenario parsing and validation: errors name the key.

#[path = "../examples/scenes/mod.rs"]
mod scenes;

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

/// Experiment 3's map (`sim::table4`: 11 × 11 cells of 2 m, 30 %, blocks of up to 2 cells,
/// seed 4, free around both settings' ends) written as a scenario's generated map.
#[test]
fn a_generated_map_with_block_size_and_keep_free_areas_is_experiment_3s_map() {
    let s = Scenario::from_json(
        r#"{"map": {"width": 11, "height": 11, "coverage": 0.3, "seed": 4, "resolution_m": 2.0,
                    "max_block_cells": 2, "keep_free": [[12.5, 12.5, 17.5, 17.5]]},
            "robots": [{"start": [1, 1, 0.785398], "goal": [21, 21]}],
            "obstacles": {"count": 20, "radius_m": 0.35, "speed_mps": [0.2, 0.5], "seed": 1},
            "planner": {"name": "idwa"}}"#,
    )
    .unwrap();
    let m = s.generated_map().unwrap().unwrap();
    assert_eq!(m, scenes::table4::table4_map().unwrap());
    // without the keep-free area the near setting's goal may be blocked: a different map
    let t = Scenario::from_json(&BASE.replace(
        r#""maps/empty.map""#,
        r#"{"width": 11, "height": 11, "coverage": 0.3, "seed": 4, "resolution_m": 2.0, "max_block_cells": 2}"#,
    ))
    .unwrap();
    assert_ne!(t.generated_map().unwrap().unwrap(), m);
}

#[test]
fn bad_block_sizes_and_keep_free_areas_name_the_key() {
    let with_map = |extra: &str| {
        BASE.replace(
            r#""maps/empty.map""#,
            &format!(r#"{{"width": 10, "height": 10, "coverage": 0.2, "seed": 1{extra}}}"#),
        )
    };
    let e = err(&with_map(r#", "max_block_cells": 0"#));
    assert!(
        e.starts_with("map.max_block_cells = 0: must be in 1..=10"),
        "{e}"
    );
    let e = err(&with_map(r#", "keep_free": [[3, 3, 1, 5]]"#));
    assert!(e.starts_with("map.keep_free[0]"), "{e}");
    assert!(
        Scenario::from_json(&with_map(
            r#", "max_block_cells": 4, "keep_free": [[0, 0, 2, 2]]"#
        ))
        .is_ok()
    );
}
