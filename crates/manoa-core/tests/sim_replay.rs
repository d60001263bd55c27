//! `World::recorder`: the recorded inputs of every local-planner command replay, through fresh
//! planners of the scenario, to the same commands (the replay benchmark of `fleet_timing`).

use manoa_core::grid::GridMap;
use manoa_core::sim::episode::run_episode;
use manoa_core::sim::scenario::Scenario;

fn circle_swap(n: usize, coordination: &str) -> Scenario {
    let (c, r) = (6.0, 4.0);
    let robots: Vec<String> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            format!(
                r#"{{"start": [{}, {}, {}], "goal": [{}, {}], "radius_m": 0.3}}"#,
                c + r * a.cos(),
                c + r * a.sin(),
                a + std::f64::consts::PI,
                c - r * a.cos(),
                c - r * a.sin()
            )
        })
        .collect();
    Scenario::from_json(&format!(
        r#"{{"map": {{"width": 12, "height": 12, "coverage": 0.0, "seed": 1}},
"robots": [{}],
"obstacles": {{"count": 3, "radius_m": 0.3, "speed_mps": 0.3, "seed": 2}},
"planner": {{"name": "idwa-plus"}},
"sim": {{"max_time_s": 20}}{coordination}}}"#,
        robots.join(", ")
    ))
    .expect("scenario")
}

#[test]
fn recorded_commands_replay_to_the_same_commands() {
    for coordination in [
        "",
        r#", "coordination": {}, "global_planner": {"name": "theta"}"#,
    ] {
        let s = circle_swap(4, coordination);
        let map = GridMap::new(12, 12, 1.0).unwrap();
        let mut world = s.build_world(&map).unwrap();
        world.recorder = Some(Vec::new());
        let (out, _) = run_episode(&mut world, None);
        let calls = world.recorder.take().unwrap();
        assert!(calls.len() > 100 && calls.len() <= out.robot_steps);
        let mut planners: Vec<_> = s
            .build_world(&map)
            .unwrap()
            .robots
            .into_iter()
            .map(|r| r.planner)
            .collect();
        for (k, c) in calls.iter().enumerate() {
            let d = c.replay(&mut planners[c.robot], &world.map);
            assert_eq!((d.v_mps, d.omega_rps), c.command, "call {k} {coordination}");
        }
        // timed plans exactly when the robots are coordinated
        assert_eq!(calls.iter().any(|c| c.on_plan), !coordination.is_empty());
    }
}

#[test]
fn nothing_is_recorded_by_default() {
    let s = circle_swap(2, "");
    let map = GridMap::new(12, 12, 1.0).unwrap();
    let mut world = s.build_world(&map).unwrap();
    let _ = run_episode(&mut world, None);
    assert!(world.recorder.is_none());
}
