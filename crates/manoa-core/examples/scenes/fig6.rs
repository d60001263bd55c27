//! Experiment 4 (paper Figure 6): several robots, each following its own global path, among 20
//! moving obstacles — NOA-DWA against MANOA-IDWA with priority coordination
//! ([`manoa_core::sim::coordination`]), and ours, MANOA+-IDWA+, with and without it ([`FIG6_STACKS`]).
//!
//! The scene (chosen): Experiment 3's kind of map — 22 m × 22 m, cells of 2 m, 30 % seeded blocks
//! ([`FIG6_MAP_SEED`]) — with the cells around eight endpoints kept free; robots swap to the
//! opposite side: 4 robots along the two diagonals ((1, 1) ⇄ (21, 21), (21, 1) ⇄ (1, 21)), 8 robots
//! add the two axes ((11, 1) ⇄ (11, 21), (1, 11) ⇄ (21, 11)), so every path meets others near
//! the centre. 20 moving obstacles as in Experiments 2 and 3, spawned from the trial seed, 3 m
//! from every start and goal; every stack of a trial meets the same ones. Global paths keep 0.5 m
//! from the blocks; each robot's global planner seed is derived from the trial seed and its
//! index. A robot starts at rest heading along its guide's first segment.

use super::table3::Table3Scene;
use super::table4::{
    TABLE4_GLOBAL_CLEARANCE_M, TABLE4_MAP_SIDE, TABLE4_RESOLUTION_M, find_stack, scene_map,
};
use manoa_core::global::PlannerOptions;
use manoa_core::grid::GridMap;
use manoa_core::local::{GuidePath, LocalPlanner, PlannerKind, PlannerParams, RobotLimits};
use manoa_core::sim::coordination::{Coordination, CoordinationParams, dist_to_polyline};
use manoa_core::sim::episode::{TraceInfo, run_episode};
use manoa_core::sim::fusion::plan_route;
use manoa_core::sim::obstacles::spawn_obstacles;
use manoa_core::sim::trace::Trace;
use manoa_core::sim::world::{RunStatus, SimParams, SimRobot, World};
use manoa_core::{Error, Result, derive_seed, rng_from_seed};
use serde::Serialize;

/// Seed of the map generator (chosen).
pub const FIG6_MAP_SEED: u64 = 6;
/// Moving obstacles in every trial (the paper: 20).
pub const FIG6_OBSTACLES: usize = 20;
/// Start → goal of each robot, m; the first 4 are the 4-robot scene.
pub const FIG6_ROBOTS: [([f64; 2], [f64; 2]); 8] = [
    ([1.0, 1.0], [21.0, 21.0]),
    ([21.0, 21.0], [1.0, 1.0]),
    ([21.0, 1.0], [1.0, 21.0]),
    ([1.0, 21.0], [21.0, 1.0]),
    ([11.0, 1.0], [11.0, 21.0]),
    ([11.0, 21.0], [11.0, 1.0]),
    ([1.0, 11.0], [21.0, 11.0]),
    ([21.0, 11.0], [1.0, 11.0]),
];
/// The stacks: (label, global planner, local planner, coordinated). The first two are the
/// paper's (its MANOA and IDWA, with our reading of its priority coordination); then ours,
/// MANOA+-IDWA+, coordinated and, as the coordination's control, uncoordinated.
pub const FIG6_STACKS: [(&str, &str, &str, bool); 4] = [
    ("MANOA-IDWA", "manoa", "IDWA", true),
    ("NOA-DWA", "noa", "DWA", false),
    ("MANOA+-IDWA+", "manoa-plus", "IDWA+", true),
    ("MANOA+-IDWA+-uncoordinated", "manoa-plus", "IDWA+", false),
];

/// The experiment's static map (the same in every trial).
pub fn fig6_map() -> Result<GridMap> {
    let mut keep = Vec::new();
    for (s, g) in FIG6_ROBOTS {
        for p in [s, g] {
            let (ci, cj) = (
                (p[0] / TABLE4_RESOLUTION_M) as usize,
                (p[1] / TABLE4_RESOLUTION_M) as usize,
            );
            for j in cj.saturating_sub(1)..=(cj + 1).min(TABLE4_MAP_SIDE - 1) {
                for i in ci.saturating_sub(1)..=(ci + 1).min(TABLE4_MAP_SIDE - 1) {
                    keep.push((i, j));
                }
            }
        }
    }
    scene_map(keep, FIG6_MAP_SEED)
}

/// One row of Experiment 4's runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Fig6Record {
    /// The stack's label.
    pub stack: String,
    /// Number of robots.
    pub robots: usize,
    /// Trial index (0 unless set by the caller).
    pub trial: usize,
    /// The trial seed.
    pub seed: u64,
    /// "reached" (every robot), else the first of "collision", "no_path", "deadlock", "timeout"
    /// that occurred.
    pub status: String,
    /// Robots that reached their goals.
    pub reached: usize,
    /// Robots that collided.
    pub collisions: usize,
    /// Robots that timed out.
    pub timeouts: usize,
    /// Robots without a global path.
    pub no_path: usize,
    /// Robots stuck at the time limit (status `deadlock`).
    pub deadlocks: usize,
    /// `reached / robots`.
    pub robot_success_rate: f64,
    /// Mean over the robots that reached of (driven − global) / global.
    pub growth_rate: f64,
    /// Mean over the robots that reached of the mean distance of their logged positions to their
    /// global path, m.
    pub mean_deviation_m: f64,
    /// Largest distance of a robot that reached from its global path, m.
    pub max_deviation_m: f64,
    /// The last arrival, s, when every robot reached (NaN otherwise).
    pub makespan_s: f64,
    /// Holds (secondary departures) summed over the robots.
    pub yields: u32,
    /// Holding time summed over the robots, s.
    pub wait_time_s: f64,
}

fn stack(label: &str) -> Result<(&'static str, &'static str, PlannerKind, bool)> {
    let &(l, g, k, c) = find_stack(&FIG6_STACKS, label, |s| s.0)?;
    Ok((l, g, PlannerKind::parse(k).expect("DWA, IDWA or IDWA+"), c))
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Runs one trial: `stack` (a label of [`FIG6_STACKS`]) with `robots` robots (4 or 8) from
/// `seed`; with `trace`, also returns the JSON lines.
///
/// ```ignore
/// use scenes::fig6::fig6_trial;
/// let (rec, trace) = fig6_trial("MANOA-IDWA", 4, 3, true).unwrap();
/// assert_eq!(
///     (rec.robots, rec.reached + rec.collisions + rec.timeouts + rec.no_path + rec.deadlocks),
///     (4, 4)
/// );
/// assert!(trace.unwrap().len() > 2);
/// assert!(fig6_trial("MANOA-IDWA", 5, 3, false).is_err());
/// ```
pub fn fig6_trial(
    stack_label: &str,
    robots: usize,
    seed: u64,
    trace: bool,
) -> Result<(Fig6Record, Option<Vec<String>>)> {
    fig6_trial_with(
        stack_label,
        robots,
        seed,
        trace,
        &CoordinationParams::default(),
    )
}

/// [`fig6_trial`] with these coordination parameters (used by the coordinated stack only).
pub fn fig6_trial_with(
    stack_label: &str,
    robots: usize,
    seed: u64,
    trace: bool,
    coordination_params: &CoordinationParams,
) -> Result<(Fig6Record, Option<Vec<String>>)> {
    coordination_params.validate()?;
    let (label, global, kind, coordinated) = stack(stack_label)?;
    if robots != 4 && robots != 8 {
        return Err(Error::param("robots", robots, "must be 4 or 8"));
    }
    let map = fig6_map()?;
    let sim = SimParams::default();
    let mut sim_robots = Vec::with_capacity(robots);
    let mut globals: Vec<Option<(Vec<[f64; 2]>, f64)>> = Vec::with_capacity(robots);
    let mut keep = Vec::new();
    for (i, &(start, goal)) in FIG6_ROBOTS[..robots].iter().enumerate() {
        keep.push(start);
        keep.push(goal);
        let route = plan_route(
            &map,
            start,
            goal,
            global,
            &PlannerOptions::default(),
            TABLE4_GLOBAL_CLEARANCE_M,
            derive_seed(seed, &["fig6", "global", &i.to_string()]),
        )?;
        let (guide, status) = match route.guide(sim.switch_tolerance_m) {
            Some(g) => (g, RunStatus::Running),
            _ => (
                GuidePath::straight(start, goal, sim.switch_tolerance_m),
                RunStatus::NoPath,
            ),
        };
        globals.push((status == RunStatus::Running).then(|| (route.nodes.clone(), route.length_m)));
        let planner = LocalPlanner::new(kind, RobotLimits::default(), &PlannerParams::default())?;
        sim_robots.push(SimRobot {
            status,
            ..SimRobot::on_guide(guide, planner)
        });
    }
    let spec = Table3Scene::default().obstacles(FIG6_OBSTACLES);
    let mut rng = rng_from_seed(derive_seed(seed, &["fig6", "obstacles"]));
    let obstacles = spawn_obstacles(&map, &spec, &keep, &mut rng)?;
    let coordination = coordinated.then(|| {
        let lengths: Vec<f64> = globals
            .iter()
            .map(|g| g.as_ref().map_or(f64::INFINITY, |x| x.1))
            .collect();
        Coordination::new(*coordination_params, &lengths)
    });
    let mut world = World::new(map, sim_robots, obstacles, sim);
    world.coordination = coordination;
    let info = TraceInfo {
        planner: label.to_string(),
        seed: Some(seed),
    };
    let (out, tr) = run_episode(&mut world, Some(&info));
    let tr: Trace = tr.expect("a trace was asked for");
    let count = |s: RunStatus| out.robots.iter().filter(|r| r.status == s).count();
    let (reached, collisions, timeouts, no_path, deadlocks) = (
        count(RunStatus::Reached),
        count(RunStatus::Collision),
        count(RunStatus::Timeout),
        count(RunStatus::NoPath),
        count(RunStatus::Deadlock),
    );
    let mut growth = Vec::new();
    let mut dev_mean = Vec::new();
    let mut dev_max = 0.0f64;
    for (i, r) in out.robots.iter().enumerate() {
        let Some((nodes, len)) = &globals[i] else {
            continue;
        };
        if r.status != RunStatus::Reached {
            continue;
        }
        growth.push((r.path_length_m - len) / len);
        let d: Vec<f64> = tr
            .steps
            .iter()
            .filter(|s| s.active.as_ref().is_none_or(|a| a[i]))
            .map(|s| dist_to_polyline([s.robots[i][0], s.robots[i][1]], nodes))
            .collect();
        dev_max = d.iter().fold(dev_max, |m, &x| m.max(x));
        dev_mean.push(mean(&d));
    }
    let status = if reached == robots {
        "reached"
    } else if collisions > 0 {
        "collision"
    } else if no_path > 0 {
        "no_path"
    } else if deadlocks > 0 {
        "deadlock"
    } else {
        "timeout"
    };
    let rec = Fig6Record {
        stack: label.to_string(),
        robots,
        trial: 0,
        seed,
        status: status.to_string(),
        reached,
        collisions,
        timeouts,
        no_path,
        deadlocks,
        robot_success_rate: reached as f64 / robots as f64,
        growth_rate: mean(&growth),
        mean_deviation_m: mean(&dev_mean),
        max_deviation_m: if dev_mean.is_empty() {
            f64::NAN
        } else {
            dev_max
        },
        makespan_s: if reached == robots {
            out.robots
                .iter()
                .map(|r| r.moving_time_s)
                .fold(0.0, f64::max)
        } else {
            f64::NAN
        },
        yields: out.robots.iter().map(|r| r.yields).sum(),
        wait_time_s: out.robots.iter().map(|r| r.wait_time_s).sum(),
    };
    Ok((rec, trace.then(|| tr.to_lines())))
}
