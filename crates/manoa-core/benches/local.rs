//! One control step with 20 disc obstacles, at PythonRobotics' matched window
//! (v ∈ [0, 1] m/s by 0.01, ω ∈ ±40°/s by 1°/s, 3 s at 0.1 s: 8,181 rollouts × 31 poses) and
//! at the defaults; prints ns per rollout pose.
//!
//! `cargo bench -p manoa-core --bench local`

use criterion::{Criterion, criterion_group, criterion_main};
use manoa_core::local::{ObstacleView, PlannerKind, StepBench};
use manoa_core::rng_from_seed;
use rand::RngExt;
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

fn bench(c: &mut Criterion) {
    for (kind, matched) in [
        (PlannerKind::Dwa, true),
        (PlannerKind::Idwa, true),
        (PlannerKind::Dwa, false),
        (PlannerKind::Idwa, false),
    ] {
        let mut sb = StepBench::new(kind, matched, obstacles()).unwrap();
        let name = format!(
            "{} step, {} window",
            kind.label(),
            if matched { "matched" } else { "default" }
        );
        sb.step();
        let (rollouts, per_rollout) = sb.poses();
        let poses = (rollouts * per_rollout) as f64;
        // a direct measurement for the ns-per-pose line
        let reps = if matched { 20 } else { 2000 };
        let t0 = Instant::now();
        for _ in 0..reps {
            sb.step();
        }
        let per_step = t0.elapsed().as_secs_f64() / reps as f64;
        println!(
            "{name}: {} rollouts × {} poses, {:.3} ms per step, {:.2} ns per rollout pose",
            rollouts,
            per_rollout,
            per_step * 1e3,
            per_step * 1e9 / poses
        );
        c.bench_function(&name, |b| b.iter(|| sb.step()));
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
