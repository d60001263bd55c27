//! Diagnostics of a robot's last seconds before its first contact: its speed, command and the
//! nearest moving obstacle (distance, closing speed) every step.
//!
//! `cargo run --release -p manoa-core --example obstacle_probe -- SCENARIO.json ROBOT`

#[path = "common/scenario_file.rs"]
mod scenario_file;

use manoa_core::sim::RunStatus;

fn main() {
    let path = std::env::args().nth(1).expect("a scenario JSON file");
    let i: usize = std::env::args().nth(2).expect("a robot").parse().unwrap();
    let (s, map) = scenario_file::load_scenario(&path);
    let mut w = s.build_world(&map).expect("a world");
    let mut log: Vec<String> = Vec::new();
    let at: Vec<f64> = std::env::var("AT")
        .ok()
        .map(|t| t.split(',').map(|x| x.parse().unwrap()).collect())
        .unwrap_or_default();
    while w.running() && w.robots[i].status == RunStatus::Running {
        if at.iter().any(|&t| (t - w.t_s).abs() < 1e-6) {
            decide(&mut w, i);
        }
        w.step();
        let st = w.robots[i].state;
        let r = w.robots[i].radius_m();
        let mut best = (f64::INFINITY, 0.0, 0usize);
        for (k, o) in w.obstacles.iter().enumerate() {
            let dx = o.x_m - st.x_m;
            let dy = o.y_m - st.y_m;
            let d = dx.hypot(dy);
            let gap = d - r - o.radius_m;
            if gap < best.0 {
                let (vx, vy) = (o.view().vx_mps, o.view().vy_mps);
                let rvx = vx - st.v_mps * st.theta_rad.cos();
                let rvy = vy - st.v_mps * st.theta_rad.sin();
                let closing = -(rvx * dx + rvy * dy) / d.max(1e-9);
                best = (gap, closing, k);
            }
        }
        let mut rob = f64::INFINITY;
        for (j, q) in w.robots.iter().enumerate() {
            if j != i {
                rob =
                    rob.min((q.state.x_m - st.x_m).hypot(q.state.y_m - st.y_m) - r - q.radius_m());
            }
        }
        log.push(format!(
            "t {:.1} ({:.2},{:.2},{:.2}) v {:.2} w {:.2} obs#{} gap {:.2} closing {:.2} robot gap {:.2} held {} {:?}",
            w.t_s, st.x_m, st.y_m, st.theta_rad, st.v_mps, st.omega_rps, best.2, best.0, best.1, rob,
            w.held(i), w.robots[i].status
        ));
    }
    let n = log.len();
    for l in &log[n.saturating_sub(40)..] {
        println!("{l}");
    }
}

/// The planner's decision for robot `i` now (moving obstacles and other robots at constant velocity).
fn decide(w: &mut manoa_core::sim::World, i: usize) {
    use manoa_core::local::{Observation, ObstacleView};
    let st = w.robots[i].state;
    let mut seen: Vec<ObstacleView> = w.obstacles.iter().map(|o| o.view()).collect();
    for (j, q) in w.robots.iter().enumerate() {
        if j != i {
            let s = q.state;
            seen.push(ObstacleView {
                x_m: s.x_m,
                y_m: s.y_m,
                vx_mps: s.v_mps * s.theta_rad.cos(),
                vy_mps: s.v_mps * s.theta_rad.sin(),
                radius_m: q.radius_m(),
            });
        }
    }
    seen.retain(|o| {
        (o.x_m - st.x_m).hypot(o.y_m - st.y_m) - o.radius_m <= w.params.sensing_range_m
    });
    let (a, b) = w.robots[i].guide.segment();
    let map = w.map.clone();
    let obs = Observation {
        map: &map,
        state: st,
        interim_start_m: a,
        interim_goal_m: b,
        obstacles: &seen,
    };
    let d = w.robots[i].planner.command(&obs, true);
    println!(
        "DECIDE t {:.1} v {:.2} w {:.2} braking {} admissible {}/{} rejections {:?}",
        w.t_s, d.v_mps, d.omega_rps, d.braking, d.admissible, d.candidates, d.rejections
    );
    if let Some(e) = d.evaluation {
        println!("  critics {:?} weights {:?}", e.critics, e.weights);
        let mut rows = e.rows.clone();
        rows.sort_by(|x, y| y.total.total_cmp(&x.total));
        for r in rows.iter().take(5) {
            println!(
                "  v {:.2} w {:.2} total {:.3} raw {:?}",
                r.v_mps, r.omega_rps, r.total, r.raw
            );
        }
        if let Some(k) = e.winner {
            let r = &e.rows[k];
            println!(
                "  WIN v {:.2} w {:.2} total {:.3} raw {:?}",
                r.v_mps, r.omega_rps, r.total, r.raw
            );
        }
    }
}
