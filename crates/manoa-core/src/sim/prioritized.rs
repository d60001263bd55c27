//! Prioritized coordination of a world's robots: their timed plans from
//! [`crate::fleet::schedule`] (priority by guide length, shortest first), made their guides
//! and handed to the executor ([`crate::fleet::execute`]).

use super::coordination::{CoordinationParams, ranks_by_length};
use super::world::{Replanner, RunStatus, World};
use crate::fleet::execute::Executor;
use crate::fleet::lattice::step_for;
use crate::fleet::schedule::{Agent, ScheduleParams, schedule_cached};
use crate::local::GuidePath;

/// Most states one robot's search expands (chosen: 400,000, about a second).
pub const MAX_EXPANSIONS: usize = 400_000;

/// A timed path may end this much inside the arrival tolerance, m (chosen: 0.05).
pub const GOAL_MARGIN_M: f64 = 0.05;

/// The state of re-planning ([`CoordinationParams::replan_deviation_m`]): what a world needs
/// to plan its robots again.
#[derive(Debug, Clone, PartialEq)]
pub struct Replanning {
    /// The coordination's parameters.
    pub params: CoordinationParams,
    /// Each robot's clearance from the static map, m.
    pub clearances_m: Vec<f64>,
    /// The priorities of the first planning (kept: a re-planning changes no priority).
    pub rank: Vec<usize>,
    /// When the robots were last planned, s.
    pub last_s: f64,
    /// Re-plannings so far.
    pub count: usize,
}

/// Plans the running robots of `world` (each keeping `clearances_m[i]` from the static map)
/// and installs the executor; a robot without a timed plan keeps its guide and drives
/// reactively. Returns the number of robots with a timed plan.
pub fn coordinate(world: &mut World, p: &CoordinationParams, clearances_m: &[f64]) -> usize {
    let lengths: Vec<f64> = world.robots.iter().map(|r| r.guide.length_m()).collect();
    let rank = ranks_by_length(&lengths);
    world.replanning = Some(Box::new(Replanning {
        params: *p,
        clearances_m: clearances_m.to_vec(),
        rank: rank.clone(),
        last_s: world.t_s,
        count: 0,
    }));
    plan_all(world, p, clearances_m, &rank)
}

/// Plans the robots of `world` again from where they are (see [`Replanning`]), if one of them
/// is off its plan by [`CoordinationParams::replan_deviation_m`] and the last planning is at
/// least [`CoordinationParams::replan_interval_s`] old. Returns whether it did.
pub fn replan_if_off(world: &mut World) -> bool {
    let Some(mut r) = world.replanning.take() else {
        return false;
    };
    let did = r.replan_if_off(world);
    world.replanning = Some(r);
    did
}

impl Replanner for Replanning {
    fn replan_if_off(&mut self, world: &mut World) -> bool {
        let p = self.params;
        if p.replan_deviation_m <= 0.0 || world.t_s - self.last_s < p.replan_interval_s - 1e-9 {
            return false;
        }
        let Some(ex) = world.executor.as_ref() else {
            return false;
        };
        let off = world.robots.iter().enumerate().any(|(i, r)| {
            r.status == RunStatus::Running
                && ex
                    .deviation_m(i, r.state.position())
                    .is_some_and(|d| d > p.replan_deviation_m)
        });
        if !off {
            return false;
        }
        plan_all(world, &p, &self.clearances_m, &self.rank);
        self.last_s = world.t_s;
        self.count += 1;
        true
    }

    fn params(&self) -> &CoordinationParams {
        &self.params
    }

    fn count(&self) -> usize {
        self.count
    }
}

/// The planning itself: robots that have stopped (arrived, collided) are fixed discs where
/// they stand, planned first; the running ones follow in `rank` order from where they are.
fn plan_all(
    world: &mut World,
    p: &CoordinationParams,
    clearances_m: &[f64],
    rank: &[usize],
) -> usize {
    let agents: Vec<Agent> = world
        .robots
        .iter()
        .zip(clearances_m)
        .map(|(r, &c)| Agent {
            start: r.state.position(),
            goal: if r.status == RunStatus::Running {
                r.guide.final_goal()
            } else {
                r.state.position()
            },
            radius_m: r.radius_m(),
            clearance_m: c,
            speed_mps: r.planner.limits.max_speed_mps * p.plan_speed_fraction,
            goal_radius_m: (world.params.goal_tolerance_m - GOAL_MARGIN_M).max(0.0),
        })
        .collect();
    let running = |i: usize| world.robots[i].status == RunStatus::Running;
    let mut order: Vec<usize> = (0..agents.len()).filter(|&i| !running(i)).collect();
    let mut moving: Vec<usize> = (0..agents.len()).filter(|&i| running(i)).collect();
    moving.sort_by_key(|&i| rank[i]);
    order.extend(moving);
    let sp = ScheduleParams {
        margin_m: p.plan_margin_m,
        start_reserve_s: p.start_reserve_s,
        max_reschedules: p.max_reschedules,
        lattice_m: p.lattice_m,
        max_time_s: world.params.max_time_s,
        max_expansions: MAX_EXPANSIONS,
        delay_step_s: p.delay_step_s,
        random_restarts: p.random_restarts,
    };
    let s = schedule_cached(&world.map, &agents, &order, &sp, &mut world.lattices);
    let tol = world.params.switch_tolerance_m;
    let mut planned = 0;
    for (i, plan) in s.plans.iter().enumerate() {
        let Some(plan) = plan else { continue };
        if world.robots[i].status != RunStatus::Running {
            continue;
        }
        let mut nodes: Vec<[f64; 2]> = plan.waypoints.iter().map(|w| w.position).collect();
        // the guide ends at the goal itself (arrival is judged there)
        nodes.push(agents[i].goal);
        if let Ok(g) = GuidePath::new(corners(&nodes), tol) {
            world.robots[i].guide = g;
            planned += 1;
        }
    }
    let step = step_for(world.map.resolution_m(), p.lattice_m);
    let mut ex = Executor::with_lag(&s, step, p.plan_lag_m);
    if let Some(old) = &world.executor {
        // the counters run on across re-plannings
        ex.holds.clone_from(&old.holds);
        ex.wait_time_s.clone_from(&old.wait_time_s);
    }
    world.executor = Some(ex);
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
