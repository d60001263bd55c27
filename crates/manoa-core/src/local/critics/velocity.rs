//! Velocity term `vel(v, ω)` (paper Eqs. 22, 47). Higher is better.
//!
//! The candidate's linear speed `v`, m/s. Stateless.

use super::{Critic, CriticDef, Score, without_params};
use crate::local::context::LocalContext;

/// The velocity critic (see the module docs).
#[derive(Debug, Clone, Default)]
pub struct VelocityCritic;

/// The registry entry of the velocity critic (no parameters).
pub const DEF: CriticDef = CriticDef {
    name: "velocity",
    params: &[],
    build: without_params::<VelocityCritic>,
};

impl Critic for VelocityCritic {
    fn name(&self) -> &'static str {
        "velocity"
    }

    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]) {
        for (o, &v) in out.iter_mut().zip(&ctx.rollouts.v_mps) {
            *o = Score::Value(v);
        }
    }
}
