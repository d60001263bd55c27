//! Path-following term `dist_line(v, ω)` (paper Eqs. 26–30). Higher is better.
//!
//! With `d0 = (goal_i − start_i)/|goal_i − start_i|` (Eq. 26), `d1 = x_end − start_i` (Eq. 27)
//! and `p = d0 · d1`, the nearest point of the segment is `P = start_i` if `p ≤ 0`, `goal_i`
//! if `p ≥ |goal_i − start_i|`, else `start_i + p·d0` (Eq. 28). `dist_line0 = 5·r_obstacle`
//! if `x_end = start_i` (within 1e-9 m), else `|x_end − P|` (Eq. 29), and
//! `dist_line = |goal_i − start_i|/3 − dist_line0` (Eq. 30). Units: metres. `r_obstacle` is
//! the robot's `safety_distance_m`. A degenerate segment (`start_i = goal_i`) has `P = goal_i`.
//! Stateless.

use super::{Critic, CriticDef, Score, without_params};
use crate::local::context::{LocalContext, dist_fast as dist};

/// Eq. 29's factor on `r_obstacle` when `x_end = start_i` (paper: 5).
pub const START_PENALTY_FACTOR: f64 = 5.0;
/// Eq. 30's divisor of the segment length (paper: 3).
pub const SEGMENT_DIVISOR: f64 = 3.0;

/// The path-following critic (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct PathFollowingCritic;

/// `dist_line` of one end point (Eqs. 26–30), metres.
///
/// ```
/// use manoa_core::local::critics::path_following::dist_line;
/// // segment (0,0)→(6,0), end point 1 m beside its middle: 6/3 − 1 = 1
/// assert!((dist_line([0.0, 0.0], [6.0, 0.0], [3.0, 1.0], 0.2) - 1.0).abs() < 1e-12);
/// ```
pub fn dist_line(start: [f64; 2], goal: [f64; 2], end: [f64; 2], r_obstacle_m: f64) -> f64 {
    let len = dist(start, goal);
    let d0 = if len > 0.0 {
        [(goal[0] - start[0]) / len, (goal[1] - start[1]) / len]
    } else {
        [0.0, 0.0]
    };
    let d1 = [end[0] - start[0], end[1] - start[1]];
    let p = d0[0] * d1[0] + d0[1] * d1[1];
    let pp = if len == 0.0 || p >= len {
        goal
    } else if p <= 0.0 {
        start
    } else {
        [start[0] + p * d0[0], start[1] + p * d0[1]]
    };
    // |d| > 1e-9 on an axis already puts the end beyond 1e-9 m (hypot ≥ the larger
    // coordinate): the square root only when both are tiny
    let near_start = (end[0] - start[0]).abs() <= 1e-9
        && (end[1] - start[1]).abs() <= 1e-9
        && dist(end, start) <= 1e-9;
    let dl0 = if near_start {
        START_PENALTY_FACTOR * r_obstacle_m
    } else {
        dist(end, pp)
    };
    len / SEGMENT_DIVISOR - dl0
}

/// The registry entry of the path following critic (no parameters).
pub const DEF: CriticDef = CriticDef {
    name: "path_following",
    params: &[],
    build: without_params::<PathFollowingCritic>,
};

impl Critic for PathFollowingCritic {
    fn name(&self) -> &'static str {
        "path_following"
    }

    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]) {
        let (s, g) = (ctx.interim_start_m, ctx.interim_goal_m);
        let r = ctx.limits.safety_distance_m;
        for (c, o) in out.iter_mut().enumerate() {
            *o = Score::Value(dist_line(s, g, ctx.rollouts.end(c), r));
        }
    }
}
