//! Episodes: run a [`World`] at fixed dt until every robot has arrived or collided, or the
//! time limit passes (never an unbounded loop), logging poses and computing the metrics.
//!
//! Metrics (one definition each, used everywhere):
//! * `moving_time_s`: the time at which the robot arrived, collided or timed out.
//! * `path_length_m`: the sum of the distances between consecutive logged positions while it
//!   drove.
//! * `smoothness`: total absolute heading change, in radians, per metre of driven path — the
//!   heading measured between consecutive logged positions, steps shorter than 1e-9 m ignored
//!   (0 for a path shorter than 1e-9 m).
//! * `status` at the time limit: `deadlock` if the robot is stuck then (not holding for a named
//!   reason, less than 5 cm moved in the last 10 s; see [`super::recovery`]), else `timeout`.
//! * `min_clearance_m`: the minimum over logged steps (initial state included) of the
//!   distance from the robot disc's boundary to the nearest static obstacle, border, moving
//!   obstacle disc or other robot disc.
//! * against a robot's global path (when its guide is one, [`super::world::SimRobot::global_length_m`]):
//!   `growth_rate` = (driven − global) / global, and the mean and largest distance of its
//!   logged positions (the initial one and one after every step it drove) from that polyline.

use super::coordination::dist_to_polyline;
use super::trace::{Radii, Trace, TraceHeader, TraceMap, TraceStep};
use super::world::{RunStatus, World};
use crate::local::wrap_angle;
use serde::Serialize;
use std::time::Instant;

/// One robot's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotOutcome {
    /// `reached`, `collision`, `timeout`, `deadlock` (the time limit passed while it was stuck,
    /// see [`super::recovery`]) or `no_path`.
    pub status: RunStatus,
    /// See the module docs, s.
    pub moving_time_s: f64,
    /// See the module docs, m.
    pub path_length_m: f64,
    /// See the module docs, rad/m.
    pub smoothness: f64,
    /// See the module docs, m.
    pub min_clearance_m: f64,
    /// Secondary departures (holds) under priority coordination (0 without it).
    pub yields: u32,
    /// Time spent holding under priority coordination, s.
    pub wait_time_s: f64,
    /// Recoveries started after being stuck (see [`super::recovery`]).
    pub recoveries: u32,
    /// The length of its global path, m (`None` unless its guide came from a global planner).
    pub global_length_m: Option<f64>,
    /// Path length growth against the global path, `(driven − global) / global` (`None`
    /// without one).
    pub growth_rate: Option<f64>,
    /// Mean distance of its logged positions (initial one included, while it drove) from its
    /// global path, m (`None` without one).
    pub mean_deviation_m: Option<f64>,
    /// The largest such distance, m (`None` without a global path).
    pub max_deviation_m: Option<f64>,
}

/// The outcome of an episode.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeOutcome {
    /// One outcome per robot, in robot order.
    pub robots: Vec<RobotOutcome>,
    /// Steps simulated.
    pub steps: usize,
    /// Final time, s.
    pub time_s: f64,
    /// Robot-steps simulated: the running robots summed over the steps.
    pub robot_steps: usize,
    /// Wall-clock time of the simulation alone (the world's steps, without the metrics and
    /// the trace), ms. Not part of equality: two runs of one seed are equal.
    pub wall_ms: f64,
    /// Wall-clock time of the global planning that built the world, ms ([`World::global_ms`]).
    /// Not part of equality.
    pub global_ms: f64,
}

impl PartialEq for EpisodeOutcome {
    fn eq(&self, o: &Self) -> bool {
        self.robots == o.robots
            && self.steps == o.steps
            && self.time_s == o.time_s
            && self.robot_steps == o.robot_steps
    }
}

/// Accumulates the smoothness and length metrics of one polyline.
#[derive(Debug, Clone, Default)]
pub struct PathMetrics {
    last: Option<[f64; 2]>,
    last_heading: Option<f64>,
    /// Path length so far, m.
    pub length_m: f64,
    /// Total absolute heading change so far, rad.
    pub turn_rad: f64,
}

impl PathMetrics {
    /// Adds the next logged position.
    pub fn push(&mut self, p: [f64; 2]) {
        if let Some(q) = self.last {
            let d = (p[0] - q[0]).hypot(p[1] - q[1]);
            self.length_m += d;
            if d >= 1e-9 {
                let h = (p[1] - q[1]).atan2(p[0] - q[0]);
                if let Some(h0) = self.last_heading {
                    self.turn_rad += wrap_angle(h - h0).abs();
                }
                self.last_heading = Some(h);
            }
        }
        self.last = Some(p);
    }

    /// Smoothness: turn per metre (0 for an empty path), rad/m.
    pub fn smoothness(&self) -> f64 {
        if self.length_m < 1e-9 {
            0.0
        } else {
            self.turn_rad / self.length_m
        }
    }
}

/// Smoothness of a polyline (see the module docs), rad/m.
///
/// ```
/// use manoa_core::sim::episode::smoothness;
/// // a right angle over 2 m of path
/// let s = smoothness(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]);
/// assert!((s - std::f64::consts::FRAC_PI_2 / 2.0).abs() < 1e-12);
/// ```
pub fn smoothness(points: &[[f64; 2]]) -> f64 {
    let mut m = PathMetrics::default();
    for &p in points {
        m.push(p);
    }
    m.smoothness()
}

/// The distances of a robot's logged positions from its global path: their sum (in logging
/// order), count and largest.
#[derive(Debug, Clone, Default)]
struct Deviation {
    sum_m: f64,
    count: usize,
    max_m: f64,
}

impl Deviation {
    fn push(&mut self, p: [f64; 2], global: Option<&[[f64; 2]]>) {
        if let Some(nodes) = global {
            let d = dist_to_polyline(p, nodes);
            self.sum_m += d;
            self.count += 1;
            self.max_m = self.max_m.max(d);
        }
    }

    fn mean(&self) -> Option<f64> {
        (self.count > 0).then(|| self.sum_m / self.count as f64)
    }

    fn max(&self) -> Option<f64> {
        (self.count > 0).then_some(self.max_m)
    }
}

/// Context written into the trace header.
#[derive(Debug, Clone, Default)]
pub struct TraceInfo {
    /// Planner label.
    pub planner: String,
    /// Seed of the episode.
    pub seed: Option<u64>,
}

fn log_step(world: &World, active: &[bool]) -> TraceStep {
    TraceStep {
        t: world.t_s,
        robots: world
            .robots
            .iter()
            .map(|r| {
                let s = r.state;
                [s.x_m, s.y_m, s.theta_rad, s.v_mps, s.omega_rps]
            })
            .collect(),
        obstacles: world.obstacles.iter().map(|o| [o.x_m, o.y_m]).collect(),
        active: if active.iter().all(|&a| a) {
            None
        } else {
            Some(active.to_vec())
        },
        // held for a named reason: a secondary departure (hold or keep-out row) or a
        // recovery wait — what the stuck test and the verifier's `deadlocked` exempt
        holding: {
            let held: Vec<bool> = (0..world.robots.len()).map(|i| world.held(i)).collect();
            held.iter().any(|&h| h).then_some(held)
        },
    }
}

/// Runs `world` to the end; returns the outcome and, if `trace` is given, the trace.
pub fn run_episode(
    world: &mut World,
    trace: Option<&TraceInfo>,
) -> (EpisodeOutcome, Option<Trace>) {
    let n = world.robots.len();
    let mut metrics = vec![PathMetrics::default(); n];
    let mut min_clear = vec![f64::INFINITY; n];
    let mut end_time = vec![0.0; n];
    let mut steps_log = Vec::new();
    // the initial state
    // robots without a global path (status `NoPath`) never drive: inactive from the start
    let drives: Vec<bool> = world
        .robots
        .iter()
        .map(|r| r.status == RunStatus::Running)
        .collect();
    // the global paths the deviation is measured against (the guides as planned)
    let globals: Vec<Option<Vec<[f64; 2]>>> = world
        .robots
        .iter()
        .map(|r| r.global_length_m.map(|_| r.guide.nodes().to_vec()))
        .collect();
    let mut deviation = vec![Deviation::default(); n];
    for i in 0..n {
        metrics[i].push(world.robots[i].state.position());
        if drives[i] {
            deviation[i].push(world.robots[i].state.position(), globals[i].as_deref());
        }
        min_clear[i] = world.clearance_m(i);
        if drives[i] && min_clear[i] <= 0.0 {
            world.robots[i].status = RunStatus::Collision;
        }
    }
    if trace.is_some() {
        steps_log.push(log_step(world, &drives));
    }
    let max_steps = world.params.max_steps();
    let (mut robot_steps, mut wall_s) = (0usize, 0.0f64);
    while world.running() && world.steps < max_steps {
        let active: Vec<bool> = world
            .robots
            .iter()
            .map(|r| r.status == RunStatus::Running)
            .collect();
        robot_steps += active.iter().filter(|&&a| a).count();
        // the step's clearances need be exact only below each robot's minimum so far
        world.clearance_caps_m.clone_from(&min_clear);
        let t0 = Instant::now();
        world.step();
        wall_s += t0.elapsed().as_secs_f64();
        for i in 0..n {
            if active[i] {
                metrics[i].push(world.robots[i].state.position());
                deviation[i].push(world.robots[i].state.position(), globals[i].as_deref());
                min_clear[i] = min_clear[i].min(world.clearance_after_step_m[i]);
                end_time[i] = world.t_s;
            }
        }
        if trace.is_some() {
            steps_log.push(log_step(world, &active));
        }
    }
    let stuck: Vec<bool> = (0..n).map(|i| world.is_stuck(i)).collect();
    for (r, stuck) in world.robots.iter_mut().zip(stuck) {
        if r.status == RunStatus::Running {
            r.status = if stuck {
                RunStatus::Deadlock
            } else {
                RunStatus::Timeout
            };
        }
    }
    let outcome = EpisodeOutcome {
        robots: (0..n)
            .map(|i| RobotOutcome {
                status: world.robots[i].status,
                moving_time_s: end_time[i],
                path_length_m: metrics[i].length_m,
                smoothness: metrics[i].smoothness(),
                min_clearance_m: min_clear[i],
                yields: world.coordination.as_ref().map_or(0, |c| c.yields[i])
                    + world.executor.as_ref().map_or(0, |e| e.holds[i]),
                wait_time_s: world
                    .coordination
                    .as_ref()
                    .map_or(0.0, |c| c.wait_time_s[i])
                    + world.executor.as_ref().map_or(0.0, |e| e.wait_time_s[i]),
                recoveries: world.recovery.get(i).map_or(0, |r| r.count),
                global_length_m: world.robots[i].global_length_m,
                growth_rate: world.robots[i]
                    .global_length_m
                    .map(|g| (metrics[i].length_m - g) / g),
                mean_deviation_m: globals[i].as_ref().and_then(|_| deviation[i].mean()),
                max_deviation_m: globals[i].as_ref().and_then(|_| deviation[i].max()),
            })
            .collect(),
        steps: world.steps,
        time_s: world.t_s,
        robot_steps,
        wall_ms: wall_s * 1e3,
        global_ms: world.global_ms,
    };
    let trace = trace.map(|info| Trace {
        header: TraceHeader {
            map: TraceMap::from_map(&world.map),
            robot_radius_m: Radii::from_list(
                &world
                    .robots
                    .iter()
                    .map(|r| r.radius_m())
                    .collect::<Vec<_>>(),
            ),
            obstacle_radius_m: Radii::from_list(
                &world
                    .obstacles
                    .iter()
                    .map(|o| o.radius_m)
                    .collect::<Vec<_>>(),
            ),
            dt_s: world.params.dt_s,
            planner: info.planner.clone(),
            seed: info.seed,
            goals: world.robots.iter().map(|r| r.guide.final_goal()).collect(),
            goal_tolerance_m: Some(world.params.goal_tolerance_m),
            guides: world
                .robots
                .iter()
                .map(|r| {
                    if r.status == RunStatus::NoPath {
                        Vec::new() // no global path: no guide to show
                    } else {
                        r.guide.nodes().to_vec()
                    }
                })
                .collect(),
        },
        steps: steps_log,
    });
    (outcome, trace)
}
