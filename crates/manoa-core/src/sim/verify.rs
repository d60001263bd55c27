//! An independent trace verifier: recomputes collisions, path lengths and arrivals from a
//! trace alone, with its own geometry (brute-force disc-versus-square tests on the header's
//! rows; no distance field, no planner code).
//!
//! **Collision** at a logged step: an active robot's disc (radius `robot_radius_m`) touches
//! (distance ≤ 0) a blocked cell's square, the map border (the outside is blocked), another
//! robot's disc or a moving obstacle's disc.

use super::trace::Trace;
use serde::Serialize;

/// What the verifier found for one robot.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotVerdict {
    /// Index of the first step line (0 = the initial state) with a collision, if any.
    pub first_collision_step: Option<usize>,
    /// Sum of the distances between consecutive logged positions while active, m.
    pub path_length_m: f64,
    /// Whether the last active position is within the goal tolerance (if the header has goals).
    pub reached: Option<bool>,
    /// Whether the robot ends the trace stuck — the status `deadlock`: active to the last step,
    /// without a collision, not reached, not holding (no `holding` flag) over the last 10 s,
    /// and every logged position of those 10 s within 5 cm of its last one.
    pub deadlocked: bool,
}

/// The verdict of [`verify`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Verdict {
    /// One entry per robot.
    pub robots: Vec<RobotVerdict>,
    /// Number of step lines.
    pub steps: usize,
}

/// Distance from point `(px, py)` to the axis-aligned square `[x0, x0+s] × [y0, y0+s]`
/// (0 inside).
///
/// ```
/// use manoa_core::sim::verify::point_square_distance;
/// assert_eq!(point_square_distance(3.0, 0.5, 1.0, 0.0, 1.0), 1.0);
/// assert_eq!(point_square_distance(1.5, 0.5, 1.0, 0.0, 1.0), 0.0);
/// ```
pub fn point_square_distance(px: f64, py: f64, x0: f64, y0: f64, s: f64) -> f64 {
    let dx = (x0 - px).max(0.0).max(px - x0 - s);
    let dy = (y0 - py).max(0.0).max(py - y0 - s);
    dx.hypot(dy)
}

/// Whether a disc touches a blocked square or the border of the map given as rows (top row
/// first, `@` (or any non-`.`) blocked) at resolution `res`, by brute force over the cells
/// its bounding box covers.
///
/// A disc with a non-finite centre or radius, or a map with no cells, counts as a hit (nothing
/// can be verified about it).
pub fn disc_hits_map(rows: &[Vec<bool>], res: f64, x: f64, y: f64, r: f64) -> bool {
    let h = rows.len();
    let w = rows.first().map_or(0, |r| r.len());
    if w == 0 || h == 0 || !(x.is_finite() && y.is_finite() && r.is_finite() && res > 0.0) {
        return true;
    }
    let (wm, hm) = (w as f64 * res, h as f64 * res);
    if x - r <= 0.0 || y - r <= 0.0 || x + r >= wm || y + r >= hm {
        return true;
    }
    let i0 = ((x - r) / res).floor().max(0.0) as usize;
    let i1 = (((x + r) / res).floor() as usize).min(w - 1);
    let j0 = ((y - r) / res).floor().max(0.0) as usize;
    let j1 = (((y + r) / res).floor() as usize).min(h - 1);
    for j in j0..=j1 {
        let row = &rows[h - 1 - j];
        for (i, &blocked) in row.iter().enumerate().take(i1 + 1).skip(i0) {
            if blocked && point_square_distance(x, y, i as f64 * res, j as f64 * res, res) <= r {
                return true;
            }
        }
    }
    false
}

/// Most elementary tests (a robot against a cell, another robot or an obstacle) [`verify`]
/// makes for one trace: 4 × 10⁹, about 20 s at a few nanoseconds each. A trace needing more
/// (very many robots or obstacles per step, or robot discs covering very many cells) is
/// refused rather than verified for minutes.
pub const MAX_VERIFY_TESTS: f64 = 4e9;

/// The header's checks: the map within [`crate::limits`], a usable resolution and one
/// finite radius ≥ 0 per robot and obstacle.
fn check_header(trace: &Trace) -> crate::Result<()> {
    let h = &trace.header;
    let bad = |message: String| Err(crate::Error::parse("trace", Some(1), message));
    if let Err(e) = crate::limits::check_cells("map.width × map.height", h.map.width, h.map.height)
    {
        return bad(e.to_string());
    }
    if let Err(e) = crate::limits::check_resolution("map.resolution", h.map.resolution) {
        return bad(e.to_string());
    }
    let robots = trace
        .steps
        .iter()
        .map(|s| s.robots.len())
        .max()
        .unwrap_or(0);
    let obstacles = trace
        .steps
        .iter()
        .map(|s| s.obstacles.len())
        .max()
        .unwrap_or(0);
    for (key, radii, n) in [
        ("robot_radius_m", &h.robot_radius_m, robots),
        ("obstacle_radius_m", &h.obstacle_radius_m, obstacles),
    ] {
        let values: &[f64] = match radii {
            super::trace::Radii::All(r) => std::slice::from_ref(r),
            super::trace::Radii::Each(v) => v,
        };
        if values.iter().any(|r| !(r.is_finite() && *r >= 0.0)) {
            return bad(format!("`{key}` must be finite and ≥ 0"));
        }
        if let super::trace::Radii::Each(v) = radii
            && v.len() < n
        {
            return bad(format!(
                "`{key}` lists {} radii, a step has {n} items",
                v.len()
            ));
        }
    }
    Ok(())
}

/// The number of elementary tests [`verify`] would make (an upper bound).
fn test_count(trace: &Trace) -> f64 {
    let h = &trace.header;
    let res = h.map.resolution;
    let cells = (h.map.width * h.map.height) as f64;
    let mut total = 0.0;
    for s in &trace.steps {
        let n = s.robots.len() as f64;
        let mut disc_cells = 0.0;
        for i in 0..s.robots.len() {
            let side = 2.0 * h.robot_radius_m.get(i) / res + 2.0;
            disc_cells += (side * side).min(cells);
        }
        total += n * (n + s.obstacles.len() as f64) + disc_cells;
    }
    total
}

/// Verifies a trace (see the module docs).
///
/// Errors if the header's map rows do not match its width and height, if the map or its
/// resolution is outside [`crate::limits`], if a radius is missing, negative or not finite, or
/// if the trace needs more than [`MAX_VERIFY_TESTS`] tests.
pub fn verify(trace: &Trace) -> crate::Result<Verdict> {
    check_header(trace)?;
    let tests = test_count(trace);
    if tests > MAX_VERIFY_TESTS {
        return Err(crate::Error::parse(
            "trace",
            None,
            format!(
                "verifying needs about {tests:.3e} disc tests, more than the limit of {MAX_VERIFY_TESTS:.0e}"
            ),
        ));
    }
    let h = &trace.header;
    let rows: Vec<Vec<bool>> = h
        .map
        .rows
        .iter()
        .map(|r| r.chars().map(|c| c != '.').collect())
        .collect();
    if rows.len() != h.map.height || rows.iter().any(|r| r.len() != h.map.width) {
        return Err(crate::Error::parse(
            "trace",
            Some(1),
            "map rows do not match width × height",
        ));
    }
    let res = h.map.resolution;
    let n = trace.steps.first().map_or(0, |s| s.robots.len());
    let mut out: Vec<RobotVerdict> = (0..n)
        .map(|_| RobotVerdict {
            first_collision_step: None,
            path_length_m: 0.0,
            reached: None,
            deadlocked: false,
        })
        .collect();
    let mut last_active = vec![0usize; n];
    for (k, s) in trace.steps.iter().enumerate() {
        for i in 0..n.min(s.robots.len()) {
            let active = s
                .active
                .as_ref()
                .is_none_or(|a| a.get(i).copied().unwrap_or(true));
            if !active {
                continue;
            }
            last_active[i] = k;
            let p = s.robots[i];
            let r = h.robot_radius_m.get(i);
            if k > 0
                && let Some(q) = trace.steps[k - 1].robots.get(i)
            {
                out[i].path_length_m += (p[0] - q[0]).hypot(p[1] - q[1]);
            }
            let mut hit = disc_hits_map(&rows, res, p[0], p[1], r);
            for (j, o) in s.obstacles.iter().enumerate() {
                hit |= (p[0] - o[0]).hypot(p[1] - o[1]) <= r + h.obstacle_radius_m.get(j);
            }
            for (j, q) in s.robots.iter().enumerate() {
                if j != i {
                    hit |= (p[0] - q[0]).hypot(p[1] - q[1]) <= r + h.robot_radius_m.get(j);
                }
            }
            if hit && out[i].first_collision_step.is_none() {
                out[i].first_collision_step = Some(k);
            }
        }
    }
    if let Some(tol) = h.goal_tolerance_m {
        for i in 0..n.min(h.goals.len()) {
            let p = trace.steps[last_active[i]].robots[i];
            let g = h.goals[i];
            out[i].reached = Some(
                out[i].first_collision_step.is_none() && (p[0] - g[0]).hypot(p[1] - g[1]) <= tol,
            );
        }
    }
    let window = (10.0 / h.dt_s.max(1e-9)).round() as usize;
    for (i, v) in out.iter_mut().enumerate() {
        v.deadlocked = deadlocked(trace, i, last_active[i], window)
            && v.first_collision_step.is_none()
            && v.reached != Some(true);
    }
    Ok(Verdict {
        robots: out,
        steps: trace.steps.len(),
    })
}

/// Whether robot `i`, active to the last step (`last`), spent its last `window` steps within
/// 5 cm of its last position without a `holding` flag.
fn deadlocked(trace: &Trace, i: usize, last: usize, window: usize) -> bool {
    if last + 1 != trace.steps.len() || last < window {
        return false;
    }
    let p = trace.steps[last].robots[i];
    trace.steps[last - window..=last].iter().all(|s| {
        // a step without robot `i` (a ragged trace) breaks the stay
        let Some(q) = s.robots.get(i).copied() else {
            return false;
        };
        let held = s
            .holding
            .as_ref()
            .is_some_and(|h| h.get(i).copied().unwrap_or(false));
        !held && (p[0] - q[0]).hypot(p[1] - q[1]) < 0.05
    })
}
