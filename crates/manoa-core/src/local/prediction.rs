//! The moving obstacles' predicted centres over one control cycle: computed once per cycle by the
//! planner (before the critics score, and kept for the escape's second scoring) and read by
//! every critic that needs them through [`LocalContext::prediction`](super::LocalContext).
//!
//! Three predictions ([`Predict`]): where the obstacles are now (classic DWA's snapshot),
//! straight on at constant velocity (IDWA; `x + v·t` at `t = k·dt`), or with reflections off the
//! known map's border and blocked cells (the simulator's own rule,
//! [`MovingObstacle::step`], an oracle; exact when the rollout step equals the simulation step).
//! A disc farther from every static obstacle than it can travel over the predicted time cannot
//! reflect: it gets the straight line (the simulator's motion, and cheaper).

use super::motion::{MovingObstacle, ObstacleView};
use super::predict::Predict;
use crate::grid::GridMap;

/// Predicted centres of every sensed obstacle at poses `1..=poses` (times `k·dt`), struct of
/// arrays: obstacle `j`'s pose `k` at `j·poses + k − 1`.
#[derive(Debug, Clone, Default)]
pub struct Prediction {
    mode: Option<Predict>,
    poses: usize,
    /// x of obstacle `j` at pose `k`, m.
    x_m: Vec<f64>,
    /// y, same layout, m.
    y_m: Vec<f64>,
}

impl Prediction {
    /// Predicts `obstacles` over `poses` steps of `dt_s` seconds on `map` by `mode`.
    pub fn new(
        map: &GridMap,
        obstacles: &[ObstacleView],
        mode: Predict,
        poses: usize,
        dt_s: f64,
    ) -> Self {
        let mut p = Prediction::default();
        p.compute(map, obstacles, mode, poses, dt_s);
        p
    }

    /// Recomputes the prediction in place (reusing the buffers).
    pub fn compute(
        &mut self,
        map: &GridMap,
        obstacles: &[ObstacleView],
        mode: Predict,
        poses: usize,
        dt_s: f64,
    ) {
        self.mode = Some(mode);
        self.poses = poses;
        self.x_m.clear();
        self.y_m.clear();
        let predict = mode != Predict::Snapshot;
        for o in obstacles {
            let bounces = mode == Predict::Reflect
                && map.clearance_m(o.x_m, o.y_m) - o.radius_m
                    <= o.speed_mps() * poses as f64 * dt_s + 1e-9;
            if bounces {
                let mut m = MovingObstacle {
                    x_m: o.x_m,
                    y_m: o.y_m,
                    vx_mps: o.vx_mps,
                    vy_mps: o.vy_mps,
                    radius_m: o.radius_m,
                };
                for _ in 1..=poses {
                    m.step(map, dt_s);
                    self.x_m.push(m.x_m);
                    self.y_m.push(m.y_m);
                }
            } else {
                // (written in place: a push per pose was a tenth of the prediction's time)
                let at = self.x_m.len();
                self.x_m.resize(at + poses, 0.0);
                self.y_m.resize(at + poses, 0.0);
                let xs = &mut self.x_m[at..];
                let ys = &mut self.y_m[at..];
                for (k, (x, y)) in xs.iter_mut().zip(ys.iter_mut()).enumerate() {
                    [*x, *y] = o.at((k + 1) as f64 * dt_s, predict);
                }
            }
        }
    }

    /// The prediction computed (`None` before the first [`Prediction::compute`]).
    pub fn mode(&self) -> Option<Predict> {
        self.mode
    }

    /// Predicted poses per obstacle.
    pub fn poses(&self) -> usize {
        self.poses
    }

    /// Obstacle `j`'s predicted x at poses `1..=poses`, m.
    pub fn xs(&self, j: usize) -> &[f64] {
        &self.x_m[j * self.poses..(j + 1) * self.poses]
    }

    /// Obstacle `j`'s predicted y at poses `1..=poses`, m.
    pub fn ys(&self, j: usize) -> &[f64] {
        &self.y_m[j * self.poses..(j + 1) * self.poses]
    }
}
