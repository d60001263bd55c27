//! Critics: each scores every candidate of a cycle into one column (higher is better), or
//! marks it [`Score::Illegal`]. Weights live outside the critics, in the
//! [`Evaluator`](super::Evaluator).
//!
//! | critic | paper symbol | equations |
//! | --- | --- | --- |
//! | [`heading`] | heading(v, ω) | 22, 47 |
//! | [`clearance`] | dist(v, ω) | 22, 47 |
//! | [`velocity`] | vel(v, ω) | 22, 47 |
//! | [`path_following`] | dist_line(v, ω) | 26–30 |
//! | [`goal_distance`] | dist_goal(v, ω) | 31 |
//! | [`danger_zone`] | devi_danger(v, ω) | 32–46 |

pub mod clearance;
pub mod danger_zone;
pub mod extension;
pub mod goal_distance;
pub mod heading;
pub mod moving_gap;
pub mod path_following;
pub mod velocity;

pub use clearance::ClearanceCritic;
pub use danger_zone::DangerZoneCritic;
pub use goal_distance::GoalDistanceCritic;
pub use heading::HeadingCritic;
pub use path_following::PathFollowingCritic;
pub use velocity::VelocityCritic;

use super::context::LocalContext;

/// One critic's verdict on one candidate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Score {
    /// A raw score, higher is better.
    Value(f64),
    /// The candidate is inadmissible, with the reason (e.g. `"collision"`).
    Illegal(&'static str),
}

impl Score {
    /// The value, or `None` if illegal.
    pub fn value(self) -> Option<f64> {
        match self {
            Score::Value(v) => Some(v),
            Score::Illegal(_) => None,
        }
    }
}

/// A scoring term of the local planner (Nav2 DWB's critic plugin, in MPPI's batch shape).
pub trait Critic: Send + Sync {
    /// The critic's name, e.g. `"goal_distance"` (the key of its weight).
    fn name(&self) -> &'static str;
    /// Called once per control cycle before scoring (precompute per-cycle data here).
    fn prepare(&mut self, _ctx: &LocalContext<'_>) {}
    /// Scores every candidate of `ctx.rollouts` into `out` (one entry per candidate).
    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]);
    /// Whether the critic must run even at weight 0 because it rejects candidates (a gate).
    fn is_gate(&self) -> bool {
        false
    }
    /// The smallest span of this critic's column that min–max normalization divides by
    /// (default 0: the plain `(x − min)/(max − min)`). A floor keeps differences that are small
    /// on the critic's own scale from being stretched to the full `[0, 1]`.
    fn min_span(&self) -> f64 {
        0.0
    }
    /// After [`Critic::score`], for a gate: whether it found no candidate free of contact over
    /// the whole horizon (default false). The planner may then widen its candidates (IDWA+'s
    /// escape, [`crate::local::GateOptions::escape`]).
    fn threatened(&self) -> bool {
        false
    }
}
