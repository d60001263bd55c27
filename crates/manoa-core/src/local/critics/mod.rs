//! Critics: each scores every candidate of a cycle into one column (higher is better), or
//! marks it [`Score::Illegal`]. Weights live outside the critics, in the
//! [`Evaluator`](super::Evaluator); which critics a planner runs, with which weights and
//! parameters, is data ([`crate::local::presets`]).
//!
//! Each critic's file owns its parameters: it declares their names and builds the critic from
//! them in its [`CriticDef`] (`pub const DEF`), the entry [`CRITICS`] lists. Adding a critic is
//! one file with its `DEF`, its module name in the `registry!` line below, and a line in the
//! presets that run it (`docs/paper-notes.md`, "Critics as data").
//!
//! | critic | paper symbol | equations |
//! | --- | --- | --- |
//! | [`heading`] | heading(v, ω) | 22, 47 |
//! | [`clearance`] | dist(v, ω) | 22, 47 |
//! | [`velocity`] | vel(v, ω) | 22, 47 |
//! | [`path_following`] | dist_line(v, ω) | 26–30 |
//! | [`goal_distance`] | dist_goal(v, ω) | 31 |
//! | [`danger_zone`] | devi_danger(v, ω) | 32–46 |

pub mod clearance_gate;
pub mod extension;
pub mod moving_gap;
pub mod params;

/// Declares the critic modules and lists their [`CriticDef`]s in [`CRITICS`], in this order.
macro_rules! registry {
    ($($m:ident),* $(,)?) => {
        $(pub mod $m;)*
        /// Every critic's registry entry (the names a preset or `planner.critics` may use).
        pub const CRITICS: &[CriticDef] = &[$($m::DEF),*];
    };
}

registry!(
    clearance,
    heading,
    velocity,
    path_following,
    goal_distance,
    danger_zone
);

pub use clearance::ClearanceCritic;
pub use danger_zone::DangerZoneCritic;
pub use goal_distance::GoalDistanceCritic;
pub use heading::HeadingCritic;
pub use path_following::PathFollowingCritic;
pub use velocity::VelocityCritic;

pub use params::{CriticParams, ParamValue};

use super::context::LocalContext;

/// A critic's registry entry: its name, its parameters' names and how it is built from them
/// (the parameters are checked against `params` before `build` sees them).
#[derive(Debug, Clone, Copy)]
pub struct CriticDef {
    /// The critic's name, e.g. `"goal_distance"` (the key of `planner.critics` and `weights`).
    pub name: &'static str,
    /// Its parameters' names (`planner.critics.<name>.<param>`).
    pub params: &'static [&'static str],
    /// Builds the critic; unset parameters take the critic's defaults; errors name the key that
    /// gave the value.
    pub build: fn(&CriticParams) -> crate::Result<Box<dyn Critic>>,
}

/// The registry entry of the critic called `name`.
pub fn find(name: &str) -> Option<&'static CriticDef> {
    CRITICS.iter().find(|d| d.name == name)
}

/// [`CriticDef::build`] of a critic without parameters: its default.
pub fn without_params<C: Critic + Default + 'static>(
    _: &CriticParams,
) -> crate::Result<Box<dyn Critic>> {
    Ok(Box::new(C::default()))
}

/// The registered critics' names, in [`CRITICS`]' order.
pub fn names() -> Vec<&'static str> {
    CRITICS.iter().map(|d| d.name).collect()
}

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
    /// Called instead of [`Critic::prepare`] when the same cycle's candidates are scored again
    /// on new rollouts inside the window already prepared for (a later stage of
    /// [`crate::local::Refine`]: the same observation, no faster speed, the same horizon).
    /// Default: prepare again.
    fn prepare_refined(&mut self, ctx: &LocalContext<'_>) {
        self.prepare(ctx);
    }
    /// Scores every candidate of `ctx.rollouts` into `out` (one entry per candidate): every
    /// entry must be written (the evaluator reuses its table without clearing it).
    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]);
    /// [`Critic::score`] with bounds where an exact value costs more than the evaluator may
    /// need; returns whether it gave any (default: `score`, every entry exact, `false`). Each
    /// entry of `out` is then [`Score::Illegal`] exactly as `score` would give it, or
    /// `Value(lo)` with `lo ≤` the exact value `≤ upper[c]` (exact when the two are the same
    /// bits), and the smallest `lo` over the entries not illegal is their exact smallest value
    /// (what min–max normalization reads); [`Critic::threatened`] is exact. The evaluator asks
    /// [`Critic::rescore`] for the entries it needs exactly.
    fn score_bounds(&self, ctx: &LocalContext<'_>, out: &mut [Score], upper: &mut [f64]) -> bool {
        let _ = upper;
        self.score(ctx, out);
        false
    }
    /// After [`Critic::score_bounds`] into `out` on the same context: rewrites `out[c]`, an
    /// entry not illegal, with its exact value (as [`Critic::score`] gives it). Default: scores
    /// the whole column again.
    fn rescore(&self, ctx: &LocalContext<'_>, c: usize, out: &mut [Score]) {
        let _ = c;
        self.score(ctx, out);
    }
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
    /// escape, [`clearance_gate::GateOptions::escape`]).
    fn threatened(&self) -> bool {
        false
    }
    /// For a gate: whether the planner escapes when it is [`Critic::threatened`] (default
    /// false; IDWA+'s clearance gate, [`clearance_gate::GateOptions::escape`]).
    fn escapes(&self) -> bool {
        false
    }
    /// How many poses of the cycle's shared obstacle prediction ([`crate::local::Prediction`])
    /// this critic reads, for rollouts of `rollout_poses` poses after the start, `dt_s` apart
    /// (default 0: none).
    fn predicted_poses(&self, _rollout_poses: usize, _dt_s: f64) -> usize {
        0
    }
}
