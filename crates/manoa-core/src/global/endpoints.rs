//! Request validation and the links between the start/goal points and the cell graph.

use super::PlanRequest;
use crate::error::{Error, Result, fmt_num};
use crate::geom::{self, Point};
use crate::grid::GridMap;

/// A validated request in grid units, with the cells the start and goal link to.
#[derive(Debug, Clone)]
pub struct Endpoints {
    /// Start point, grid units.
    pub start: Point,
    /// Goal point, grid units.
    pub goal: Point,
    /// Clearance, grid units.
    pub d: f64,
    /// Cells `(i, j)` the start links to, with the link length (grid units).
    pub start_cells: Vec<((usize, usize), f64)>,
    /// Cells `(i, j)` linked to the goal, with the link length (grid units).
    pub goal_cells: Vec<((usize, usize), f64)>,
}

/// Validates `req` on `map` and computes the start/goal links.
///
/// Errors: a clearance that is negative, NaN or infinite ([`Error::InvalidParameter`] naming
/// `clearance`); a start or goal that is not finite, outside the map, inside a blocked cell or
/// closer than the clearance to an obstacle or the border ([`Error::InvalidPoint`] naming
/// `start` / `goal` with its coordinates).
///
/// A point at a free cell's centre links to that cell only. Otherwise, with clearance 0, it
/// links to the free cells whose closure contains it; with a clearance, to the free cells of
/// the 3 × 3 block around it whose centre it reaches keeping the clearance.
///
/// ```
/// use manoa_core::{GridMap, global::{validate_request, PlanRequest}};
/// let m = GridMap::from_ascii(&["..", ".#"]).unwrap();
/// let e = validate_request(&m, &PlanRequest::new((0.5, 1.5), (1.0, 1.0), 0.0)).unwrap();
/// assert_eq!(e.start_cells, vec![((0, 1), 0.0)]);
/// assert_eq!(e.goal_cells.len(), 3); // the three free cells around the corner (1, 1)
/// let err = validate_request(&m, &PlanRequest::new((1.5, 0.5), (0.5, 0.5), 0.0)).unwrap_err();
/// assert!(err.to_string().starts_with("start (1.5, 0.5)"));
/// ```
pub fn validate_request(map: &GridMap, req: &PlanRequest) -> Result<Endpoints> {
    let c = req.clearance_m;
    if !(c.is_finite() && c >= 0.0) {
        return Err(Error::param(
            "clearance",
            c,
            "must be a finite number ≥ 0 (metres)",
        ));
    }
    let d = c / map.resolution_m();
    let start = check_point(map, "start", req.start, c, d)?;
    let goal = check_point(map, "goal", req.goal, c, d)?;
    Ok(Endpoints {
        start,
        goal,
        d,
        start_cells: links(map, start, d),
        goal_cells: links(map, goal, d),
    })
}

fn check_point(map: &GridMap, name: &str, p: (f64, f64), c: f64, d: f64) -> Result<Point> {
    let bad = |reason: String| Error::InvalidPoint {
        name: name.to_string(),
        x: p.0,
        y: p.1,
        reason,
    };
    if !(p.0.is_finite() && p.1.is_finite()) {
        return Err(bad("coordinates must be finite".into()));
    }
    if !map.contains_world(p.0, p.1) {
        let (w, h) = map.size_m();
        return Err(bad(format!(
            "outside the map [0, {}] × [0, {}] m",
            fmt_num(w),
            fmt_num(h)
        )));
    }
    let g = map.to_grid(p.0, p.1);
    if !geom::point_in_free_space(map, g) {
        return Err(bad("inside a blocked cell".into()));
    }
    if d > 0.0 && !geom::point_clear(map, g, d) {
        let have = map.clearance_m(p.0, p.1);
        return Err(bad(format!(
            "clearance {} m is less than the required {} m",
            fmt_num(have),
            fmt_num(c)
        )));
    }
    Ok(g)
}

fn links(map: &GridMap, p: Point, d: f64) -> Vec<((usize, usize), f64)> {
    let (fx, fy) = (p.0.floor(), p.1.floor());
    if p.0 - fx == 0.5 && p.1 - fy == 0.5 && !map.is_blocked(fx as i64, fy as i64) {
        return vec![((fx as usize, fy as usize), 0.0)];
    }
    let mut out = Vec::new();
    let (ci, cj) = (fx as i64, fy as i64);
    for j in cj - 1..=cj + 1 {
        for i in ci - 1..=ci + 1 {
            if map.is_blocked(i, j) {
                continue;
            }
            let c = (i as f64 + 0.5, j as f64 + 0.5);
            let touches = p.0 >= i as f64
                && p.0 <= (i + 1) as f64
                && p.1 >= j as f64
                && p.1 <= (j + 1) as f64;
            let ok = if d == 0.0 {
                touches && geom::segment_valid(map, p, c)
            } else {
                geom::segment_clear(map, p, c, d)
            };
            if ok {
                out.push(((i as usize, j as usize), (c.0 - p.0).hypot(c.1 - p.1)));
            }
        }
    }
    out
}
