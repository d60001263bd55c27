//! Traces: JSON lines. The first line is a [`TraceHeader`] (the raw static map, radii, dt and
//! the run's context); every further line a [`TraceStep`], the initial state first and then
//! every simulated step. A trace alone is enough to replay and verify a run
//! ([`super::verify`](mod@super::verify)).

use crate::grid::GridMap;
use serde::{Deserialize, Serialize};

/// The static map as stored in a trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceMap {
    /// Width in cells.
    pub width: usize,
    /// Height in cells.
    pub height: usize,
    /// Metres per cell.
    pub resolution: f64,
    /// Rows, **top row first**, `.` free and `@` blocked.
    pub rows: Vec<String>,
    /// The map-frame position of the map's lower-left corner, m (a ROS map's `origin`; absent
    /// in older traces: `[0, 0]`). Every position in the trace is in the map's own
    /// lower-left frame; add this to get map-frame coordinates.
    #[serde(default)]
    pub origin: [f64; 2],
}

impl TraceMap {
    /// The trace form of `map` (raw, not inflated).
    pub fn from_map(map: &GridMap) -> Self {
        TraceMap {
            width: map.width(),
            height: map.height(),
            resolution: map.resolution_m(),
            rows: map.to_ascii_rows(),
            origin: map.origin_m(),
        }
    }
}

/// A radius given once for all, or one per robot / obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Radii {
    /// One radius for all, m.
    All(f64),
    /// One radius each, m.
    Each(Vec<f64>),
}

impl Radii {
    /// `All` if every value is equal (or the list is empty: 0), else `Each`.
    pub fn from_list(r: &[f64]) -> Self {
        match r.first() {
            None => Radii::All(0.0),
            Some(&f) if r.iter().all(|&x| x == f) => Radii::All(f),
            _ => Radii::Each(r.to_vec()),
        }
    }

    /// The radius of item `i`, m.
    pub fn get(&self, i: usize) -> f64 {
        match self {
            Radii::All(r) => *r,
            Radii::Each(v) => v.get(i).copied().unwrap_or(f64::NAN),
        }
    }
}

/// The first line of a trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceHeader {
    /// The raw static map.
    pub map: TraceMap,
    /// Robot disc radius (one, or one per robot), m.
    pub robot_radius_m: Radii,
    /// Moving-obstacle disc radius (one, or one per obstacle), m.
    pub obstacle_radius_m: Radii,
    /// Simulation step, s.
    pub dt_s: f64,
    /// Planner label ("DWA", "IDWA").
    #[serde(default)]
    pub planner: String,
    /// The episode's seed, if any.
    #[serde(default)]
    pub seed: Option<u64>,
    /// Each robot's final goal `[x, y]`, m.
    #[serde(default)]
    pub goals: Vec<[f64; 2]>,
    /// Goal tolerance, m.
    #[serde(default)]
    pub goal_tolerance_m: Option<f64>,
    /// Each robot's guide polyline, m.
    #[serde(default)]
    pub guides: Vec<Vec<[f64; 2]>>,
}

/// One logged step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TraceStep {
    /// Time, s.
    pub t: f64,
    /// Each robot's `[x, y, θ, v, ω]` (m, m, rad, m/s, rad/s).
    pub robots: Vec<[f64; 5]>,
    /// Each moving obstacle's centre `[x, y]`, m.
    pub obstacles: Vec<[f64; 2]>,
    /// Whether each robot was still driving when it reached this pose (absent: all were).
    /// A robot that has arrived or collided is parked: it stays in place as an obstacle for
    /// the others, and neither its path length nor its collisions are counted any more.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub active: Option<Vec<bool>>,
    /// Under priority coordination, which robots hold for a higher-priority one at this step
    /// (absent: none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub holding: Option<Vec<bool>>,
}

/// A whole trace in memory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// The header line.
    pub header: TraceHeader,
    /// The step lines, the initial state first.
    pub steps: Vec<TraceStep>,
}

impl Trace {
    /// The JSON lines (header first), without trailing newlines.
    pub fn to_lines(&self) -> Vec<String> {
        let mut out = Vec::with_capacity(self.steps.len() + 1);
        out.push(serde_json::to_string(&self.header).expect("header serializes"));
        for s in &self.steps {
            out.push(serde_json::to_string(s).expect("step serializes"));
        }
        out
    }

    /// Writes the JSON lines, one per line.
    pub fn write_to(&self, w: &mut impl std::io::Write) -> std::io::Result<()> {
        for l in self.to_lines() {
            writeln!(w, "{l}")?;
        }
        Ok(())
    }

    /// Parses JSON lines (blank lines ignored); errors name the line.
    ///
    /// ```
    /// use manoa_core::sim::trace::Trace;
    /// let text = r#"{"map":{"width":2,"height":1,"resolution":1.0,"rows":[".@"]},"robot_radius_m":0.3,"obstacle_radius_m":0.2,"dt_s":0.1}
    /// {"t":0.0,"robots":[[0.5,0.5,0.0,0.0,0.0]],"obstacles":[]}"#;
    /// let t = Trace::parse(text).unwrap();
    /// assert_eq!(t.steps.len(), 1);
    /// ```
    pub fn parse(text: &str) -> crate::Result<Trace> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let (n0, first) = lines
            .next()
            .ok_or_else(|| crate::Error::parse("trace", Some(1), "empty trace"))?;
        let header: TraceHeader = serde_json::from_str(first)
            .map_err(|e| crate::Error::parse("trace", Some(n0 + 1), e.to_string()))?;
        let mut steps = Vec::new();
        for (n, l) in lines {
            steps.push(
                serde_json::from_str(l)
                    .map_err(|e| crate::Error::parse("trace", Some(n + 1), e.to_string()))?,
            );
        }
        Ok(Trace { header, steps })
    }
}
