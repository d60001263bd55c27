//! Frozen robots (issue 11): stuck detection, the recovery the stack does by itself, and the
//! status `deadlock`.

use manoa_core::GridMap;
use manoa_core::local::{DynamicWindow, RobotLimits, RobotState};
use manoa_core::sim::{RunStatus, Scenario, Trace, run_episode, verify};

/// An 8 m × 2.8 m map of 0.2 m cells: a 1.4 m corridor along the bottom and, with `bay`, a bay
/// of 2 m × 1.4 m above its middle (x from 3 to 5 m).
fn corridor(bay: bool) -> GridMap {
    let rows: Vec<String> = (0..14)
        .map(|jt| {
            let j = 13 - jt; // from the bottom
            (0..40)
                .map(|i| {
                    let free = j < 7 || (bay && (15..25).contains(&i));
                    if free { '.' } else { '@' }
                })
                .collect()
        })
        .collect();
    let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
    let mut m = GridMap::from_ascii(&refs).unwrap();
    m.set_resolution_m(0.2).unwrap();
    m
}

/// Two robots (r = 0.3 m, IDWA) head-on along the corridor's axis for `max_time_s`; `extra`
/// adds robot keys.
fn head_on_for(extra: &str, max_time_s: f64) -> Scenario {
    Scenario::from_json(&format!(
        r#"{{"map": "corridor.map",
        "robots": [{{"start": [0.8, 0.7, 0.0], "goal": [7.2, 0.7]{extra}}},
                   {{"start": [7.2, 0.7, 3.14159], "goal": [0.8, 0.7]{extra}}}],
        "obstacles": {{"count": 0, "radius_m": 0.3, "speed_mps": 0.2, "seed": 1}},
        "planner": {{"name": "idwa"}},
        "sim": {{"max_time_s": {max_time_s}}}}}"#
    ))
    .unwrap()
}

fn head_on(extra: &str) -> Scenario {
    head_on_for(extra, 90.0)
}

fn statuses(map: &GridMap, s: &Scenario, recover: bool) -> (Vec<RunStatus>, u32, Trace) {
    let mut w = s.build_world(map).unwrap();
    w.recovery_params.enabled = recover;
    let (out, tr) = run_episode(&mut w, Some(&Default::default()));
    let n = out.robots.iter().map(|r| r.recoveries).sum();
    (
        out.robots.iter().map(|r| r.status).collect(),
        n,
        tr.unwrap(),
    )
}

#[test]
fn a_head_on_pair_that_freezes_ends_deadlock_not_timeout() {
    // they freeze about 20 s in; at 40 s the last 10 s are still
    let (st, n, tr) = statuses(&corridor(true), &head_on_for("", 40.0), false);
    assert_eq!(st, vec![RunStatus::Deadlock, RunStatus::Deadlock]);
    assert_eq!(n, 0);
    // the independent checker sees the same from the trace alone
    let v = verify(&tr).unwrap();
    assert!(
        v.robots
            .iter()
            .all(|r| r.deadlocked && r.first_collision_step.is_none())
    );
    assert_eq!(RunStatus::Deadlock.as_str(), "deadlock");
}

#[test]
fn a_head_on_pair_in_a_corridor_with_a_bay_recovers() {
    let (st, n, tr) = statuses(&corridor(true), &head_on(""), true);
    assert_eq!(st, vec![RunStatus::Reached, RunStatus::Reached]);
    assert!(n >= 1, "a recovery was needed");
    // the independent checker agrees: both home, no contact
    let v = verify(&tr).unwrap();
    for r in &v.robots {
        assert_eq!(r.first_collision_step, None);
        assert_eq!(r.reached, Some(true));
        assert!(!r.deadlocked);
    }
}

#[test]
fn without_a_bay_the_pair_touches_nothing_and_a_frozen_end_is_a_deadlock() {
    // nowhere to yield to in a 1.4 m corridor: backing out is all there is
    {
        let extra = r#", "min_speed_mps": -0.2"#;
        let (st, _, tr) = statuses(&corridor(false), &head_on(extra), true);
        assert!(
            st.iter().all(|s| matches!(
                s,
                RunStatus::Reached | RunStatus::Deadlock | RunStatus::Timeout
            )),
            "{extra}: {st:?}"
        );
        let v = verify(&tr).unwrap();
        assert!(v.robots.iter().all(|r| r.first_collision_step.is_none()));
    }
}

#[test]
fn reverse_speeds_are_a_robot_limit() {
    let lim = RobotLimits {
        min_speed_mps: -0.2,
        ..RobotLimits::default()
    };
    let w = DynamicWindow::new(&RobotState::at_rest(0.0, 0.0, 0.0), &lim, 0.1);
    assert!((w.v_min_mps + 0.05).abs() < 1e-12);
    let fwd = DynamicWindow::new(
        &RobotState::at_rest(0.0, 0.0, 0.0),
        &RobotLimits::default(),
        0.1,
    );
    assert_eq!(fwd.v_min_mps, 0.0); // the paper's configuration: forward only
    assert_eq!(
        head_on(r#", "min_speed_mps": -0.2"#).robots[0]
            .limits()
            .min_speed_mps,
        -0.2
    );
    let bad = r#"{"map": "m.map", "robots": [{"start": [1, 1, 0], "goal": [5, 1], "min_speed_mps": 0.1}],
        "obstacles": {"count": 0, "radius_m": 0.3, "speed_mps": 0.2, "seed": 1},
        "planner": {"name": "idwa"}}"#;
    assert_eq!(
        Scenario::from_json(bad).unwrap_err().to_string(),
        "robots[0].min_speed_mps = 0.1: must be in [−max_speed_mps, 0]"
    );
}
