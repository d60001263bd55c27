//! What a local planner knows of the moving obstacles: how it predicts them along its rollouts
//! (the scenario's `planner.predict`).

use serde::{Deserialize, Serialize};

/// How a local planner predicts the moving obstacles along its rollouts: what it knows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Predict {
    /// Where they are now (classic DWA's snapshot).
    Snapshot,
    /// Straight on at their current velocity: what a robot with a tracker knows.
    ConstantVelocity,
    /// At their velocity with reflections off the known map's border and blocked cells: the
    /// simulator's own rule, an oracle (IDWA+'s clearance gate only; never a default).
    Reflect,
}

impl Predict {
    /// The scenario spelling: "snapshot", "constant_velocity" or "reflect".
    pub fn as_str(self) -> &'static str {
        match self {
            Predict::Snapshot => "snapshot",
            Predict::ConstantVelocity => "constant_velocity",
            Predict::Reflect => "reflect",
        }
    }
}
