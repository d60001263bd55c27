//! What the local planner sees in one control cycle.

pub use super::motion::ObstacleView;
use super::predict::Predict;
use super::prediction::Prediction;
use super::robot::{RobotLimits, RobotState};
use super::rollout::Rollouts;
use crate::grid::GridMap;

/// The input of one control cycle.
#[derive(Debug, Clone, Copy)]
pub struct Observation<'a> {
    /// The static map (raw, not inflated).
    pub map: &'a GridMap,
    /// The robot's current state.
    pub state: RobotState,
    /// Interim start point `start_i`, m.
    pub interim_start_m: [f64; 2],
    /// Interim goal point `goal_i`, m.
    pub interim_goal_m: [f64; 2],
    /// Sensed moving obstacles (within the sensing range), including other robots.
    pub obstacles: &'a [ObstacleView],
}

/// Everything a critic may read in one cycle: the observation, the robot, the rollouts.
#[derive(Debug, Clone, Copy)]
pub struct LocalContext<'a> {
    /// The static map.
    pub map: &'a GridMap,
    /// The robot's current state `x0`.
    pub state: RobotState,
    /// The robot's limits.
    pub limits: RobotLimits,
    /// Interim start point `start_i`, m.
    pub interim_start_m: [f64; 2],
    /// Interim goal point `goal_i`, m.
    pub interim_goal_m: [f64; 2],
    /// Sensed moving obstacles.
    pub obstacles: &'a [ObstacleView],
    /// The moving obstacles' predicted centres over the cycle (snapshot, constant velocity or
    /// reflected), computed once per cycle and shared by the critics.
    pub prediction: &'a Prediction,
    /// The candidates' rollouts.
    pub rollouts: &'a Rollouts,
}

impl LocalContext<'_> {
    /// Whether moving obstacles are predicted along the rollouts (IDWA) rather than frozen
    /// where they are now (classic DWA's snapshot).
    #[inline]
    pub fn predicts(&self) -> bool {
        self.prediction
            .mode()
            .is_some_and(|m| m != Predict::Snapshot)
    }
}

/// Euclidean distance between two points, m.
#[inline]
pub fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Euclidean distance between two points, m, as `√(dx² + dy²)`: within an ulp or two of
/// [`dist`] (which is `hypot`, guarded against overflow and a few times slower) for the
/// coordinates of a map; the critics' per-candidate distances.
#[inline]
pub fn dist_fast(a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (a[0] - b[0], a[1] - b[1]);
    (dx * dx + dy * dy).sqrt()
}

/// The distance from `p` to the segment `a`–`b`, m.
pub fn point_segment_m(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    dist(p, segment_foot(p, a, b))
}

/// The point of segment `a–b` nearest to `p` (the foot of the perpendicular, clamped to the
/// segment; `a` for a point segment).
#[inline]
pub fn segment_foot(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = ux * ux + uy * uy;
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    [a[0] + t * ux, a[1] + t * uy]
}
