//! IDWA+'s escape (`GateOptions::escape`): a robot at rest whose one-step window holds nothing
//! free of contact scores ramped speed targets and drives out of an approaching obstacle's way;
//! without it, the same robot stands still until it is hit.

use manoa_core::GridMap;
use manoa_core::local::{
    LocalPlanner, Observation, ObstacleView, PlannerKind, PlannerParams, RobotLimits, RobotState,
    WindowParams,
};

/// Drives a robot at rest at (5, 5) facing east toward (9, 5) while a disc (r 0.25 m) comes up
/// from the south at 0.3 m/s straight at it; returns the smallest gap between the discs over
/// 12 s and how far the robot moved.
fn crossing_run(escape: bool, start: [f64; 2], vel: [f64; 2]) -> (f64, f64) {
    let map = GridMap::new(10, 10, 1.0).unwrap();
    let mut params = PlannerParams {
        window: WindowParams::default(),
        ..Default::default()
    };
    params.gate.escape = Some(escape);
    let limits = RobotLimits::default();
    let mut p = LocalPlanner::new(PlannerKind::IdwaPlus, limits, &params).unwrap();
    assert_eq!(p.escapes(), escape);
    let mut s = RobotState::at_rest(5.0, 5.0, 0.0);
    let mut o = ObstacleView {
        x_m: start[0],
        y_m: start[1],
        vx_mps: vel[0],
        vy_mps: vel[1],
        radius_m: 0.25,
    };
    let dt = 0.1;
    let mut min_gap = f64::INFINITY;
    for _ in 0..120 {
        let obs = Observation {
            map: &map,
            state: s,
            interim_start_m: [5.0, 5.0],
            interim_goal_m: [9.0, 5.0],
            obstacles: std::slice::from_ref(&o),
        };
        let d = p.command(&obs, false);
        // the command respects the acceleration limit (a ramped target's first step)
        assert!((d.v_mps - s.v_mps).abs() <= limits.max_accel_mps2 * dt + 1e-9);
        s = s.advanced(d.v_mps, d.omega_rps, dt);
        o.x_m += o.vx_mps * dt;
        o.y_m += o.vy_mps * dt;
        let gap = (o.x_m - s.x_m).hypot(o.y_m - s.y_m) - limits.radius_m - o.radius_m;
        min_gap = min_gap.min(gap);
        if gap <= 0.0 {
            break;
        }
    }
    (min_gap, (s.x_m - 5.0).hypot(s.y_m - 5.0))
}

/// Discs that come up from the south-east, 1.2–1.5 m away, at about 0.32 m/s.
fn approaches() -> Vec<([f64; 2], [f64; 2])> {
    let mut out = Vec::new();
    for x in [5.7, 5.8, 5.9, 6.0] {
        for y in [3.7, 3.8, 3.9] {
            for vx in [-0.1, -0.12] {
                out.push(([x, y], [vx, 0.3]));
            }
        }
    }
    out
}

#[test]
fn a_robot_at_rest_escapes_approaching_obstacles() {
    for (a, v) in approaches() {
        let (gap, moved) = crossing_run(true, a, v);
        assert!(gap > 0.0, "escape from {a:?} at {v:?}: smallest gap {gap}");
        assert!(moved > 1.0, "escape from {a:?} at {v:?}: moved {moved} m");
    }
}

#[test]
fn without_escape_a_robot_at_rest_is_hit() {
    let hit = approaches()
        .into_iter()
        .filter(|&(a, v)| crossing_run(false, a, v).0 <= 0.0)
        .count();
    eprintln!("hit without escape: {hit} of {}", approaches().len());
    assert!(
        2 * hit >= approaches().len(),
        "hit without escape: {hit} of {}",
        approaches().len()
    );
}
