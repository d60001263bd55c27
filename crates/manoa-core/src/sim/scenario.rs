//! Scenario files (JSON; the Python layer converts YAML to JSON): serde types with unknown
//! keys rejected, `validate()` with errors naming the key path, and the construction of a
//! [`World`] from a scenario and an already-built [`GridMap`].

use super::coordination::{Coordination, CoordinationMode, CoordinationParams};
use super::fusion::plan_route;
use super::obstacles::{SpawnSpec, spawn_obstacles};
use super::world::{RunStatus, SimParams, SimRobot, World};
use crate::global::{OptionValue, PlannerOptions, planner_with_options};
use crate::grid::GridMap;
use crate::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use crate::local::{
    GateParams, GuidePath, LocalPlanner, Normalization, ParamValue, PlannerKind, PlannerParams,
    Predict, RobotLimits, RobotState, WindowParams,
};
use crate::{Error, Result, derive_seed, limits, rng_from_seed};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// A generated map: `width × height` cells at `coverage`, from `seed`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeneratedMap {
    /// Width in cells.
    pub width: usize,
    /// Height in cells.
    pub height: usize,
    /// Obstacle coverage in `[0, 1)`.
    pub coverage: f64,
    /// Seed of the generator.
    pub seed: u64,
    /// Metres per cell (default 1).
    #[serde(default = "one")]
    pub resolution_m: f64,
    /// Largest side of a random block, cells: sides are drawn uniformly in
    /// `1..=max_block_cells` (default 3; Experiments 3–4 use 2 cells of 2 m, see
    /// `sim::table4`).
    #[serde(default = "three")]
    pub max_block_cells: usize,
    /// Keep-free areas besides the robots' start and goal discs: rectangles
    /// `[x_min, y_min, x_max, y_max]`, m, in the map frame; every cell that overlaps one
    /// (boundary included) stays free (default none).
    #[serde(default)]
    pub keep_free: Vec<[f64; 4]>,
}

fn one() -> f64 {
    1.0
}

fn three() -> usize {
    3
}

/// Most keep-free rectangles of a generated map (each is a few cells to mark; the cap bounds
/// a hostile file's work).
pub const MAX_KEEP_FREE_AREAS: usize = 10_000;

/// The `map` key: a file path, or a generated-map spec.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum MapSpec {
    /// A map file (loaded by the caller).
    File(String),
    /// A generated map (built by the caller).
    Generated(GeneratedMap),
}

/// One robot: start pose, goal, optional guide polyline and limits (missing limits take
/// [`RobotLimits::default`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Start `[x, y, θ]` (m, m, rad), or `[x, y]`: heading along the first segment of the
    /// robot's guide (its global path, or the straight line to the goal).
    pub start: Vec<f64>,
    /// Goal `[x, y]`, m.
    pub goal: [f64; 2],
    /// Guide polyline (default: the straight line start → goal).
    #[serde(default)]
    pub guide: Option<Vec<[f64; 2]>>,
    /// Seed of this robot's global planner (default: `derive_seed(global_planner.seed,
    /// ["robot", INDEX])`).
    #[serde(default)]
    pub global_seed: Option<u64>,
    /// m/s.
    #[serde(default)]
    pub max_speed_mps: Option<f64>,
    /// m/s (≤ 0; below 0 the robot may reverse; default 0, the paper's configuration).
    #[serde(default)]
    pub min_speed_mps: Option<f64>,
    /// rad/s.
    #[serde(default)]
    pub max_yaw_rate_rps: Option<f64>,
    /// m/s².
    #[serde(default)]
    pub max_accel_mps2: Option<f64>,
    /// rad/s².
    #[serde(default)]
    pub max_yaw_accel_rps2: Option<f64>,
    /// m.
    #[serde(default)]
    pub radius_m: Option<f64>,
    /// m (the paper's r_obstacle, 0.2).
    #[serde(default)]
    pub safety_distance_m: Option<f64>,
}

impl RobotSpec {
    /// The robot's limits (defaults for missing keys).
    pub fn limits(&self) -> RobotLimits {
        let d = RobotLimits::default();
        RobotLimits {
            max_speed_mps: self.max_speed_mps.unwrap_or(d.max_speed_mps),
            min_speed_mps: self.min_speed_mps.unwrap_or(d.min_speed_mps),
            max_yaw_rate_rps: self.max_yaw_rate_rps.unwrap_or(d.max_yaw_rate_rps),
            max_accel_mps2: self.max_accel_mps2.unwrap_or(d.max_accel_mps2),
            max_yaw_accel_rps2: self.max_yaw_accel_rps2.unwrap_or(d.max_yaw_accel_rps2),
            radius_m: self.radius_m.unwrap_or(d.radius_m),
            safety_distance_m: self.safety_distance_m.unwrap_or(d.safety_distance_m),
        }
    }
}

/// Obstacle speed: one value or a `[lo, hi]` range (uniform), m/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum SpeedSpec {
    /// One speed.
    Fixed(f64),
    /// A uniform range.
    Range([f64; 2]),
}

impl SpeedSpec {
    /// `[lo, hi]`.
    pub fn range(self) -> [f64; 2] {
        match self {
            SpeedSpec::Fixed(v) => [v, v],
            SpeedSpec::Range(r) => r,
        }
    }
}

/// The moving obstacles (the whole block may be left out: no moving obstacles; every key but
/// `count` has a default, so `{count: 0}` is enough).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    /// Number of obstacles.
    pub count: usize,
    /// Disc radius, m (default 0.3, the paper's Experiment 2).
    #[serde(default = "default_obstacle_radius_m")]
    pub radius_m: f64,
    /// Speed, m/s (a number or `[lo, hi]`; default 0.3).
    #[serde(default = "default_obstacle_speed")]
    pub speed_mps: SpeedSpec,
    /// Seed of their placement, headings and speeds (default 0).
    #[serde(default)]
    pub seed: u64,
    /// Minimum distance of a spawn from every start and goal, m (default 2).
    #[serde(default = "two")]
    pub min_spawn_distance_m: f64,
    /// At most one obstacle per this much free space, m² (default: no cap): the world gets
    /// `min(count, ⌊free area / this⌋)` obstacles, the free area being the map's free cells
    /// ([`ObstacleSpec::capped_count`]). One count for maps of every size, e.g. the `fleet`
    /// suite's "20, or one per 4 m² where the free space is small".
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_area_per_obstacle_m2: Option<f64>,
}

impl ObstacleSpec {
    /// The number of obstacles on `map`: `count`, capped by
    /// [`ObstacleSpec::free_area_per_obstacle_m2`].
    pub fn capped_count(&self, map: &GridMap) -> usize {
        match self.free_area_per_obstacle_m2 {
            Some(a) if a > 0.0 => {
                let free = map.width() * map.height() - map.blocked_count();
                let area_m2 = free as f64 * map.resolution_m() * map.resolution_m();
                self.count.min((area_m2 / a).floor() as usize)
            }
            _ => self.count,
        }
    }
}

fn two() -> f64 {
    2.0
}

fn default_obstacle_radius_m() -> f64 {
    0.3
}

fn default_obstacle_speed() -> SpeedSpec {
    SpeedSpec::Fixed(0.3)
}

impl Default for ObstacleSpec {
    /// No moving obstacles.
    fn default() -> ObstacleSpec {
        ObstacleSpec {
            count: 0,
            radius_m: default_obstacle_radius_m(),
            speed_mps: default_obstacle_speed(),
            seed: 0,
            min_spawn_distance_m: two(),
            free_area_per_obstacle_m2: None,
        }
    }
}

/// The `planner` block: the name and the parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerSpec {
    /// "dwa", "idwa" (the paper's) or "idwa-plus" (ours).
    pub name: String,
    /// Weights by critic name.
    #[serde(default)]
    pub weights: BTreeMap<String, f64>,
    /// Window sampling and prediction (its `dt_s` must equal `sim.dt_s`).
    #[serde(default)]
    pub window: WindowParams,
    /// Cap of the clearance term, m.
    #[serde(default)]
    pub clearance_cap_m: Option<f64>,
    /// Predict moving obstacles (default: false for DWA, true for IDWA and IDWA+).
    #[serde(default)]
    pub predict_obstacles: Option<bool>,
    /// How moving obstacles are predicted: `snapshot`, `constant_velocity` or `reflect` (an
    /// oracle: the simulator's own reflections).
    #[serde(default)]
    pub predict: Option<Predict>,
    /// Column normalization.
    #[serde(default)]
    pub normalization: Normalization,
    /// β1 of Eq. 35.
    #[serde(default)]
    pub beta_distance: Option<f64>,
    /// β2 of Eq. 35.
    #[serde(default)]
    pub beta_angle: Option<f64>,
    /// Overrides of the clearance gate: `tiered`, `tier_tolerance_s`, `extension_s`, `reflect`.
    #[serde(default)]
    pub gate: GateParams,
    /// Critics by name, `{NAME: {weight: W, PARAM: V, ...}}` ([`PlannerParams::critics`]).
    #[serde(default)]
    pub critics: BTreeMap<String, BTreeMap<String, ParamValue>>,
}

impl PlannerSpec {
    /// The planner parameters.
    pub fn params(&self) -> PlannerParams {
        PlannerParams {
            weights: self.weights.clone(),
            window: self.window,
            clearance_cap_m: self.clearance_cap_m,
            predict_obstacles: self.predict_obstacles,
            predict: self.predict,
            normalization: self.normalization,
            beta_distance: self.beta_distance,
            beta_angle: self.beta_angle,
            gate: self.gate,
            critics: self.critics.clone(),
        }
    }
}

/// A planner option value in a scenario: a number or a switch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum OptionSpec {
    /// A switch.
    Bool(bool),
    /// A number.
    Number(f64),
}

/// The `global_planner` block: the fusion of a global planner with the local one (paper
/// Figure 2). Every robot without its own `guide` follows the key nodes of this planner's path
/// from its start to its goal; a robot whose goal it cannot reach gets the status `no_path`
/// and stays at its start.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GlobalPlannerSpec {
    /// A registry name: "manoa", "noa", "hho", "woabat", "fho", "so", "astar", "theta",
    /// "shortcut", "optimal".
    pub name: String,
    /// Seed of a stochastic planner (robot `i` plans with a seed derived from it and `i`).
    #[serde(default)]
    pub seed: u64,
    /// Clearance the path keeps from the static obstacles, m (default: the robot's radius plus
    /// its safety distance).
    #[serde(default)]
    pub clearance_m: Option<f64>,
    /// Planner options by name (e.g. `population`, `fe_budget`, `refine`).
    #[serde(default)]
    pub options: BTreeMap<String, OptionSpec>,
}

impl GlobalPlannerSpec {
    /// The options in the registry's form.
    pub fn planner_options(&self) -> PlannerOptions {
        let mut o = PlannerOptions::default();
        for (k, v) in &self.options {
            o.set(
                k,
                match *v {
                    OptionSpec::Bool(b) => OptionValue::Bool(b),
                    OptionSpec::Number(x) => OptionValue::F64(x),
                },
            );
        }
        o
    }
}

/// A scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// The static map.
    pub map: MapSpec,
    /// The robots (at least one).
    pub robots: Vec<RobotSpec>,
    /// The moving obstacles (default: none).
    #[serde(default)]
    pub obstacles: ObstacleSpec,
    /// The local planner of every robot.
    pub planner: PlannerSpec,
    /// Simulation parameters.
    #[serde(default)]
    pub sim: SimParams,
    /// The global planner whose paths guide the robots without a `guide` (default: none, the
    /// straight line start → goal).
    #[serde(default)]
    pub global_planner: Option<GlobalPlannerSpec>,
    /// Priority coordination of the robots (default: none; `{}` takes the defaults of
    /// [`CoordinationParams`]): priorities by guide length, secondary and priority departures.
    #[serde(default)]
    pub coordination: Option<CoordinationParams>,
}

impl Scenario {
    /// Parses JSON (unknown keys are errors) and validates.
    ///
    /// ```
    /// use manoa_core::sim::scenario::Scenario;
    /// let s = Scenario::from_json(r#"{"map": "maps/a.map",
    ///   "robots": [{"start": [1, 1, 0], "goal": [9, 9], "radius_m": -1}],
    ///   "obstacles": {"count": 3, "radius_m": 0.3, "speed_mps": [0.2, 0.4], "seed": 1},
    ///   "planner": {"name": "idwa"}}"#);
    /// assert_eq!(s.unwrap_err().to_string(), "robots[0].radius_m = -1: must be ≥ 0");
    /// ```
    pub fn from_json(text: &str) -> Result<Scenario> {
        let s: Scenario = serde_json::from_str(text)
            .map_err(|e| Error::parse("scenario", Some(e.line()), e.to_string()))?;
        s.validate()?;
        Ok(s)
    }

    /// Checks ranges and cross-field rules; errors name the key path.
    pub fn validate(&self) -> Result<()> {
        if self.robots.is_empty() {
            return Err(Error::param("robots", "[]", "needs at least one robot"));
        }
        limits::check_count("robots", self.robots.len(), limits::MAX_ROBOTS, "robots")?;
        for (i, r) in self.robots.iter().enumerate() {
            let p = format!("robots[{i}].");
            if !(r.start.len() == 2 || r.start.len() == 3) {
                return Err(Error::param(
                    format!("{p}start"),
                    format!("{:?}", r.start),
                    "must be [x, y, heading] or [x, y] (heading along the guide)",
                ));
            }
            for (k, v) in r.start.iter().enumerate() {
                if !v.is_finite() {
                    return Err(Error::param(format!("{p}start[{k}]"), v, "must be finite"));
                }
            }
            for (k, v) in r.goal.iter().enumerate() {
                if !v.is_finite() {
                    return Err(Error::param(format!("{p}goal[{k}]"), v, "must be finite"));
                }
            }
            r.limits().validate(&p)?;
        }
        let o = &self.obstacles;
        limits::check_count(
            "obstacles.count",
            o.count,
            limits::MAX_OBSTACLES,
            "moving obstacles",
        )?;
        if !(o.radius_m.is_finite() && o.radius_m > 0.0) {
            return Err(Error::param(
                "obstacles.radius_m",
                o.radius_m,
                "must be > 0",
            ));
        }
        let [lo, hi] = o.speed_mps.range();
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0) {
            return Err(Error::param(
                "obstacles.speed_mps",
                format!("{:?}", o.speed_mps.range()),
                "must be finite and ≥ 0",
            ));
        }
        if lo > hi {
            return Err(Error::param(
                "obstacles.speed_mps",
                format!(
                    "[{}, {}]",
                    crate::error::fmt_num(lo),
                    crate::error::fmt_num(hi)
                ),
                "lower bound above upper bound",
            ));
        }
        if !(o.min_spawn_distance_m.is_finite() && o.min_spawn_distance_m >= 0.0) {
            return Err(Error::param(
                "obstacles.min_spawn_distance_m",
                o.min_spawn_distance_m,
                "must be ≥ 0",
            ));
        }
        if let Some(a) = o.free_area_per_obstacle_m2
            && !(a.is_finite() && a > 0.0)
        {
            return Err(Error::param(
                "obstacles.free_area_per_obstacle_m2",
                a,
                "must be > 0",
            ));
        }
        if PlannerKind::parse(&self.planner.name).is_none() {
            return Err(Error::param(
                "planner.name",
                &self.planner.name,
                "must be \"dwa\", \"idwa\" (the paper's) or \"idwa-plus\" (ours)",
            ));
        }
        self.sim.validate()?;
        let steps = self.sim.max_time_s / self.sim.dt_s;
        if steps > limits::MAX_STEPS {
            return Err(Error::param(
                "sim.max_time_s",
                self.sim.max_time_s,
                format!(
                    "max_time_s / dt_s = {steps:.0} steps, more than the limit of {:.0}",
                    limits::MAX_STEPS
                ),
            ));
        }
        let robot_steps = self.robots.len() as f64 * steps;
        if robot_steps > limits::MAX_ROBOT_STEPS {
            return Err(Error::param(
                "sim.max_time_s",
                self.sim.max_time_s,
                format!(
                    "{} robots × max_time_s / dt_s = {robot_steps:.0} robot-steps, more than the limit of {:.0}",
                    self.robots.len(),
                    limits::MAX_ROBOT_STEPS
                ),
            ));
        }
        self.planner.window.validate("planner.window.")?;
        if (self.planner.window.dt_s - self.sim.dt_s).abs() > 1e-12 {
            return Err(Error::param(
                "planner.window.dt_s",
                self.planner.window.dt_s,
                format!(
                    "must equal sim.dt_s ({})",
                    crate::error::fmt_num(self.sim.dt_s)
                ),
            ));
        }
        // the planner's own checks (weights by critic name, β, cap)
        let kind = PlannerKind::parse(&self.planner.name).expect("checked");
        LocalPlanner::new(kind, self.robots[0].limits(), &self.planner.params())?;
        if let Some(c) = &self.coordination {
            c.validate()?;
        }
        if let Some(g) = &self.global_planner {
            if let Some(c) = g.clearance_m
                && !(c.is_finite() && c >= 0.0)
            {
                return Err(Error::param(
                    "global_planner.clearance_m",
                    c,
                    "must be finite and ≥ 0",
                ));
            }
            planner_with_options(&g.name, &g.planner_options()).map_err(|e| match e {
                Error::InvalidParameter {
                    name,
                    value,
                    reason,
                } => Error::InvalidParameter {
                    name: if name == "planner" {
                        "global_planner.name".to_string()
                    } else {
                        format!("global_planner.options.{name}")
                    },
                    value,
                    reason,
                },
                other => other,
            })?;
        }
        if let MapSpec::Generated(g) = &self.map {
            if g.width == 0 || g.height == 0 {
                return Err(Error::param("map.width", g.width, "must be ≥ 1"));
            }
            limits::check_cells("map.width × map.height", g.width, g.height)?;
            if !(0.0..1.0).contains(&g.coverage) {
                return Err(Error::param(
                    "map.coverage",
                    g.coverage,
                    "must be in [0, 1)",
                ));
            }
            if !(g.resolution_m.is_finite() && g.resolution_m > 0.0) {
                return Err(Error::param(
                    "map.resolution_m",
                    g.resolution_m,
                    "must be > 0",
                ));
            }
            limits::check_resolution("map.resolution_m", g.resolution_m)?;
            if g.max_block_cells == 0 || g.max_block_cells > g.width.max(g.height) {
                return Err(Error::param(
                    "map.max_block_cells",
                    g.max_block_cells,
                    format!(
                        "must be in 1..={} (the map's longer side, cells)",
                        g.width.max(g.height)
                    ),
                ));
            }
            limits::check_count(
                "map.keep_free",
                g.keep_free.len(),
                MAX_KEEP_FREE_AREAS,
                "keep-free areas",
            )?;
            for (k, r) in g.keep_free.iter().enumerate() {
                if !r.iter().all(|v| v.is_finite()) || r[0] > r[2] || r[1] > r[3] {
                    return Err(Error::param(
                        format!("map.keep_free[{k}]"),
                        format!("{r:?}"),
                        "expected finite [x_min, y_min, x_max, y_max] with x_min ≤ x_max, y_min ≤ y_max",
                    ));
                }
            }
        }
        let (extension_s, extension_key) = self.planner.params().gate_extension(kind);
        limits::check_window_work_named(
            &self.planner.window,
            extension_s,
            &extension_key,
            self.robots.iter().map(RobotSpec::limits),
            self.sim.max_time_s / self.sim.dt_s,
        )?;
        Ok(())
    }

    /// Checks the robots against the built map: starts and goals (in the **map frame**, see
    /// [`GridMap::origin_m`]) inside the map, discs clear of obstacles; errors name the key
    /// (`robots[0].start`) and, for a point outside, the map-frame bounds.
    pub fn validate_on_map(&self, map: &GridMap) -> Result<()> {
        for (i, r) in self.robots.iter().enumerate() {
            let rad = r.limits().radius_m;
            for (key, x, y) in [
                ("start", r.start[0], r.start[1]),
                ("goal", r.goal[0], r.goal[1]),
            ] {
                let name = format!("robots[{i}].{key}");
                let (lx, ly) = map.map_to_local(x, y);
                if !map.contains_world(lx, ly) {
                    return Err(Error::InvalidPoint {
                        name,
                        x,
                        y,
                        reason: format!("outside the map {}", map.bounds_text()),
                    });
                }
                if map.clearance_m(lx, ly) <= rad {
                    return Err(Error::InvalidPoint {
                        name,
                        x,
                        y,
                        reason: format!(
                            "inside an obstacle (the robot disc of radius {rad} m touches a blocked cell or the border)"
                        ),
                    });
                }
            }
        }
        Ok(())
    }

    /// The generated map of a `map: {width, height, coverage, seed}` scenario (`None` for a
    /// map file, which the caller loads): random blocks of 1–`max_block_cells` cells (default
    /// 3) with connected free space, the cells under every robot's start and goal disc (radius
    /// + safety distance) and under every `keep_free` rectangle kept free.
    ///
    /// ```
    /// use manoa_core::sim::scenario::Scenario;
    /// let s = Scenario::from_json(r#"{"map": {"width": 12, "height": 10, "coverage": 0.2, "seed": 3},
    ///   "robots": [{"start": [1.5, 1.5, 0], "goal": [10.5, 8.5]}],
    ///   "obstacles": {"count": 2, "radius_m": 0.3, "speed_mps": 0.3, "seed": 1},
    ///   "planner": {"name": "dwa"}}"#).unwrap();
    /// let m = s.generated_map().unwrap().unwrap();
    /// assert_eq!((m.width(), m.height()), (12, 10));
    /// s.validate_on_map(&m).unwrap();
    /// ```
    pub fn generated_map(&self) -> Result<Option<GridMap>> {
        let MapSpec::Generated(g) = &self.map else {
            return Ok(None);
        };
        limits::check_cells("map.width × map.height", g.width, g.height)?;
        limits::check_resolution("map.resolution_m", g.resolution_m)?;
        // Cells under the discs, each once, the box clamped to the map (a bounded loop whatever
        // the resolution or the radii).
        let mut kept = vec![false; g.width * g.height];
        let clamp = |v: f64, n: usize| v.clamp(0.0, n as f64 - 1.0) as usize;
        for r in &self.robots {
            let l = r.limits();
            let reach = (l.radius_m + l.safety_distance_m) / g.resolution_m + 1.0;
            for p in [[r.start[0], r.start[1]], r.goal] {
                let (cx, cy) = (p[0] / g.resolution_m, p[1] / g.resolution_m);
                let (lo_i, hi_i) = ((cx - reach).floor(), (cx + reach).floor());
                let (lo_j, hi_j) = ((cy - reach).floor(), (cy + reach).floor());
                if !(hi_i >= 0.0 && hi_j >= 0.0 && lo_i < g.width as f64 && lo_j < g.height as f64)
                {
                    continue; // the box misses the map
                }
                let (i0, i1) = (clamp(lo_i, g.width), clamp(hi_i, g.width));
                let (j0, j1) = (clamp(lo_j, g.height), clamp(hi_j, g.height));
                for j in j0..=j1 {
                    kept[j * g.width + i0..=j * g.width + i1].fill(true);
                }
            }
        }
        for r in &g.keep_free {
            // the cells the rectangle overlaps (boundary included), clamped to the map
            let (lo_i, hi_i) = (r[0] / g.resolution_m, r[2] / g.resolution_m);
            let (lo_j, hi_j) = (r[1] / g.resolution_m, r[3] / g.resolution_m);
            if !(hi_i >= 0.0 && hi_j >= 0.0 && lo_i < g.width as f64 && lo_j < g.height as f64) {
                continue; // the rectangle misses the map
            }
            let (i0, i1) = (clamp(lo_i.floor(), g.width), clamp(hi_i.floor(), g.width));
            let (j0, j1) = (clamp(lo_j.floor(), g.height), clamp(hi_j.floor(), g.height));
            for j in j0..=j1 {
                kept[j * g.width + i0..=j * g.width + i1].fill(true);
            }
        }
        let keep: Vec<(usize, usize)> = (0..g.width * g.height)
            .filter(|&k| kept[k])
            .map(|k| (k % g.width, k / g.width))
            .collect();
        let spec = RandomMapSpec {
            width: g.width,
            height: g.height,
            coverage: g.coverage,
            style: ObstacleStyle::Blocks {
                max_side: g.max_block_cells,
            },
            keep_free: keep,
            resolution_m: g.resolution_m,
            seed: g.seed,
        };
        random_map(&spec).map(Some).map_err(|e| match e {
            Error::InvalidParameter { name, reason, .. } if name == "coverage" => {
                Error::param("map.coverage", g.coverage, reason)
            }
            other => other,
        })
    }

    /// Builds the world on `map` (already loaded or generated by the caller). The scenario's
    /// coordinates are in the map frame; the world runs in the map's own lower-left frame
    /// (its trace header carries the origin).
    pub fn build_world(&self, map: &GridMap) -> Result<World> {
        self.validate()?;
        self.validate_on_map(map)?;
        self.in_local_frame(map)
            .build_world_local(map)
            .map_err(|e| match e {
                // a point the global planner refused: back to map-frame coordinates
                Error::InvalidPoint { name, x, y, reason } => {
                    let (x, y) = map.local_to_map(x, y);
                    Error::InvalidPoint { name, x, y, reason }
                }
                other => other,
            })
    }

    /// A copy with every robot's start, goal and guide moved from the map frame to the map's
    /// own lower-left frame (the origin subtracted).
    fn in_local_frame(&self, map: &GridMap) -> Scenario {
        let mut s = self.clone();
        let shift = |p: &mut [f64]| {
            let (x, y) = map.map_to_local(p[0], p[1]);
            (p[0], p[1]) = (x, y);
        };
        for r in &mut s.robots {
            shift(&mut r.start);
            shift(&mut r.goal);
            r.guide.iter_mut().flatten().for_each(|p| shift(p));
        }
        s
    }

    fn build_world_local(&self, map: &GridMap) -> Result<World> {
        let kind = PlannerKind::parse(&self.planner.name).expect("validated");
        let params = self.planner.params();
        let mut keep = Vec::new();
        let mut robots = Vec::new();
        let mut global_ms = 0.0;
        for (i, r) in self.robots.iter().enumerate() {
            let start = [r.start[0], r.start[1]];
            keep.push(start);
            keep.push(r.goal);
            let mut status = RunStatus::Running;
            let mut global_length_m = None;
            let guide = match (&r.guide, &self.global_planner) {
                (None, None) => GuidePath::straight(start, r.goal, self.sim.switch_tolerance_m),
                (None, Some(g)) => {
                    let l = r.limits();
                    let clearance = g.clearance_m.unwrap_or(l.radius_m + l.safety_distance_m);
                    let route = plan_route(
                        map,
                        start,
                        r.goal,
                        &g.name,
                        &g.planner_options(),
                        clearance,
                        r.global_seed
                            .unwrap_or_else(|| derive_seed(g.seed, &["robot", &i.to_string()])),
                    )
                    .map_err(|e| match e {
                        Error::InvalidPoint { name, x, y, reason } => Error::InvalidPoint {
                            name: format!("robots[{i}].{name} (global_planner)"),
                            x,
                            y,
                            reason,
                        },
                        other => other,
                    })?;
                    global_ms += route.wall_time_s * 1e3;
                    match route.guide(self.sim.switch_tolerance_m) {
                        Some(guide) => {
                            global_length_m = Some(route.length_m);
                            guide
                        }
                        None => {
                            status = RunStatus::NoPath;
                            GuidePath::straight(start, r.goal, self.sim.switch_tolerance_m)
                        }
                    }
                }
                (Some(nodes), _) => GuidePath::new(nodes.clone(), self.sim.switch_tolerance_m)
                    .map_err(|e| {
                        Error::param(
                            format!("robots[{i}].guide"),
                            format!("{nodes:?}"),
                            e.to_string(),
                        )
                    })?,
            };
            let heading = match r.start.get(2) {
                Some(&h) => h,
                None => {
                    // along the guide's first segment
                    let (a, b) = (guide.nodes()[0], guide.nodes()[1]);
                    (b[1] - a[1]).atan2(b[0] - a[0])
                }
            };
            robots.push(SimRobot {
                state: RobotState::at_rest(r.start[0], r.start[1], heading),
                guide,
                planner: LocalPlanner::new(kind, r.limits(), &params)?,
                status,
                global_length_m,
            });
        }
        let o = &self.obstacles;
        let spec = SpawnSpec {
            count: o.capped_count(map),
            radius_m: o.radius_m,
            speed_mps: o.speed_mps.range(),
            min_spawn_distance_m: o.min_spawn_distance_m,
        };
        let obstacles = spawn_obstacles(map, &spec, &keep, &mut rng_from_seed(o.seed))?;
        let mode = self.coordination_mode();
        let coordination = self
            .coordination
            .filter(|_| mode == Some(CoordinationMode::Reactive))
            .map(|c| {
                // a robot without a path never drives: the lowest priority
                let lengths: Vec<f64> = robots
                    .iter()
                    .map(|r| {
                        if r.status == RunStatus::NoPath {
                            f64::INFINITY
                        } else {
                            r.guide.length_m()
                        }
                    })
                    .collect();
                Coordination::new(c, &lengths)
            });
        let mut world = World::new(map.clone(), robots, obstacles, self.sim);
        world.coordination = coordination;
        world.global_ms = global_ms;
        if let (Some(c), Some(CoordinationMode::Prioritized)) = (&self.coordination, mode) {
            let clearances: Vec<f64> = self
                .robots
                .iter()
                .map(|r| {
                    let l = r.limits();
                    self.global_planner
                        .as_ref()
                        .and_then(|g| g.clearance_m)
                        .unwrap_or(l.radius_m + l.safety_distance_m)
                })
                .collect();
            super::prioritized::coordinate(&mut world, c, &clearances);
        }
        Ok(world)
    }

    /// The coordination mode the run uses (`None` without `coordination`): the one named, or
    /// `prioritized` when the scenario has several robots and a global planner, else
    /// `reactive`.
    pub fn coordination_mode(&self) -> Option<CoordinationMode> {
        let c = self.coordination.as_ref()?;
        Some(
            c.mode
                .unwrap_or(if self.robots.len() >= 2 && self.global_planner.is_some() {
                    CoordinationMode::Prioritized
                } else {
                    CoordinationMode::Reactive
                }),
        )
    }
}

/// Builds and runs a scenario on `map`; with `trace`, also returns the JSON lines.
pub fn run_scenario(
    scenario: &Scenario,
    map: &GridMap,
    trace: bool,
) -> Result<(super::episode::EpisodeOutcome, Option<Vec<String>>)> {
    let mut world = scenario.build_world(map)?;
    let info = super::episode::TraceInfo {
        planner: PlannerKind::parse(&scenario.planner.name)
            .expect("validated")
            .label()
            .to_string(),
        seed: Some(scenario.obstacles.seed),
    };
    let (out, tr) = super::episode::run_episode(&mut world, trace.then_some(&info));
    Ok((out, tr.map(|t| t.to_lines())))
}
