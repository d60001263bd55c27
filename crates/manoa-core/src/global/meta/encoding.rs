//! The paper's path encoding: one must-pass cell per *lane* (row, or column) strictly between
//! the start and the goal, each decision variable a real secondary coordinate rounded down
//! and repaired to the nearest reachable admissible cell of its lane.

use super::cells::{Cell, CellGraph};

/// Along which axis the lanes run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Axis {
    /// One must-pass cell per row (the paper's encoding); the variable is a column.
    Rows,
    /// One must-pass cell per column (the transposed encoding); the variable is a row.
    Columns,
}

/// The encoding of one query: the lanes, and per lane the repaired cell of every secondary
/// index.
///
/// Lanes run along the axis of **larger extent** between the start cell and the goal cell
/// (rows when the row difference is at least the column difference, the paper's case), so a
/// query never has fewer lanes than the other axis would give. When start and goal lie in
/// the same or neighbouring lanes there is no lane strictly between them; the encoding then
/// has one variable: a via cell in the start's lane. The joins between consecutive cells
/// may leave the band of lanes (the A* repair searches the whole map), so paths that must
/// detour around the band are found.
#[derive(Debug, Clone)]
pub struct Encoding {
    /// Lane axis.
    pub axis: Axis,
    /// The start cell.
    pub start: Cell,
    /// The goal cell.
    pub goal: Cell,
    /// The primary coordinate of each lane (row `j` or column `i`), from the start's side.
    pub lanes: Vec<i64>,
    /// Cells along a lane (the secondary extent: map width for rows, height for columns).
    pub lane_len: i64,
    nearest: Vec<Vec<i64>>,
    choices: Vec<Vec<i64>>,
}

impl Encoding {
    /// The encoding of the query `start → goal` on `graph` (its component is the start's).
    pub(crate) fn new(graph: &CellGraph, start: Cell, goal: Cell) -> Encoding {
        let (dc, dr) = ((goal.0 - start.0).abs(), (goal.1 - start.1).abs());
        let axis = if dr >= dc { Axis::Rows } else { Axis::Columns };
        let (p0, p1, lane_len) = match axis {
            Axis::Rows => (start.1, goal.1, graph.w),
            Axis::Columns => (start.0, goal.0, graph.h),
        };
        let step = if p1 >= p0 { 1 } else { -1 };
        let mut lanes: Vec<i64> = Vec::new();
        let mut p = p0 + step;
        while p != p1 && (p1 - p0).abs() >= 2 {
            lanes.push(p);
            p += step;
        }
        if lanes.is_empty() {
            lanes.push(p0);
        }
        let mut e = Encoding {
            axis,
            start,
            goal,
            lanes,
            lane_len,
            nearest: Vec::new(),
            choices: Vec::new(),
        };
        for k in 0..e.lanes.len() {
            let choice: Vec<i64> = (0..lane_len)
                .filter(|&s| graph.reachable(e.cell(k, s)))
                .collect();
            let mut near = vec![-1i64; lane_len as usize];
            if !choice.is_empty() {
                // nearest reachable index, ties to the lower index
                let mut idx = 0usize;
                for s in 0..lane_len {
                    while idx + 1 < choice.len()
                        && (choice[idx + 1] - s).abs() < (choice[idx] - s).abs()
                    {
                        idx += 1;
                    }
                    near[s as usize] = choice[idx];
                }
            }
            e.nearest.push(near);
            e.choices.push(choice);
        }
        e
    }

    /// Number of decision variables.
    pub fn dim(&self) -> usize {
        self.lanes.len()
    }

    /// The cell at secondary index `s` of lane `k`.
    #[inline]
    pub fn cell(&self, k: usize, s: i64) -> Cell {
        match self.axis {
            Axis::Rows => (s, self.lanes[k]),
            Axis::Columns => (self.lanes[k], s),
        }
    }

    /// The secondary index of cell `c` (its column for rows, its row for columns).
    #[inline]
    pub fn secondary(&self, c: Cell) -> i64 {
        match self.axis {
            Axis::Rows => c.0,
            Axis::Columns => c.1,
        }
    }

    /// Whether every lane has a reachable cell (always true when the goal is reachable).
    pub fn complete(&self) -> bool {
        self.choices.iter().all(|c| !c.is_empty())
    }

    /// The reachable cells of lane `k` (the initializer draws from them).
    pub fn choices(&self, k: usize) -> &[i64] {
        &self.choices[k]
    }

    /// The must-pass cells of `x`: variable `k` rounded down (`⌊x_k⌋`, clamped to the lane)
    /// and repaired to the nearest reachable admissible cell of lane `k` (ties to the lower
    /// index).
    pub fn must_pass(&self, x: &[f64]) -> Vec<Cell> {
        x.iter()
            .enumerate()
            .map(|(k, &v)| {
                let s = if v.is_finite() {
                    (v.floor() as i64).clamp(0, self.lane_len - 1)
                } else {
                    0
                };
                let r = self.nearest[k][s as usize];
                self.cell(k, r.max(0))
            })
            .collect()
    }
}
