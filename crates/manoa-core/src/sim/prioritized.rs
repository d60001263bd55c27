//! Prioritized coordination of a world's robots: their timed plans from
//! [`crate::fleet::schedule`] (priority by guide length, shortest first), made their guides
//! and handed to the executor ([`crate::fleet::execute`]).

use super::coordination::{CoordinationParams, ranks_by_length};
use super::scenario::guide_length_m;
use super::world::{RunStatus, World};
use crate::fleet::execute::Executor;
use crate::fleet::lattice::step_for;
use crate::fleet::schedule::{Agent, ScheduleParams, schedule};
use crate::local::GuidePath;

/// Most states one robot's search expands (chosen: 400,000, about a second).
pub const MAX_EXPANSIONS: usize = 400_000;

/// A timed path may end this much inside the arrival tolerance, m (chosen: 0.05).
pub const GOAL_MARGIN_M: f64 = 0.05;

/// Plans the running robots of `world` (each keeping `clearances_m[i]` from the static map)
/// and installs the executor; a robot without a timed plan keeps its guide and drives
/// reactively. Returns the number of robots with a timed plan.
pub fn coordinate(world: &mut World, p: &CoordinationParams, clearances_m: &[f64]) -> usize {
    let agents: Vec<Agent> = world
        .robots
        .iter()
        .zip(clearances_m)
        .map(|(r, &c)| Agent {
            start: r.state.position(),
            goal: r.guide.final_goal(),
            radius_m: r.radius_m(),
            clearance_m: c,
            speed_mps: r.planner.limits.max_speed_mps * p.plan_speed_fraction,
            goal_radius_m: (world.params.goal_tolerance_m - GOAL_MARGIN_M).max(0.0),
        })
        .collect();
    let lengths: Vec<f64> = world
        .robots
        .iter()
        .map(|r| guide_length_m(&r.guide))
        .collect();
    let rank = ranks_by_length(&lengths);
    let mut order: Vec<usize> = (0..agents.len())
        .filter(|&i| world.robots[i].status == RunStatus::Running)
        .collect();
    order.sort_by_key(|&i| rank[i]);
    let sp = ScheduleParams {
        margin_m: p.margin_m,
        start_reserve_s: p.start_reserve_s,
        max_reschedules: p.max_reschedules,
        lattice_m: p.lattice_m,
        max_time_s: world.params.max_time_s,
        max_expansions: MAX_EXPANSIONS,
        delay_step_s: p.delay_step_s,
        random_restarts: p.random_restarts,
    };
    let s = schedule(&world.map, &agents, &order, &sp);
    let tol = world.params.switch_tolerance_m;
    let mut planned = 0;
    for (i, plan) in s.plans.iter().enumerate() {
        let Some(plan) = plan else { continue };
        let mut nodes: Vec<[f64; 2]> = plan.waypoints.iter().map(|w| w.position).collect();
        // the guide ends at the goal itself (arrival is judged there)
        nodes.push(agents[i].goal);
        if let Ok(g) = GuidePath::new(corners(&nodes), tol) {
            world.robots[i].guide = g;
            planned += 1;
        }
    }
    let step = step_for(world.map.resolution_m(), p.lattice_m);
    world.executor = Some(Executor::new(&s, step));
    planned
}

/// The corners of a polyline: its first and last points and every point where it turns.
fn corners(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out: Vec<[f64; 2]> = Vec::with_capacity(p.len());
    for (k, &q) in p.iter().enumerate() {
        if k == 0 || k + 1 == p.len() {
            out.push(q);
            continue;
        }
        let a = *out.last().expect("the first point");
        let b = p[k + 1];
        let (u, v) = ([q[0] - a[0], q[1] - a[1]], [b[0] - q[0], b[1] - q[1]]);
        let cross = u[0] * v[1] - u[1] * v[0];
        let dot = u[0] * v[0] + u[1] * v[1];
        let scale = u[0].hypot(u[1]) * v[0].hypot(v[1]);
        if cross.abs() > 1e-9 * scale.max(1e-12) || dot <= 0.0 {
            out.push(q);
        }
    }
    out
}
