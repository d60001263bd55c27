//! Diagnostics of prioritized coordination on one scenario (JSON, its `map` a file next to
//! it): the schedule (order, re-schedulings, delays, timed paths' end times) and the run
//! (each robot's status, progress along its plan, holds).
//!
//! `cargo run --release -p manoa-core --example fleet_probe -- SCENARIO.json`

#[path = "common/scenario_file.rs"]
mod scenario_file;

use manoa_core::sim::episode::run_episode;

fn main() {
    let path = std::env::args().nth(1).expect("a scenario JSON file");
    let (s, map) = scenario_file::load_scenario(&path);
    let t0 = std::time::Instant::now();
    let mut world = s.build_world(&map).expect("a world");
    println!(
        "build {:.1} ms, mode {:?}",
        t0.elapsed().as_secs_f64() * 1e3,
        s.coordination_mode()
    );
    if let Some(ex) = &world.executor {
        println!(
            "order {:?} reschedules {} delays {:?}",
            ex.order, ex.reschedules, ex.delays_s
        );
        for i in 0..world.robots.len() {
            println!(
                "robot {i}: plan {} waypoints {} planned arrival {:?}",
                ex.has_plan(i),
                ex.path(i).map_or(0, |p| p.len()),
                ex.planned_arrival_s(i)
            );
        }
    }
    if let Ok(r) = std::env::var("PLAN") {
        let i: usize = r.parse().unwrap();
        let ex = world.executor.as_ref().unwrap();
        let pts = ex.path(i).unwrap();
        for (k, p) in pts.iter().enumerate() {
            if k < 14 || k % 5 == 0 || k + 1 == pts.len() {
                print!("{k}:({:.2},{:.2}) ", p[0], p[1]);
            }
        }
        println!();
    }
    if let Ok(t) = std::env::var("CHAIN") {
        let t: f64 = t.parse().unwrap();
        let mut w2 = s.build_world(&map).unwrap();
        while w2.t_s < t {
            w2.step();
        }
        for i in 0..w2.robots.len() {
            let c = w2.plan_command(i);
            println!(
                "chain robot {i} {:?} at {:?} block {:?} prog {:?} waits for {:?} cap {:?}",
                w2.robots[i].status,
                w2.executor.as_ref().and_then(|e| e.blocking(i)),
                w2.robots[i].state.position(),
                w2.executor.as_ref().and_then(|e| e.progress(i)),
                c.and_then(|c| c.waiting_for),
                c.map(|c| c.speed_cap_mps)
            );
        }
    }
    if let Ok(watch) = std::env::var("WATCH") {
        let i: usize = watch.parse().unwrap();
        let mut w2 = s.build_world(&map).unwrap();
        for k in 0..600 {
            w2.step();
            if k % 10 == 0 {
                let st = w2.robots[i].state;
                let c = w2.plan_command(i);
                println!(
                    "t {:.1} ({:.2},{:.2},{:.2}) v {:.2} {:?} prog {:?} {:?} held {} stuck {}",
                    w2.t_s,
                    st.x_m,
                    st.y_m,
                    st.theta_rad,
                    st.v_mps,
                    w2.robots[i].status,
                    w2.executor.as_ref().and_then(|e| e.progress(i)),
                    c.map(|c| (
                        c.interim_start,
                        c.interim_goal,
                        c.speed_cap_mps,
                        c.waiting_for
                    )),
                    w2.held(i),
                    w2.is_stuck(i)
                );
            }
        }
    }
    let t_run = std::time::Instant::now();
    let (out, _) = run_episode(&mut world, None);
    // (stderr: the outcome on stdout stays comparable between builds)
    eprintln!("run {:.1} ms", t_run.elapsed().as_secs_f64() * 1e3);
    for (i, r) in out.robots.iter().enumerate() {
        let p = world.robots[i].state.position();
        println!(
            "robot {i}: {:?} at ({:.2}, {:.2}) t {:.1} progress {:?} holds {} wait {:.1} rec {} replans {}",
            r.status,
            p[0],
            p[1],
            r.moving_time_s,
            world.executor.as_ref().and_then(|e| e.progress(i)),
            r.yields,
            r.wait_time_s,
            r.recoveries,
            world.replanning.as_ref().map_or(0, |r| r.count())
        );
    }
}
