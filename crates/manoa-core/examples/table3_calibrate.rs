//! Calibration of Experiment 2 (paper Table 3): success rates of DWA and IDWA at 20/40/60
//! moving obstacles, on training seeds (used to choose IDWA's weights) and test seeds.
//!
//! `cargo run --release -p manoa-core --example table3_calibrate [runs] [search]`
//! With `search`, also grid-searches IDWA's α4…α6 on the training seeds.

#[path = "scenes/mod.rs"]
mod scenes;

use manoa_core::local::{
    GateOptions, LocalPlanner, Observation, PlannerKind, PlannerParams, RobotLimits,
};
use manoa_core::sim::obstacles::sense;
use manoa_core::sim::{RunStatus, World, run_episode};
use rayon::prelude::*;
use scenes::table3::{Table3Scene, table3_test_seed, table3_training_seed, table3_world};
use std::collections::BTreeMap;

struct Stats {
    success: f64,
    collisions: usize,
    timeouts: usize,
    length: f64,
    time: f64,
    smooth: f64,
}

fn env(name: &str) -> Option<f64> {
    std::env::var(name).ok().and_then(|v| v.parse().ok())
}

fn scene() -> Table3Scene {
    let d = Table3Scene::default();
    Table3Scene {
        obstacle_radius_m: env("SCENE_R").unwrap_or(d.obstacle_radius_m),
        obstacle_speed_mps: [
            env("SCENE_VLO").unwrap_or(d.obstacle_speed_mps[0]),
            env("SCENE_VHI").unwrap_or(d.obstacle_speed_mps[1]),
        ],
    }
}

/// The gate options of `planner`, with environment overrides (`G_TIERED`, `G_TOL`, `G_EXT`,
/// `G_REFLECT` for IDWA; `DG_…` for DWA).
fn gate(planner: &str) -> GateOptions {
    let kind = PlannerKind::parse(planner).unwrap();
    let pre = if kind == PlannerKind::Dwa {
        "DG_"
    } else {
        "G_"
    };
    let mut g = kind.gate();
    if let Some(v) = env(&format!("{pre}TIERED")) {
        g.tiered = v != 0.0;
    }
    if let Some(v) = env(&format!("{pre}TOL")) {
        g.tier_tolerance_s = v;
    }
    if let Some(v) = env(&format!("{pre}EXT")) {
        g.extension_s = v;
    }
    if let Some(v) = env(&format!("{pre}REFLECT")) {
        g.reflect = v != 0.0;
    }
    g
}

fn rate(planner: &str, params: &PlannerParams, n: usize, seeds: &[u64]) -> Stats {
    let sc = scene();
    let gate = gate(planner);
    let recs: Vec<_> = seeds
        .par_iter()
        .map(|&s| {
            let mut w = table3_world(planner, params, &sc, n, s).unwrap();
            w.robots[0].planner.set_gate(gate);
            let (out, _) = run_episode(&mut w, None);
            out.robots[0].clone()
        })
        .collect();
    let ok: Vec<_> = recs
        .iter()
        .filter(|r| r.status == RunStatus::Reached)
        .collect();
    let k = ok.len().max(1) as f64;
    Stats {
        success: ok.len() as f64 / recs.len() as f64,
        collisions: recs
            .iter()
            .filter(|r| r.status == RunStatus::Collision)
            .count(),
        timeouts: recs
            .iter()
            .filter(|r| r.status == RunStatus::Timeout)
            .count(),
        length: ok.iter().map(|r| r.path_length_m).sum::<f64>() / k,
        time: ok.iter().map(|r| r.moving_time_s).sum::<f64>() / k,
        smooth: ok.iter().map(|r| r.smoothness).sum::<f64>() / k,
    }
}

fn weights(w: &[(&str, f64)]) -> PlannerParams {
    PlannerParams {
        weights: w
            .iter()
            .map(|(k, v)| (k.to_string(), *v))
            .collect::<BTreeMap<_, _>>(),
        ..Default::default()
    }
}

/// One collision's circumstances (see `diagnose`).
#[derive(Debug, Clone)]
struct Crash {
    seed: u64,
    t: f64,
    v: f64,
    /// Bearing of the hitting obstacle relative to the robot's heading, degrees.
    rel_bearing_deg: f64,
    /// Angle between the obstacle's velocity and the direction obstacle → robot, degrees
    /// (0: it drove straight at the robot).
    approach_deg: f64,
    /// Steps of the last 30 in which no candidate was admissible (braking).
    braking_steps: usize,
    /// Whether the obstacle's velocity changed (a reflection) in the last 3 s.
    bounced: bool,
    /// Whether the hit was by a moving obstacle (else the border).
    by_obstacle: bool,
    /// Minimum admissible count over the last 30 steps.
    min_admissible: usize,
}

/// Steps one trial, recording the shadow planner's decisions; returns the crash, if any.
fn diagnose(planner: &str, params: &PlannerParams, n: usize, seed: u64) -> Option<Crash> {
    let mut w: World = table3_world(planner, params, &scene(), n, seed).unwrap();
    let kind = PlannerKind::parse(planner).unwrap();
    let mut shadow = LocalPlanner::new(kind, RobotLimits::default(), params).unwrap();
    shadow.set_gate(gate(planner));
    w.robots[0].planner.set_gate(gate(planner));
    let mut hist: Vec<(bool, usize)> = Vec::new();
    let mut vel_hist: Vec<Vec<[f64; 2]>> = Vec::new();
    let max_steps = w.params.max_steps();
    while w.running() && w.steps < max_steps {
        let mut g = w.robots[0].guide.clone();
        let p = w.robots[0].state.position();
        g.update(p);
        let mut seen = Vec::new();
        sense(&w.obstacles, p, w.params.sensing_range_m, &mut seen);
        let (s_i, g_i) = g.segment();
        let d = shadow.command(
            &Observation {
                map: &w.map,
                state: w.robots[0].state,
                interim_start_m: s_i,
                interim_goal_m: g_i,
                obstacles: &seen,
            },
            false,
        );
        hist.push((d.braking, d.admissible));
        if std::env::var("DIAG_SEED")
            .ok()
            .and_then(|v| v.parse::<u64>().ok())
            == Some(seed)
        {
            let st = w.robots[0].state;
            let near: Vec<String> = seen
                .iter()
                .filter(|o| (o.x_m - p[0]).hypot(o.y_m - p[1]) < 2.0)
                .map(|o| {
                    format!(
                        "({:.2},{:.2} v {:.2},{:.2} d {:.2})",
                        o.x_m,
                        o.y_m,
                        o.vx_mps,
                        o.vy_mps,
                        (o.x_m - p[0]).hypot(o.y_m - p[1]) - 0.6
                    )
                })
                .collect();
            println!(
                "t {:5.1} x {:.2},{:.2} th {:6.1} v {:.2} w {:5.2} -> v {:.2} w {:5.2} brake {} adm {} rej {:?} near {}",
                w.t_s,
                st.x_m,
                st.y_m,
                st.theta_rad.to_degrees(),
                st.v_mps,
                st.omega_rps,
                d.v_mps,
                d.omega_rps,
                d.braking,
                d.admissible,
                d.rejections,
                near.join(" ")
            );
        }
        vel_hist.push(w.obstacles.iter().map(|o| [o.vx_mps, o.vy_mps]).collect());
        w.step();
    }
    if w.robots[0].status != RunStatus::Collision {
        return None;
    }
    let s = w.robots[0].state;
    let p = s.position();
    let r = w.robots[0].radius_m();
    let (j, gap) = w
        .obstacles
        .iter()
        .enumerate()
        .map(|(j, o)| (j, (o.x_m - p[0]).hypot(o.y_m - p[1]) - r - o.radius_m))
        .fold(
            (usize::MAX, f64::INFINITY),
            |a, b| if b.1 < a.1 { b } else { a },
        );
    let by_obstacle = gap <= 1e-9;
    let o = if by_obstacle {
        Some(w.obstacles[j])
    } else {
        None
    };
    let (rel, app, bounced) = match o {
        Some(o) => {
            let b = (o.y_m - p[1]).atan2(o.x_m - p[0]);
            let rel = manoa_core::local::wrap_angle(b - s.theta_rad).to_degrees();
            let to_robot = (p[1] - o.y_m).atan2(p[0] - o.x_m);
            let app =
                manoa_core::local::wrap_angle(o.vy_mps.atan2(o.vx_mps) - to_robot).to_degrees();
            let k0 = vel_hist.len().saturating_sub(30);
            let bounced = vel_hist[k0..]
                .iter()
                .any(|v| (v[j][0] - o.vx_mps).abs() + (v[j][1] - o.vy_mps).abs() > 1e-9);
            (rel, app, bounced)
        }
        None => (f64::NAN, f64::NAN, false),
    };
    let k0 = hist.len().saturating_sub(30);
    Some(Crash {
        seed,
        t: w.t_s,
        v: s.v_mps,
        rel_bearing_deg: rel,
        approach_deg: app,
        braking_steps: hist[k0..].iter().filter(|h| h.0).count(),
        bounced,
        by_obstacle,
        min_admissible: hist[k0..].iter().map(|h| h.1).min().unwrap_or(0),
    })
}

fn diag_report(planner: &str, params: &PlannerParams, n: usize, seeds: &[u64]) {
    let crashes: Vec<Crash> = seeds
        .par_iter()
        .filter_map(|&s| diagnose(planner, params, n, s))
        .collect();
    println!(
        "## {planner} @ {n}: {} collisions in {} runs",
        crashes.len(),
        seeds.len()
    );
    for c in &crashes {
        println!(
            "seed {:>20} t {:6.1} v {:.2} by_obs {} rel_bearing {:7.1}° approach {:7.1}° braking {:2}/30 min_adm {:3} bounced {}",
            c.seed,
            c.t,
            c.v,
            c.by_obstacle,
            c.rel_bearing_deg,
            c.approach_deg,
            c.braking_steps,
            c.min_admissible,
            c.bounced
        );
    }
    let k = crashes.len().max(1) as f64;
    let f = |p: &dyn Fn(&Crash) -> bool| crashes.iter().filter(|c| p(c)).count() as f64 / k;
    println!(
        "summary: stopped(v<0.05) {:.2}, braking in last 3 s {:.2}, front(|b|<60°) {:.2}, side {:.2}, behind(|b|>120°) {:.2}, bounced in last 3 s {:.2}, border {:.2}",
        f(&|c| c.v < 0.05),
        f(&|c| c.braking_steps > 0),
        f(&|c| c.rel_bearing_deg.abs() < 60.0),
        f(&|c| (60.0..=120.0).contains(&c.rel_bearing_deg.abs())),
        f(&|c| c.rel_bearing_deg.abs() > 120.0),
        f(&|c| c.bounced),
        f(&|c| !c.by_obstacle),
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: u64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(20);
    let search = args.iter().any(|a| a == "search");
    let diag = args.iter().any(|a| a == "diag");
    let train: Vec<u64> = (0..runs).map(table3_training_seed).collect();
    let test: Vec<u64> = (0..runs).map(table3_test_seed).collect();
    if search {
        let mut best = (f64::NEG_INFINITY, String::new());
        for &a4 in &[0.0, 0.5, 1.0] {
            for &a5 in &[0.5, 1.0, 2.0] {
                for &a6 in &[0.0, 0.5, 1.0, 2.0] {
                    let p = weights(&[
                        ("path_following", a4),
                        ("goal_distance", a5),
                        ("danger_zone", a6),
                    ]);
                    let s20 = rate("IDWA", &p, 20, &train).success;
                    let s40 = rate("IDWA", &p, 40, &train).success;
                    let score = s20 + s40;
                    println!("train a4={a4} a5={a5} a6={a6}: 20 → {s20:.2}, 40 → {s40:.2}");
                    if score > best.0 {
                        best = (score, format!("a4={a4} a5={a5} a6={a6}"));
                    }
                }
            }
        }
        println!("best on training seeds: {} (sum {:.2})", best.1, best.0);
    }
    // environment overrides of the weights (W_<critic> for IDWA, D_<critic> for DWA)
    let mut p = PlannerParams::default();
    let mut pi = PlannerParams::default();
    for name in [
        "heading",
        "clearance",
        "velocity",
        "path_following",
        "goal_distance",
        "danger_zone",
    ] {
        if let Some(w) = env(&format!("W_{name}")) {
            pi.weights.insert(name.to_string(), w);
        }
        if let Some(w) = env(&format!("D_{name}")) {
            p.weights.insert(name.to_string(), w);
        }
    }
    if diag {
        for n in [20, 40] {
            for planner in ["IDWA", "DWA"] {
                diag_report(planner, if planner == "DWA" { &p } else { &pi }, n, &train);
            }
        }
        return;
    }
    if let Some(t) = env("W_PREDICT") {
        pi.window.predict_time_s = t;
    }
    if args.iter().any(|a| a == "heldout") {
        // the Python suite's trial seeds: derive_seed(S, ["table3", obstacles, trial])
        println!("| master seed | obstacles | DWA | IDWA |");
        println!("|---|---|---|---|");
        let mut pooled: BTreeMap<(usize, &str), (usize, usize)> = BTreeMap::new();
        for master in 11..=15u64 {
            for n in [20usize, 40, 60] {
                let seeds: Vec<u64> = (0..10)
                    .map(|t| {
                        manoa_core::derive_seed(master, &["table3", &n.to_string(), &t.to_string()])
                    })
                    .collect();
                let d = rate("DWA", &p, n, &seeds).success;
                let i = rate("IDWA", &pi, n, &seeds).success;
                for (name, r) in [("DWA", d), ("IDWA", i)] {
                    let e = pooled.entry((n, name)).or_default();
                    e.0 += (r * 10.0).round() as usize;
                    e.1 += 10;
                }
                println!("| {master} | {n} | {d:.2} | {i:.2} |");
            }
        }
        for ((n, name), (k, m)) in &pooled {
            println!(
                "pooled {name} @ {n}: {k}/{m} = {:.2}",
                *k as f64 / *m as f64
            );
        }
        return;
    }
    let only = std::env::var("ONLY").ok();
    println!("scene: {:?}", scene());
    println!(
        "| split | obstacles | planner | success | collisions | timeouts | length (m) | time (s) | smoothness (rad/m) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let split_only = std::env::var("SPLIT").ok();
    for (split, seeds) in [("train", &train), ("test", &test)] {
        if split_only.as_deref().is_some_and(|o| o != split) {
            continue;
        }
        for n in [20, 40, 60] {
            for planner in ["DWA", "IDWA"] {
                if only.as_deref().is_some_and(|o| o != planner) {
                    continue;
                }
                let s = rate(planner, if planner == "DWA" { &p } else { &pi }, n, seeds);
                println!(
                    "| {split} | {n} | {planner} | {:.2} | {} | {} | {:.2} | {:.1} | {:.3} |",
                    s.success, s.collisions, s.timeouts, s.length, s.time, s.smooth
                );
            }
        }
    }
}
