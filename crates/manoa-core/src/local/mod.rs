//! Local planning: the unicycle robot, the dynamic window, rollouts and critics (DWA, IDWA).
//!
//! One control cycle (Nav2 DWB's lifecycle in MPPI's batch shape): sample the dynamic window
//! (Eq. 21) → roll out each `(v, ω)` on the exact arc → every critic scores every candidate
//! into a column → drop [`critics::Score::Illegal`] rows and tally the reasons → normalize each
//! column over the admissible candidates → weighted sum (Eq. 22 for DWA, Eq. 47 for IDWA) →
//! argmax; brake at maximum deceleration when nothing is admissible.

pub mod context;
pub mod critics;
pub mod evaluator;
pub mod guide;
pub mod motion;
pub mod planner;
pub mod pose_form;
pub mod predict;
pub mod prediction;
pub mod presets;
pub mod robot;
pub mod rollout;
pub mod step_bench;
pub mod window;

pub use context::{LocalContext, Observation, ObstacleView};
pub use critics::clearance_gate::{ESCAPE_V_STEP_MPS, GateOptions, GateParams};
pub use critics::{CriticDef, CriticParams, ParamValue};
pub use evaluator::{CandidateRow, Decision, Evaluation, Evaluator, Normalization, Scale};
pub use guide::GuidePath;
pub use planner::{
    LOCAL_PLANNER_NAMES, LocalPlanner, PlannerKind, PlannerParams, Predict, ResolvedCritic, dwa,
    idwa, idwa_plus,
};
pub use prediction::Prediction;
pub use presets::{Preset, PresetCritic};
pub use robot::{RobotLimits, RobotState, wrap_angle};
pub use rollout::Rollouts;
pub use step_bench::StepBench;
pub use window::{
    DEFAULT_REFINE, DynamicWindow, Refine, RefineMode, RefineSetting, RefineSteps, WindowParams,
};
