//! The guide path: interim start and end points for the local planner (paper, "path
//! evaluation subfunction": the starting-point and endpoint matrices).
//!
//! A polyline of key nodes `n_0 … n_m`; pair `i` is `(start_i, goal_i) = (n_i, n_{i+1})`. The
//! planner switches to the next pair when the robot comes within `switch_tolerance_m` of
//! `goal_i` or passes the end of segment `i` (its projection onto the segment's line lies
//! beyond `goal_i`). The last pair is never left. A pure value type: no planner state.

use super::context::dist;
use serde::{Deserialize, Serialize};

/// A guide polyline and the index of the current interim pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GuidePath {
    nodes: Vec<[f64; 2]>,
    index: usize,
    switch_tolerance_m: f64,
}

impl GuidePath {
    /// A guide through `nodes` (at least two; consecutive duplicates are dropped).
    ///
    /// ```
    /// use manoa_core::local::GuidePath;
    /// let mut g = GuidePath::new(vec![[0.0, 0.0], [5.0, 0.0], [5.0, 5.0]], 0.5).unwrap();
    /// assert_eq!(g.segment(), ([0.0, 0.0], [5.0, 0.0]));
    /// g.update([4.8, 0.1]);
    /// assert_eq!(g.segment(), ([5.0, 0.0], [5.0, 5.0]));
    /// ```
    pub fn new(nodes: Vec<[f64; 2]>, switch_tolerance_m: f64) -> crate::Result<Self> {
        let mut clean: Vec<[f64; 2]> = Vec::with_capacity(nodes.len());
        for n in nodes {
            if !(n[0].is_finite() && n[1].is_finite()) {
                return Err(crate::Error::param("guide", format!("{n:?}"), "not finite"));
            }
            if clean.last().is_none_or(|l| dist(*l, n) > 1e-12) {
                clean.push(n);
            }
        }
        if clean.len() == 1 {
            clean.push(clean[0]);
        }
        if clean.is_empty() {
            return Err(crate::Error::param(
                "guide",
                "[]",
                "needs at least one node",
            ));
        }
        if !(switch_tolerance_m.is_finite() && switch_tolerance_m >= 0.0) {
            return Err(crate::Error::param(
                "switch_tolerance_m",
                switch_tolerance_m,
                "must be ≥ 0",
            ));
        }
        Ok(GuidePath {
            nodes: clean,
            index: 0,
            switch_tolerance_m,
        })
    }

    /// The straight guide `start → goal` (plain DWA's and IDWA's default).
    pub fn straight(start: [f64; 2], goal: [f64; 2], switch_tolerance_m: f64) -> Self {
        let nodes = if dist(start, goal) > 1e-12 {
            vec![start, goal]
        } else {
            vec![goal, goal]
        };
        GuidePath {
            nodes,
            index: 0,
            switch_tolerance_m: switch_tolerance_m.max(0.0),
        }
    }

    /// The nodes of the polyline.
    pub fn nodes(&self) -> &[[f64; 2]] {
        &self.nodes
    }

    /// The length of the whole polyline, m.
    pub fn length_m(&self) -> f64 {
        self.nodes
            .windows(2)
            .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
            .sum()
    }

    /// Index `i` of the current pair.
    pub fn index(&self) -> usize {
        self.index
    }

    /// The current pair `(start_i, goal_i)`.
    pub fn segment(&self) -> ([f64; 2], [f64; 2]) {
        (self.nodes[self.index], self.nodes[self.index + 1])
    }

    /// The final goal (the last node).
    pub fn final_goal(&self) -> [f64; 2] {
        *self.nodes.last().expect("at least two nodes")
    }

    /// Whether the current pair is the last one.
    pub fn is_last(&self) -> bool {
        self.index + 2 >= self.nodes.len()
    }

    /// Advances past every pair whose goal the robot at `pos` has reached (within the
    /// tolerance) or passed; returns whether the pair changed.
    pub fn update(&mut self, pos: [f64; 2]) -> bool {
        let before = self.index;
        while !self.is_last() {
            let (s, g) = self.segment();
            let len = dist(s, g);
            let along = ((pos[0] - s[0]) * (g[0] - s[0]) + (pos[1] - s[1]) * (g[1] - s[1]))
                / len.max(1e-12);
            if dist(pos, g) <= self.switch_tolerance_m || along >= len {
                self.index += 1;
            } else {
                break;
            }
        }
        self.index != before
    }
}
