//! Goal-distance term `dist_goal(v, ω)` (paper Eq. 31). Higher is better.
//!
//! `1.5 · |x0 − goal_i| − |x_end − goal_i|`, where `x0` is the robot position and `x_end` the
//! rollout end point. Units: metres. Stateless.

use super::{Critic, CriticDef, Score, without_params};
use crate::local::context::{LocalContext, dist_fast as dist};

/// Eq. 31's factor on the current distance (`3/2`, paper).
pub const GOAL_DISTANCE_FACTOR: f64 = 1.5;

/// The goal-distance critic (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct GoalDistanceCritic;

/// The registry entry of the goal distance critic (no parameters).
pub const DEF: CriticDef = CriticDef {
    name: "goal_distance",
    params: &[],
    build: without_params::<GoalDistanceCritic>,
};

impl Critic for GoalDistanceCritic {
    fn name(&self) -> &'static str {
        "goal_distance"
    }

    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]) {
        let g = ctx.interim_goal_m;
        let now = GOAL_DISTANCE_FACTOR * dist(ctx.state.position(), g);
        for (c, o) in out.iter_mut().enumerate() {
            *o = Score::Value(now - dist(ctx.rollouts.end(c), g));
        }
    }
}
