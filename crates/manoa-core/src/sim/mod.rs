//! Simulation: moving obstacles, robots, the fixed-dt episode loop, metrics and traces.
//!
//! Every step takes one snapshot of the world; every running robot decides from it (seeing
//! the other robots as moving obstacles), then all robots and obstacles move, so results do
//! not depend on robot order. Episodes end when every robot has arrived or collided, or at
//! the time limit.

pub mod coordination;
pub mod episode;
pub mod fusion;
pub mod obstacles;
pub mod prioritized;
pub mod recovery;
pub mod scenario;
pub mod spatial;
pub mod trace;
pub mod verify;
pub mod world;

pub use episode::{EpisodeOutcome, RobotOutcome, TraceInfo, run_episode, smoothness};
pub use obstacles::{MovingObstacle, SpawnSpec, spawn_obstacles};
pub use scenario::{Scenario, run_scenario};
pub use trace::{Trace, TraceHeader, TraceStep};
pub use verify::{Verdict, verify};
pub use world::{RunStatus, SimParams, SimRobot, World};
