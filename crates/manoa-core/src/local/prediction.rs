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
//!
//! Only the reflected centres are stored; a straight line's (the snapshot's and constant
//! velocity's, the usual case) are written when a critic asks for them
//! ([`Prediction::centres_into`]), the same values, for only the obstacles it needs (the
//! clearance critic's near ones: a third of those sensed in a crowd).

use super::motion::{MovingObstacle, ObstacleView};
use super::predict::Predict;
use crate::grid::GridMap;

/// Predicted centres of every sensed obstacle at poses `1..=poses` (times `k·dt`): the reflected
/// ones stored (struct of arrays), the straight lines written on demand.
#[derive(Debug, Clone, Default)]
pub struct Prediction {
    mode: Option<Predict>,
    poses: usize,
    /// The poses' times `k·dt` (`(k as f64)·dt`), `k = 1..=poses`, s.
    times_s: Vec<f64>,
    /// Per obstacle: where its reflected centres start in `x_m` and `y_m` (`poses` of them), or
    /// `None` for a straight line from its view in `lines`.
    stored_at: Vec<Option<usize>>,
    /// Every obstacle's view (its position and velocity now).
    lines: Vec<ObstacleView>,
    /// x of the reflected obstacles' centres, m.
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
        self.times_s.clear();
        self.times_s
            .extend((0..poses).map(|k| (k + 1) as f64 * dt_s));
        self.x_m.clear();
        self.y_m.clear();
        self.stored_at.clear();
        self.lines.clear();
        self.lines.extend_from_slice(obstacles);
        for o in obstacles {
            let bounces = mode == Predict::Reflect
                && map.clearance_m(o.x_m, o.y_m) - o.radius_m
                    <= o.speed_mps() * poses as f64 * dt_s + 1e-9;
            if !bounces {
                self.stored_at.push(None);
                continue;
            }
            self.stored_at.push(Some(self.x_m.len()));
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

    /// Appends obstacle `j`'s predicted centres at poses `1..=n` (`n` at most
    /// [`Prediction::poses`], else a panic) to `xs` and `ys`, m. Returns, when they lie on a
    /// straight line from the centre now (not reflected: each coordinate `x + v·t` at increasing
    /// times, monotone), an upper bound on the distance between consecutive centres (from the
    /// centre now on), m: `|v|·dt` with room for rounding.
    pub fn centres_into(
        &self,
        j: usize,
        n: usize,
        xs: &mut Vec<f64>,
        ys: &mut Vec<f64>,
    ) -> Option<f64> {
        assert!(
            n <= self.poses,
            "{n} poses asked of a prediction of {}",
            self.poses
        );
        if let Some(at) = self.stored_at[j] {
            xs.extend_from_slice(&self.x_m[at..at + n]);
            ys.extend_from_slice(&self.y_m[at..at + n]);
            return None;
        }
        let o = &self.lines[j];
        // (the rounding of `x + v·t` at coordinates of a map is some 1e-15 m, far below the room)
        let room = |step_m: f64| step_m * (1.0 + 1e-9) + 1e-9;
        if self.mode == Some(Predict::Snapshot) {
            xs.extend(std::iter::repeat_n(o.x_m, n));
            ys.extend(std::iter::repeat_n(o.y_m, n));
            return Some(room(0.0));
        }
        // `ObstacleView::at` at the poses' times, from a slice (a loop the compiler vectorizes)
        let ts = &self.times_s[..n];
        xs.extend(ts.iter().map(|&t| o.x_m + o.vx_mps * t));
        ys.extend(ts.iter().map(|&t| o.y_m + o.vy_mps * t));
        // the largest time step (the first from 0; `k·dt` rounded differs from step to step)
        let dt = self.times_s.first().map_or(0.0, |&t| t) * (1.0 + 1e-9);
        let speed = (o.vx_mps * o.vx_mps + o.vy_mps * o.vy_mps).sqrt();
        Some(room(speed * dt))
    }
}
