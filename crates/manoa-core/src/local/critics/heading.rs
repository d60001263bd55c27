//! Heading term `heading(v, ω)` (paper Eqs. 22, 47). Higher is better.
//!
//! `π − |wrap(θ_end − atan2(goal_i − x_end))|`: how well the rollout's final heading points
//! from its end point to the interim goal. Units: radians, in `[0, π]`. Stateless.

use super::{Critic, CriticDef, Score, without_params};
use crate::local::context::LocalContext;
use crate::local::robot::wrap_angle;

/// The heading critic (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct HeadingCritic;

/// The registry entry of the heading critic (no parameters).
pub const DEF: CriticDef = CriticDef {
    name: "heading",
    params: &[],
    build: without_params::<HeadingCritic>,
};

impl Critic for HeadingCritic {
    fn name(&self) -> &'static str {
        "heading"
    }

    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]) {
        let g = ctx.interim_goal_m;
        let r = ctx.rollouts;
        for (c, o) in out.iter_mut().enumerate() {
            let e = r.end(c);
            let bearing = (g[1] - e[1]).atan2(g[0] - e[0]);
            let err = wrap_angle(r.theta_end_rad[c] - bearing).abs();
            *o = Score::Value(std::f64::consts::PI - err);
        }
    }
}
