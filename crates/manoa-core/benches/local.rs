//! One control step with 20 disc obstacles, at PythonRobotics' matched window
//! (v ∈ [0, 1] m/s by 0.01, ω ∈ ±40°/s by 1°/s, 3 s at 0.1 s: 8,181 rollouts × 31 poses) and
//! at the defaults; prints ns per rollout pose.
//!
//! `cargo bench -p manoa-core --bench local`

use criterion::{Criterion, criterion_group, criterion_main};
use manoa_core::local::{
    LocalPlanner, Observation, ObstacleView, PlannerKind, PlannerParams, RobotLimits, RobotState,
    WindowParams,
};
use manoa_core::{GridMap, rng_from_seed};
use rand::RngExt;
use std::hint::black_box;
use std::time::Instant;

fn obstacles() -> Vec<ObstacleView> {
    let mut rng = rng_from_seed(1);
    (0..20)
        .map(|_| ObstacleView {
            x_m: rng.random_range(2.0..20.0),
            y_m: rng.random_range(2.0..20.0),
            vx_mps: rng.random_range(-0.3..0.3),
            vy_mps: rng.random_range(-0.3..0.3),
            radius_m: 0.5,
        })
        .collect()
}

fn planner(kind: PlannerKind, matched: bool) -> LocalPlanner {
    let mut limits = RobotLimits {
        radius_m: 0.5,
        ..RobotLimits::default()
    };
    let mut window = WindowParams::default();
    if matched {
        limits.max_speed_mps = 1.0;
        limits.max_accel_mps2 = 100.0; // the whole [0, 1] × ±40°/s range in one window
        limits.max_yaw_accel_rps2 = 100.0;
        window.yaw_rate_resolution_rps = 1f64.to_radians();
    }
    LocalPlanner::new(
        kind,
        limits,
        &PlannerParams {
            window,
            ..Default::default()
        },
    )
    .unwrap()
}

fn bench(c: &mut Criterion) {
    let map = GridMap::new(22, 22, 1.0).unwrap();
    let obs = obstacles();
    let mut state = RobotState::at_rest(1.5, 1.5, std::f64::consts::FRAC_PI_4);
    state.v_mps = 0.4;
    let o = Observation {
        map: &map,
        state,
        interim_start_m: [1.5, 1.5],
        interim_goal_m: [20.0, 20.0],
        obstacles: &obs,
    };
    for (kind, matched) in [
        (PlannerKind::Dwa, true),
        (PlannerKind::Idwa, true),
        (PlannerKind::Dwa, false),
        (PlannerKind::Idwa, false),
    ] {
        let mut p = planner(kind, matched);
        let name = format!(
            "{} step, {} window",
            kind.label(),
            if matched { "matched" } else { "default" }
        );
        p.command(&o, false);
        let poses = (p.rollouts().len() * p.rollouts().poses()) as f64;
        // a direct measurement for the ns-per-pose line
        let reps = if matched { 20 } else { 2000 };
        let t0 = Instant::now();
        for _ in 0..reps {
            black_box(p.command(black_box(&o), false));
        }
        let per_step = t0.elapsed().as_secs_f64() / reps as f64;
        println!(
            "{name}: {} rollouts × {} poses, {:.3} ms per step, {:.2} ns per rollout pose",
            p.rollouts().len(),
            p.rollouts().poses(),
            per_step * 1e3,
            per_step * 1e9 / poses
        );
        c.bench_function(&name, |b| {
            b.iter(|| black_box(p.command(black_box(&o), false)))
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
