//! Times one fleet step per robot in the circle swap (the scene of `bench/bench_fleet.py`) and
//! prints a digest of the outcome, so a speed-up can be checked to leave every decision alone:
//!
//! `cargo run --release -p manoa-core --example fleet_timing -- [N,N,…] [resolution_m] [pillars]
//! [planner] [max_time_s] [window_json]`
//!
//! N robots (radius 0.3 m, 0.5 m/s) evenly on a circle of radius `max(4, N/2π)` m in a square
//! map of side `ceil(2r + 4)` m at `resolution_m` (default 1), each going to the antipodal
//! point. With `pillars`, eight 1 m × 1 m blocks stand on a ring of half the circle's radius
//! (a static term for every robot; the same geometry at every resolution that divides 1 m).
//! Printed per N: CPU µs per robot-step of the simulation (the thread's CPU time, Linux
//! `/proc/thread-self/schedstat`; wall-clock elsewhere), wall µs, robots home, and a 64-bit
//! digest of every robot's outcome (status, path length, smoothness, minimum clearance, times:
//! any changed decision changes it). `window_json` is the planner's `window` block, e.g.
//! `'{"refine": false}'` for IDWA+ on the window's full lattice. With `prioritized` last, the
//! robots plan their timed paths first (`coordination: {}` with `global_planner: {name: theta}`,
//! as `bench_fleet.py --prioritized`); the schedule is outside `sim wall`, inside CPU.
//!
//! With `PLAN_ONLY=1` in the environment, only the world is made (with coordination, every
//! robot's timed plan) and timed, with a digest of the robots' guides and timed plans.
//!
//! With `REPLAY=K` in the environment, every local-planner command of the run is recorded
//! ([`manoa_core::sim::world::World::recorder`]) and replayed K times through fresh planners:
//! the best µs per command and a digest of the replayed commands. The inputs are the same for
//! any build that leaves the digest alone, so two builds compare without the run's own spread
//! (alternate them, best of several: the machine is shared). Recording adds to the run's own times.

use manoa_core::grid::GridMap;
use manoa_core::sim::episode::run_episode;
use manoa_core::sim::scenario::Scenario;
use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::time::Instant;

fn cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

fn scene(
    n: usize,
    res_m: f64,
    pillars: bool,
    planner: &str,
    max_time_s: f64,
    window_json: &str,
    prioritized: bool,
) -> (Scenario, GridMap) {
    let r = (n as f64 / std::f64::consts::TAU).max(4.0);
    let side = (2.0 * r + 4.0).ceil();
    let c = side / 2.0;
    let cells = (side / res_m).round() as usize;
    let mut map = GridMap::new(cells, cells, res_m).expect("map");
    if pillars {
        for k in 0..8 {
            let a = std::f64::consts::TAU * (k as f64 + 0.5) / 8.0;
            let (px, py) = (
                (c + 0.5 * r * a.cos()).floor(),
                (c + 0.5 * r * a.sin()).floor(),
            );
            let per = (1.0 / res_m).round() as usize;
            let (i0, j0) = ((px / res_m).round() as usize, (py / res_m).round() as usize);
            for j in j0..j0 + per {
                for i in i0..i0 + per {
                    map.set_blocked(i, j, true);
                }
            }
        }
    }
    let robots: Vec<String> = (0..n)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            format!(
                r#"{{"start": [{}, {}, {}], "goal": [{}, {}], "radius_m": 0.3, "max_speed_mps": 0.5}}"#,
                c + r * a.cos(),
                c + r * a.sin(),
                a + std::f64::consts::PI,
                c - r * a.cos(),
                c - r * a.sin()
            )
        })
        .collect();
    let coord = if prioritized {
        r#", "coordination": {}, "global_planner": {"name": "theta"}"#
    } else {
        ""
    };
    let json = format!(
        r#"{{"map": {{"width": {cells}, "height": {cells}, "coverage": 0.0, "seed": 1, "resolution_m": {res_m}}},
"robots": [{}],
"obstacles": {{"count": 0, "radius_m": 0.3, "speed_mps": 0.3, "seed": 1}},
"planner": {{"name": "{planner}", "window": {window_json}}},
"sim": {{"dt_s": 0.1, "max_time_s": {max_time_s}, "goal_tolerance_m": 0.5}}{coord}}}"#,
        robots.join(", ")
    );
    (Scenario::from_json(&json).expect("scenario"), map)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let sizes: Vec<usize> = args
        .first()
        .map_or("4,8,16,32,64", |s| s.as_str())
        .split(',')
        .map(|s| s.parse().expect("N"))
        .collect();
    let res_m: f64 = args
        .get(1)
        .map_or(1.0, |s| s.parse().expect("resolution_m"));
    let pillars = args.get(2).is_some_and(|s| s == "pillars");
    let planner = args.get(3).map_or("idwa-plus", |s| s.as_str());
    let max_time_s: f64 = args
        .get(4)
        .map_or(120.0, |s| s.parse().expect("max_time_s"));
    let window_json = args.get(5).map_or("{}", |s| s.as_str());
    let prioritized = args.get(6).is_some_and(|s| s == "prioritized");
    println!(
        "circle swap, {planner}, window {window_json}, {res_m} m cells{}, limit {max_time_s} s",
        if pillars { ", 8 pillars" } else { "" }
    );
    if prioritized {
        println!("prioritized coordination, theta guides");
    }
    for n in sizes {
        let (s, map) = scene(
            n,
            res_m,
            pillars,
            planner,
            max_time_s,
            window_json,
            prioritized,
        );
        let _ = map.distance_field(); // built once per map, outside the timing
        let replay: Option<usize> = std::env::var("REPLAY")
            .ok()
            .map(|k| k.parse().expect("REPLAY=K"));
        let (c0, t0) = (cpu_ns(), Instant::now());
        let mut world = s.build_world(&map).expect("world");
        if std::env::var_os("PLAN_ONLY").is_some() {
            // the world's making alone: with coordination, the timed plans of every robot
            let c1 = cpu_ns();
            let mut h = DefaultHasher::new();
            let guides: Vec<_> = world.robots.iter().map(|r| &r.guide).collect();
            format!("{guides:?} {:?}", world.executor).hash(&mut h);
            println!(
                "N {n:>3}: plans {:.0} ms CPU ({:.0} ms wall), plans digest {:016x}",
                c0.zip(c1).map_or(f64::NAN, |(a, b)| (b - a) as f64 * 1e-6),
                t0.elapsed().as_secs_f64() * 1e3,
                h.finish()
            );
            continue;
        }
        if replay.is_some() {
            world.recorder = Some(Vec::new());
        }
        let (out, _) = run_episode(&mut world, None);
        let wall_s = t0.elapsed().as_secs_f64();
        let steps = out.robot_steps.max(1) as f64;
        let cpu_us = match (c0, cpu_ns()) {
            (Some(a), Some(b)) => (b - a) as f64 * 1e-3 / steps,
            _ => wall_s * 1e6 / steps,
        };
        let mut h = DefaultHasher::new();
        format!("{:?}", out.robots).hash(&mut h);
        out.steps.hash(&mut h);
        let home = out
            .robots
            .iter()
            .filter(|r| format!("{:?}", r.status) == "Reached")
            .count();
        println!(
            "N {n:>3}: {cpu_us:>8.1} µs CPU/robot-step (sim wall {:>8.1}), {} robot-steps, home {home}/{n}, digest {:016x}",
            out.wall_ms * 1e3 / steps,
            out.robot_steps,
            h.finish()
        );
        if let (Some(reps), Some(calls)) = (replay, world.recorder.take()) {
            let (mut best, mut digest) = (f64::INFINITY, 0);
            for _ in 0..reps {
                let mut planners: Vec<_> = s
                    .build_world(&map)
                    .expect("world")
                    .robots
                    .into_iter()
                    .map(|r| r.planner)
                    .collect();
                let mut h = DefaultHasher::new();
                let t = Instant::now();
                for c in &calls {
                    let d = c.replay(&mut planners[c.robot], &world.map);
                    (d.v_mps.to_bits(), d.omega_rps.to_bits()).hash(&mut h);
                }
                best = best.min(t.elapsed().as_secs_f64());
                digest = h.finish();
            }
            println!(
                "replay: {} commands, best {:.2} µs per command, commands digest {digest:016x}",
                calls.len(),
                best * 1e6 / calls.len().max(1) as f64
            );
        }
    }
}
