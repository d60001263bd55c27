//! Experiment 2 (paper Table 3, Figure 4): DWA versus IDWA among moving obstacles.
//!
//! The scene (chosen; the paper gives no dimensions): an open 22 m × 22 m map at 1 m per
//! cell (Figure 4 looks like an open grid), one robot from `(1.5, 1.5)` heading `π/4` to the
//! opposite corner `(20.5, 20.5)` (26.9 m apart, close to IDWA's mean path, 26.1 m), the
//! default [`RobotLimits`] and [`SimParams`], and `n` moving obstacles spawned from the trial
//! seed — the same seed gives the same obstacles for both planners. The obstacle radius and
//! speed range are [`TABLE3_OBSTACLE_RADIUS_M`] and [`TABLE3_OBSTACLE_SPEED_MPS`], calibrated
//! by `examples/table3_calibrate.rs` (see `docs/paper-notes.md`).

use manoa_core::grid::GridMap;
use manoa_core::local::{
    GuidePath, LocalPlanner, PlannerKind, PlannerParams, Predict, RobotLimits, RobotState,
};
use manoa_core::sim::episode::{TraceInfo, run_episode};
use manoa_core::sim::obstacles::{SpawnSpec, spawn_obstacles};
use manoa_core::sim::world::{RunStatus, SimParams, SimRobot, World};
use manoa_core::{Error, Result, derive_seed, rng_from_seed};
use serde::Serialize;

/// Map side, cells (1 m each).
pub const TABLE3_MAP_SIDE: usize = 22;
/// Start pose `[x, y, θ]`.
pub const TABLE3_START: [f64; 3] = [1.5, 1.5, std::f64::consts::FRAC_PI_4];
/// Goal `[x, y]`.
pub const TABLE3_GOAL: [f64; 2] = [20.5, 20.5];
/// Moving-obstacle radius, m (calibrated).
pub const TABLE3_OBSTACLE_RADIUS_M: f64 = 0.35;
/// Moving-obstacle speed range, m/s (calibrated).
pub const TABLE3_OBSTACLE_SPEED_MPS: [f64; 2] = [0.2, 0.5];
/// Minimum spawn distance from the start and the goal, m.
pub const TABLE3_MIN_SPAWN_DISTANCE_M: f64 = 3.0;

/// The scene's tunable obstacle parameters (defaults: the calibrated constants).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Table3Scene {
    /// Moving-obstacle radius, m.
    pub obstacle_radius_m: f64,
    /// Moving-obstacle speed range, m/s.
    pub obstacle_speed_mps: [f64; 2],
}

impl Default for Table3Scene {
    fn default() -> Self {
        Table3Scene {
            obstacle_radius_m: TABLE3_OBSTACLE_RADIUS_M,
            obstacle_speed_mps: TABLE3_OBSTACLE_SPEED_MPS,
        }
    }
}

impl Table3Scene {
    /// `count` moving obstacles of this scene, spawned [`TABLE3_MIN_SPAWN_DISTANCE_M`] from the
    /// starts and goals (Experiments 3 and 4 use the default scene's).
    pub fn obstacles(&self, count: usize) -> SpawnSpec {
        SpawnSpec {
            count,
            radius_m: self.obstacle_radius_m,
            speed_mps: self.obstacle_speed_mps,
            min_spawn_distance_m: TABLE3_MIN_SPAWN_DISTANCE_M,
        }
    }
}

/// One row of Table 3's runs.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table3Record {
    /// The row's label ([`TABLE3_PLANNERS`]).
    pub planner: String,
    /// Number of moving obstacles.
    pub obstacles: usize,
    /// Trial index (0 unless set by the caller).
    pub trial: usize,
    /// The trial seed.
    pub seed: u64,
    /// "reached", "collision" or "timeout".
    pub status: String,
    /// Driven path length, m.
    pub path_length_m: f64,
    /// Moving time, s.
    pub moving_time_s: f64,
    /// Smoothness, rad/m.
    pub smoothness: f64,
    /// Minimum clearance, m.
    pub min_clearance_m: f64,
}

/// Seed of training trial `k` (used to choose the IDWA weights).
pub fn table3_training_seed(k: u64) -> u64 {
    derive_seed(1000 + k, &["table3", "train"])
}

/// Seed of test trial `k` (used to report).
pub fn table3_test_seed(k: u64) -> u64 {
    derive_seed(k, &["table3", "test"])
}

/// Table 3's rows: the paper's two planners, the controls between them and ours, and the
/// ablation of IDWA+'s parts and of IDWA's span floor (see [`table3_variant`]).
pub const TABLE3_PLANNERS: [&str; 9] = [
    "DWA",
    "DWA+pred",
    "IDWA",
    "IDWA+",
    "IDWA+reflect",
    "IDWA+-tiers",
    "IDWA+-extension",
    "IDWA+-escape",
    "IDWA-floor",
];

/// The planner and parameters of a Table 3 row:
///
/// | label | planner | what it adds or removes |
/// |---|---|---|
/// | `DWA` | dwa | the paper's DWA: obstacles where they are now |
/// | `DWA+pred` | dwa | DWA with constant-velocity prediction (the control for IDWA's terms) |
/// | `IDWA` | idwa | the paper's IDWA (constant-velocity prediction, no gate) |
/// | `IDWA+` | idwa-plus | ours: IDWA + the clearance gate, constant-velocity prediction |
/// | `IDWA+reflect` | idwa-plus | IDWA+ predicting reflections off the map (an oracle) |
/// | `IDWA+-tiers` | idwa-plus | IDWA+ without the time-to-contact tiers |
/// | `IDWA+-extension` | idwa-plus | IDWA+ without the 2 s extension |
/// | `IDWA+-escape` | idwa-plus | IDWA+ without the escape (ramped speed targets when threatened) |
/// | `IDWA-floor` | idwa | IDWA with plain min–max normalization (no span floor) |
///
/// The plain names `dwa`, `idwa`, `idwa-plus` (any case) are accepted too.
pub fn table3_variant(label: &str) -> Result<(PlannerKind, PlannerParams)> {
    let mut p = PlannerParams::default();
    let kind = match label {
        "DWA+pred" => {
            p.predict = Some(Predict::ConstantVelocity);
            PlannerKind::Dwa
        }
        "IDWA+reflect" => {
            p.predict = Some(Predict::Reflect);
            PlannerKind::IdwaPlus
        }
        "IDWA+-tiers" => {
            p.gate.tiered = Some(false);
            PlannerKind::IdwaPlus
        }
        "IDWA+-extension" => {
            p.gate.extension_s = Some(0.0);
            PlannerKind::IdwaPlus
        }
        "IDWA+-escape" => {
            p.gate.escape = Some(false);
            PlannerKind::IdwaPlus
        }
        "IDWA-floor" => {
            p.gate.span_floor = Some(0.0);
            PlannerKind::Idwa
        }
        other => PlannerKind::parse(other).ok_or_else(|| {
            Error::param(
                "planner",
                other,
                format!("must be one of {}", TABLE3_PLANNERS.join(", ")),
            )
        })?,
    };
    Ok((kind, p))
}

/// Runs one trial of row `label` of [`TABLE3_PLANNERS`] (see [`table3_variant`]); the record
/// and the trace carry the label.
///
/// ```ignore
/// use scenes::table3::table3_trial;
/// let (rec, trace) = table3_trial("IDWA+", 5, 42, true).unwrap();
/// assert_eq!(rec.planner, "IDWA+");
/// assert!(trace.unwrap().len() > 2);
/// ```
pub fn table3_trial(
    label: &str,
    obstacles: usize,
    seed: u64,
    trace: bool,
) -> Result<(Table3Record, Option<Vec<String>>)> {
    let (kind, params) = table3_variant(label)?;
    let label = if PlannerKind::parse(label).is_some() {
        kind.label()
    } else {
        label
    };
    run_trial(
        kind,
        label,
        &params,
        &Table3Scene::default(),
        obstacles,
        seed,
        trace,
    )
}

/// The world of one Table 3 trial (before its first step), for callers that step it
/// themselves (diagnostics); [`table3_trial_with`] runs it.
pub fn table3_world(
    planner: &str,
    params: &PlannerParams,
    scene: &Table3Scene,
    obstacles: usize,
    seed: u64,
) -> Result<World> {
    let kind = PlannerKind::parse(planner).ok_or_else(|| {
        Error::param("planner", planner, "must be \"DWA\", \"IDWA\" or \"IDWA+\"")
    })?;
    let map = GridMap::new(TABLE3_MAP_SIDE, TABLE3_MAP_SIDE, 1.0)?;
    let sim = SimParams::default();
    let limits = RobotLimits::default();
    let start = [TABLE3_START[0], TABLE3_START[1]];
    let spec = scene.obstacles(obstacles);
    let obs = spawn_obstacles(&map, &spec, &[start, TABLE3_GOAL], &mut rng_from_seed(seed))?;
    let robot = SimRobot {
        state: RobotState::at_rest(TABLE3_START[0], TABLE3_START[1], TABLE3_START[2]),
        guide: GuidePath::straight(start, TABLE3_GOAL, sim.switch_tolerance_m),
        planner: LocalPlanner::new(kind, limits, params)?,
        status: RunStatus::Running,
        global_length_m: None,
    };
    Ok(World::new(map, vec![robot], obs, sim))
}

/// Runs one trial of the Table 3 scene with `planner` ("DWA", "IDWA" or "IDWA+", any case)
/// and `params` in `scene`; with `trace`, also returns the JSON lines.
pub fn table3_trial_with(
    planner: &str,
    params: &PlannerParams,
    scene: &Table3Scene,
    obstacles: usize,
    seed: u64,
    trace: bool,
) -> Result<(Table3Record, Option<Vec<String>>)> {
    let kind = PlannerKind::parse(planner).ok_or_else(|| {
        Error::param("planner", planner, "must be \"DWA\", \"IDWA\" or \"IDWA+\"")
    })?;
    run_trial(kind, kind.label(), params, scene, obstacles, seed, trace)
}

fn run_trial(
    kind: PlannerKind,
    label: &str,
    params: &PlannerParams,
    scene: &Table3Scene,
    obstacles: usize,
    seed: u64,
    trace: bool,
) -> Result<(Table3Record, Option<Vec<String>>)> {
    let mut world = table3_world(kind.name(), params, scene, obstacles, seed)?;
    let info = TraceInfo {
        planner: label.to_string(),
        seed: Some(seed),
    };
    let (out, tr) = run_episode(&mut world, trace.then_some(&info));
    let r = &out.robots[0];
    Ok((
        Table3Record {
            planner: label.to_string(),
            obstacles,
            trial: 0,
            seed,
            status: r.status.as_str().to_string(),
            path_length_m: r.path_length_m,
            moving_time_s: r.moving_time_s,
            smoothness: r.smoothness,
            min_clearance_m: r.min_clearance_m,
        },
        tr.map(|t| t.to_lines()),
    ))
}
