//! Motion primitives of the moving obstacles (the paper's "dynamic obstacles"): a disc at
//! constant velocity that reflects off the map border and static obstacles. The simulator
//! moves its obstacles with [`MovingObstacle::step`]; a local planner that predicts
//! reflections (the oracle option `predict: reflect`) rolls the same rule forward. Below
//! `local/`, so that the planners never import the simulator.

use crate::grid::GridMap;
use serde::{Deserialize, Serialize};

/// A sensed moving obstacle (or another robot): a disc with a constant velocity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObstacleView {
    /// Centre x, m.
    pub x_m: f64,
    /// Centre y, m.
    pub y_m: f64,
    /// Velocity x component, m/s.
    pub vx_mps: f64,
    /// Velocity y component, m/s.
    pub vy_mps: f64,
    /// Disc radius, m.
    pub radius_m: f64,
}

impl ObstacleView {
    /// Speed, m/s.
    pub fn speed_mps(&self) -> f64 {
        self.vx_mps.hypot(self.vy_mps)
    }

    /// Heading `θ_obstacle` of its velocity, rad in `[−π, π]`.
    pub fn heading_rad(&self) -> f64 {
        self.vy_mps.atan2(self.vx_mps)
    }

    /// Centre after `t_s` seconds at constant velocity (or now, if `predict` is false).
    #[inline]
    pub fn at(&self, t_s: f64, predict: bool) -> [f64; 2] {
        if predict {
            [self.x_m + self.vx_mps * t_s, self.y_m + self.vy_mps * t_s]
        } else {
            [self.x_m, self.y_m]
        }
    }
}

/// One moving obstacle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MovingObstacle {
    /// Centre x, m.
    pub x_m: f64,
    /// Centre y, m.
    pub y_m: f64,
    /// Velocity x, m/s.
    pub vx_mps: f64,
    /// Velocity y, m/s.
    pub vy_mps: f64,
    /// Radius, m.
    pub radius_m: f64,
}

impl MovingObstacle {
    /// The planner's view of it.
    pub fn view(&self) -> ObstacleView {
        ObstacleView {
            x_m: self.x_m,
            y_m: self.y_m,
            vx_mps: self.vx_mps,
            vy_mps: self.vy_mps,
            radius_m: self.radius_m,
        }
    }

    /// Whether a disc of radius `r` at `(x, y)` is clear of every blocked square and the border.
    pub fn fits(map: &GridMap, x: f64, y: f64, r: f64) -> bool {
        map.clearance_m(x, y) > r
    }

    /// Advances by `dt_s`. If the disc would touch a blocked square or the border, the
    /// velocity component(s) whose move alone would touch are reversed (both, at a corner)
    /// and the obstacle moves with the reflected velocity if that is free, else stays.
    pub fn step(&mut self, map: &GridMap, dt_s: f64) {
        let r = self.radius_m;
        let (nx, ny) = (self.x_m + self.vx_mps * dt_s, self.y_m + self.vy_mps * dt_s);
        if Self::fits(map, nx, ny, r) {
            self.x_m = nx;
            self.y_m = ny;
            return;
        }
        let fx = !Self::fits(map, nx, self.y_m, r);
        let fy = !Self::fits(map, self.x_m, ny, r);
        if fx {
            self.vx_mps = -self.vx_mps;
        }
        if fy {
            self.vy_mps = -self.vy_mps;
        }
        if !fx && !fy {
            self.vx_mps = -self.vx_mps;
            self.vy_mps = -self.vy_mps;
        }
        let (nx, ny) = (self.x_m + self.vx_mps * dt_s, self.y_m + self.vy_mps * dt_s);
        if Self::fits(map, nx, ny, r) {
            self.x_m = nx;
            self.y_m = ny;
        }
    }
}
