//! Experiment 3 (paper Table 4, Figure 5): the fusion stacks among moving obstacles.
//!
//! A stack is a global planner whose key nodes guide a local planner ([`manoa_core::sim::fusion`]): the
//! paper's MANOA-IDWA against NOA-DWA, HHO-DWA, WOABAT-DWA, FHO-DWA and SO-DWA (each optimizer's
//! own path followed by plain DWA), then ours, MANOA+-IDWA+, with the controls MANOA-IDWA+ and
//! MANOA+-IDWA (which separate our global and local additions), Theta*-IDWA+ (a near-optimal
//! any-angle path), NOA-IDWA and MANOA-DWA (which separate the global planner's share from the
//! local one's among the paper's methods). See [`TABLE4_STACKS`].
//!
//! The scene (chosen; the paper gives no dimensions): a 22 m × 22 m map of 11 × 11 cells of 2 m
//! with seeded blocks (at most 2 × 2 cells, [`TABLE4_MAP_COVERAGE`] of the cells, generator seed
//! [`TABLE4_MAP_SEED`]; the same map in every trial, as the paper's Figure 5 shows one map), the
//! cells around the starts and goals kept free, and two start/goal settings — `near`, (1, 1) to
//! (15, 15), and `far`, (1, 1) to (21, 21) ("a greater distance between them"). Cells of 2 m
//! make every passage at least 2 m wide: on 1 m cells a 0.3 m robot that keeps the paper's
//! 0.2 m safety distance fits a one-cell corridor with nothing to spare, and the local planners
//! stall there (a survey: IDWA 20–50 % success, mostly timeouts).
//! The moving obstacles are Experiment 2's (discs of [`super::table3::TABLE3_OBSTACLE_RADIUS_M`] at
//! [`super::table3::TABLE3_OBSTACLE_SPEED_MPS`], reflecting off the border and the blocks), spawned from the trial
//! seed, so every stack of a trial meets the same obstacles. Global paths keep
//! [`TABLE4_GLOBAL_CLEARANCE_M`] from the blocks; the global planner's seed is derived from the
//! trial seed. The robot starts at rest, heading along its guide's first segment.

use super::table3::Table3Scene;
use manoa_core::global::PlannerOptions;
use manoa_core::grid::GridMap;
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use manoa_core::local::{LocalPlanner, PlannerKind, PlannerParams, RobotLimits};
use manoa_core::sim::episode::{TraceInfo, run_episode};
use manoa_core::sim::fusion::{GlobalRoute, plan_route};
use manoa_core::sim::obstacles::spawn_obstacles;
use manoa_core::sim::world::{SimParams, SimRobot, World};
use manoa_core::{Error, Result, derive_seed, rng_from_seed};
use serde::Serialize;

/// Map side, cells.
pub const TABLE4_MAP_SIDE: usize = 11;
/// Cell side, m.
pub const TABLE4_RESOLUTION_M: f64 = 2.0;
/// Fraction of blocked cells (chosen).
pub const TABLE4_MAP_COVERAGE: f64 = 0.3;
/// Largest block side, cells.
pub const TABLE4_MAP_MAX_BLOCK: usize = 2;
/// Seed of the map generator (chosen; one map for the whole experiment).
pub const TABLE4_MAP_SEED: u64 = 4;
/// Clearance the global paths keep from the blocks, m: the robot's radius (0.3 m) plus its
/// safety distance (0.2 m).
pub const TABLE4_GLOBAL_CLEARANCE_M: f64 = 0.5;

/// The stacks: (label, global planner, local planner). The first six are the paper's methods
/// as it describes them; then ours (MANOA+-IDWA+, the fusion's default), the controls that
/// separate our global and local additions (MANOA-IDWA+, MANOA+-IDWA), a near-optimal global
/// path under IDWA+ (Theta*-IDWA+), and the paper-method controls NOA-IDWA and MANOA-DWA.
pub const TABLE4_STACKS: [(&str, &str, &str); 12] = [
    ("MANOA-IDWA", "manoa", "IDWA"),
    ("NOA-DWA", "noa", "DWA"),
    ("HHO-DWA", "hho", "DWA"),
    ("WOABAT-DWA", "woabat", "DWA"),
    ("FHO-DWA", "fho", "DWA"),
    ("SO-DWA", "so", "DWA"),
    ("MANOA+-IDWA+", "manoa-plus", "IDWA+"),
    ("MANOA-IDWA+", "manoa", "IDWA+"),
    ("MANOA+-IDWA", "manoa-plus", "IDWA"),
    ("Theta*-IDWA+", "theta", "IDWA+"),
    ("NOA-IDWA", "noa", "IDWA"),
    ("MANOA-DWA", "manoa", "DWA"),
];

/// A start/goal setting of the scene.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Table4Setting {
    /// (1, 1) → (15, 15), 19.8 m apart.
    Near,
    /// (1, 1) → (21, 21), 28.3 m apart.
    Far,
}

impl Table4Setting {
    /// Parses "near" or "far".
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "near" => Ok(Table4Setting::Near),
            "far" => Ok(Table4Setting::Far),
            other => Err(Error::param(
                "setting",
                other,
                "must be \"near\" or \"far\"",
            )),
        }
    }

    /// "near" or "far".
    pub fn as_str(self) -> &'static str {
        match self {
            Table4Setting::Near => "near",
            Table4Setting::Far => "far",
        }
    }

    /// Start and goal, m.
    pub fn endpoints(self) -> ([f64; 2], [f64; 2]) {
        match self {
            Table4Setting::Near => ([1.0, 1.0], [15.0, 15.0]),
            Table4Setting::Far => ([1.0, 1.0], [21.0, 21.0]),
        }
    }
}

/// The experiment's static map (the same for every trial).
pub fn table4_map() -> Result<GridMap> {
    let mut keep = Vec::new();
    for c in [(0usize, 0usize), (7, 7), (10, 10)] {
        for dj in 0..3 {
            for di in 0..3 {
                let (i, j) = (c.0 + di, c.1 + dj);
                if i >= 1 && j >= 1 && i <= TABLE4_MAP_SIDE && j <= TABLE4_MAP_SIDE {
                    keep.push((i - 1, j - 1));
                }
            }
        }
    }
    scene_map(keep, TABLE4_MAP_SEED)
}

/// A map of the fusion scenes' kind (side, cell size, coverage, block size of Experiment 3) from
/// `seed`, with the cells `keep` free (also used by Experiment 4).
pub fn scene_map(keep: Vec<(usize, usize)>, seed: u64) -> Result<GridMap> {
    random_map(&RandomMapSpec {
        width: TABLE4_MAP_SIDE,
        height: TABLE4_MAP_SIDE,
        coverage: TABLE4_MAP_COVERAGE,
        style: ObstacleStyle::Blocks {
            max_side: TABLE4_MAP_MAX_BLOCK,
        },
        keep_free: keep,
        resolution_m: TABLE4_RESOLUTION_M,
        seed,
    })
}

/// One row of Table 4's runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table4Record {
    /// The stack's label, e.g. "MANOA-IDWA".
    pub stack: String,
    /// Number of moving obstacles.
    pub obstacles: usize,
    /// "near" or "far".
    pub setting: String,
    /// Trial index (0 unless set by the caller).
    pub trial: usize,
    /// The trial seed.
    pub seed: u64,
    /// "reached", "collision", "timeout", or "no_path" (the global planner found none).
    pub status: String,
    /// Length of the global path, m (NaN without one).
    pub global_length_m: f64,
    /// Driven path length, m.
    pub path_length_m: f64,
    /// Path length growth rate against the global path, `(driven − global) / global`.
    pub growth_rate: f64,
    /// Moving time, s.
    pub moving_time_s: f64,
    /// Smoothness of the driven path, rad/m.
    pub smoothness: f64,
    /// Minimum clearance, m.
    pub min_clearance_m: f64,
    /// The global planner's wall time, ms.
    pub global_ms: f64,
}

fn stack(label: &str) -> Result<(&'static str, &'static str, PlannerKind)> {
    let &(l, g, k) = find_stack(&TABLE4_STACKS, label, |s| s.0)?;
    Ok((
        l,
        g,
        PlannerKind::parse(k).expect("the stack table names DWA, IDWA or IDWA+"),
    ))
}

/// The entry of `stacks` labelled `label` (`label_of` reads an entry's label); an unknown label
/// is an error naming `stack` and listing the known ones. Shared by Experiments 3 and 4.
pub fn find_stack<'a, T>(
    stacks: &'a [T],
    label: &str,
    label_of: impl Fn(&T) -> &'static str,
) -> Result<&'a T> {
    stacks.iter().find(|s| label_of(s) == label).ok_or_else(|| {
        let names: Vec<&str> = stacks.iter().map(&label_of).collect();
        Error::param(
            "stack",
            label,
            format!("must be one of {}", names.join(", ")),
        )
    })
}

/// The global route of a trial for `stack`'s global planner (deterministic in `seed`).
pub fn table4_route(stack_label: &str, setting: Table4Setting, seed: u64) -> Result<GlobalRoute> {
    let (_, global, _) = stack(stack_label)?;
    let (start, goal) = setting.endpoints();
    plan_route(
        &table4_map()?,
        start,
        goal,
        global,
        &PlannerOptions::default(),
        TABLE4_GLOBAL_CLEARANCE_M,
        derive_seed(seed, &["table4", "global"]),
    )
}

/// Runs one trial: `stack` (a label of [`TABLE4_STACKS`]) with `obstacles` moving obstacles in
/// `setting` ("near" or "far") from `seed`; with `trace`, also returns the JSON lines. A global
/// planner that finds no path gives a record with status "no_path" (and no trace).
///
/// ```ignore
/// use scenes::table4::table4_trial;
/// let (rec, trace) = table4_trial("Theta*-IDWA+", 5, "near", 42, true).unwrap();
/// assert_eq!((rec.stack.as_str(), rec.setting.as_str()), ("Theta*-IDWA+", "near"));
/// assert!(rec.global_length_m > 19.0 && trace.unwrap().len() > 2);
/// assert!(table4_trial("A*-DWA", 5, "near", 42, false).is_err());
/// ```
pub fn table4_trial(
    stack_label: &str,
    obstacles: usize,
    setting: &str,
    seed: u64,
    trace: bool,
) -> Result<(Table4Record, Option<Vec<String>>)> {
    let (label, _, kind) = stack(stack_label)?;
    let setting = Table4Setting::parse(setting)?;
    let map = table4_map()?;
    let route = table4_route(label, setting, seed)?;
    let mut rec = Table4Record {
        stack: label.to_string(),
        obstacles,
        setting: setting.as_str().to_string(),
        trial: 0,
        seed,
        status: "no_path".to_string(),
        global_length_m: route.length_m,
        path_length_m: f64::NAN,
        growth_rate: f64::NAN,
        moving_time_s: f64::NAN,
        smoothness: f64::NAN,
        min_clearance_m: f64::NAN,
        global_ms: route.wall_time_s * 1e3,
    };
    let sim = SimParams::default();
    let guide = match route.guide(sim.switch_tolerance_m) {
        Some(g) => g,
        _ => return Ok((rec, None)),
    };
    let (start, goal) = setting.endpoints();
    let spec = Table3Scene::default().obstacles(obstacles);
    let mut rng = rng_from_seed(derive_seed(seed, &["table4", "obstacles"]));
    let obs = spawn_obstacles(&map, &spec, &[start, goal], &mut rng)?;
    let planner = LocalPlanner::new(kind, RobotLimits::default(), &PlannerParams::default())?;
    let mut world = World::new(map, vec![SimRobot::on_guide(guide, planner)], obs, sim);
    let info = TraceInfo {
        planner: label.to_string(),
        seed: Some(seed),
    };
    let (out, tr) = run_episode(&mut world, trace.then_some(&info));
    let r = &out.robots[0];
    rec.status = r.status.as_str().to_string();
    rec.path_length_m = r.path_length_m;
    rec.growth_rate = (r.path_length_m - route.length_m) / route.length_m;
    rec.moving_time_s = r.moving_time_s;
    rec.smoothness = r.smoothness;
    rec.min_clearance_m = r.min_clearance_m;
    Ok((rec, tr.map(|t| t.to_lines())))
}
