//! The benchmark scene of one control step, shared by the criterion bench (`benches/local.rs`)
//! and the Python timing binding (`bench/bench_dwa.py`), so both time the same thing.
//!
//! A 22 m × 22 m open map; the robot (radius 0.5 m) at (1.5, 1.5) heading π/4 at 0.4 m/s toward
//! (20, 20) among the given disc obstacles. `matched` = PythonRobotics' window (v ∈ [0, 1] m/s by
//! 0.01, ω ∈ ±40°/s by 1°/s, 3 s at 0.1 s: 8,181 rollouts × 31 poses, the whole range in one
//! window); otherwise the default limits and window.

use super::{
    LocalPlanner, Observation, ObstacleView, PlannerKind, PlannerParams, RobotLimits, RobotState,
    WindowParams,
};
use crate::error::Result;
use crate::grid::GridMap;

/// One planner on the benchmark scene.
#[derive(Debug)]
pub struct StepBench {
    map: GridMap,
    obstacles: Vec<ObstacleView>,
    state: RobotState,
    /// The planner being timed.
    pub planner: LocalPlanner,
}

impl StepBench {
    /// The scene for `kind` among `obstacles`, at the matched window or the defaults.
    pub fn new(
        kind: PlannerKind,
        matched: bool,
        obstacles: Vec<ObstacleView>,
    ) -> Result<StepBench> {
        let mut limits = RobotLimits {
            radius_m: 0.5,
            ..RobotLimits::default()
        };
        if matched {
            limits.max_speed_mps = 1.0;
            limits.max_accel_mps2 = 100.0; // the whole [0, 1] × ±40°/s range in one window
            limits.max_yaw_accel_rps2 = 100.0;
        }
        let params = PlannerParams {
            window: WindowParams::default(),
            ..Default::default()
        };
        let planner = LocalPlanner::new(kind, limits, &params)?;
        let mut state = RobotState::at_rest(1.5, 1.5, std::f64::consts::FRAC_PI_4);
        state.v_mps = 0.4;
        Ok(StepBench {
            map: GridMap::new(22, 22, 1.0)?,
            obstacles,
            state,
            planner,
        })
    }

    /// One control step (the decision is discarded).
    pub fn step(&mut self) {
        let o = Observation {
            map: &self.map,
            state: self.state,
            interim_start_m: [1.5, 1.5],
            interim_goal_m: [20.0, 20.0],
            obstacles: &self.obstacles,
        };
        std::hint::black_box(self.planner.command(std::hint::black_box(&o), false));
    }

    /// Rollouts × poses evaluated per step (after the first step).
    pub fn poses(&self) -> (usize, usize) {
        (
            self.planner.rollouts().len(),
            self.planner.rollouts().poses(),
        )
    }
}
