//! The taut path in a path's channel (ours, option `taut` of `theta`): Lazy Theta* over the
//! rectangle mesh can bend at free mesh nodes, away from every obstacle corner, where a line of
//! sight from an ancestor failed (on Nav2's warehouse it came out up to 5 % above the optimum and
//! longer than `astar`). The shortest path through the same rectangles — the channel the path
//! crosses, with the pieces it crosses as portals — bends only at portal ends, and is never
//! longer: the funnel algorithm (Lee & Preparata 1984; in the "simple stupid" form of Mononen)
//! finds it in one pass over the portals.
//!
//! The channel is read by walking each segment through the mesh; a segment that leaves its
//! rectangle through a point where two rectangles only touch (a bend at an obstacle corner)
//! gives a portal of that point alone. Anything the walk cannot place, a result longer than the
//! input, or a segment of the result that fails the exact line of sight
//! ([`super::theta_sight::mesh_sight`]) leaves the input path as it was.

use super::theta_sight::mesh_sight;
use crate::geom::{Point, polyline_length};
use crate::grid::GridMap;
use crate::grid::mesh::RectMesh;

/// The taut path through the channel of `pts` (grid units, clearance 0), or `None` when it
/// cannot be placed or would not be shorter.
pub(crate) fn taut(map: &GridMap, mesh: &RectMesh, pts: &[Point]) -> Option<Vec<Point>> {
    if pts.len() < 3 {
        return None;
    }
    let portals = channel(map, mesh, pts)?;
    let out = funnel(&portals);
    let (before, after) = (polyline_length(pts), polyline_length(&out));
    if after.is_nan() || after >= before - 1e-12 {
        return None;
    }
    if out.windows(2).all(|s| mesh_sight(map, mesh, s[0], s[1])) {
        Some(out)
    } else {
        None
    }
}

/// The rectangle holding the point just after `a` on the way to `b` (a point may lie on a side).
fn rect_after(map: &GridMap, mesh: &RectMesh, a: Point, b: Point) -> Option<u32> {
    let d = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
    if d == 0.0 {
        return None;
    }
    let e = 1e-7 / d;
    let m = (a.0 + (b.0 - a.0) * e, a.1 + (b.1 - a.1) * e);
    let (i, j) = (m.0.floor(), m.1.floor());
    if i < 0.0 || j < 0.0 || i >= map.width() as f64 || j >= map.height() as f64 {
        return None;
    }
    mesh.rect_of(i as usize, j as usize)
}

/// The portal from rectangle `from` into `to` at point `p` on their shared line: the shared
/// piece holding `p`, or `p` alone when they only touch there. Oriented `(left, right)` as seen
/// moving from `from` into `to`.
fn portal(mesh: &RectMesh, from: u32, to: u32, p: Point) -> Option<(Point, Point)> {
    let (a, b) = (mesh.rects[from as usize], mesh.rects[to as usize]);
    let up = if a.y1 == b.y0 {
        true
    } else if a.y0 == b.y1 {
        false
    } else {
        return Some((p, p)); // touching at a point (a corner), not along a line
    };
    let pieces = if up {
        mesh.top(from)
    } else {
        mesh.bottom(from)
    };
    let y = if up { a.y1 } else { a.y0 } as f64;
    match pieces
        .iter()
        .find(|q| q.next == to && q.x0 as f64 <= p.0 + 1e-9 && p.0 <= q.x1 as f64 + 1e-9)
    {
        Some(q) => {
            let (l, r) = ((q.x0 as f64, y), (q.x1 as f64, y));
            Some(if up { (l, r) } else { (r, l) })
        }
        None if (p.1 - y).abs() < 1e-9 => Some((p, p)),
        None => None,
    }
}

/// The portals `pts` crosses, start and goal as portals of one point at the ends.
fn channel(map: &GridMap, mesh: &RectMesh, pts: &[Point]) -> Option<Vec<(Point, Point)>> {
    let mut out = vec![(pts[0], pts[0])];
    let mut cur = rect_after(map, mesh, pts[0], pts[1])?;
    for s in pts.windows(2) {
        let (a, b) = (s[0], s[1]);
        let start = rect_after(map, mesh, a, b)?;
        if start != cur {
            out.push(portal(mesh, cur, start, a)?);
            cur = start;
        }
        if a.1 == b.1 {
            // along a row: within the rectangle or on a line between two (no line crossed)
            continue;
        }
        let up = b.1 > a.1;
        for _ in 0..mesh.rects.len() {
            let r = mesh.rects[cur as usize];
            let y = if up { r.y1 } else { r.y0 } as f64;
            if (up && b.1 <= y) || (!up && b.1 >= y) {
                break; // b inside the rectangle or on its far side
            }
            let t = (y - a.1) / (b.1 - a.1);
            let x = a.0 + (b.0 - a.0) * t;
            let next = rect_after(map, mesh, (x, y), b)?;
            out.push(portal(mesh, cur, next, (x, y))?);
            cur = next;
        }
    }
    let g = *pts.last()?;
    out.push((g, g));
    Some(out)
}

/// Twice the signed area of triangle `a b c` (> 0: `c` left of `a → b`).
#[inline]
fn cross(a: Point, b: Point, c: Point) -> f64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// The funnel algorithm over `portals` (`(left, right)` each, the first and last the start and
/// goal): the shortest path through them.
fn funnel(portals: &[(Point, Point)]) -> Vec<Point> {
    let start = portals[0].0;
    let mut path = vec![start];
    let (mut apex, mut left, mut right) = (start, start, start);
    let (mut left_i, mut right_i) = (0usize, 0usize);
    let mut i = 1;
    while i < portals.len() {
        let (pl, pr) = portals[i];
        // the right side: tighten, or the left side crosses it and becomes a corner
        if cross(apex, right, pr) >= 0.0 {
            if apex == right || cross(apex, left, pr) < 0.0 {
                right = pr;
                right_i = i;
            } else {
                path.push(left);
                apex = left;
                right = apex;
                right_i = left_i;
                i = left_i + 1;
                continue;
            }
        }
        // the left side, the same way
        if cross(apex, left, pl) <= 0.0 {
            if apex == left || cross(apex, right, pl) > 0.0 {
                left = pl;
                left_i = i;
            } else {
                path.push(right);
                apex = right;
                left = apex;
                left_i = right_i;
                i = right_i + 1;
                continue;
            }
        }
        i += 1;
    }
    let goal = portals[portals.len() - 1].0;
    if path.last() != Some(&goal) {
        path.push(goal);
    }
    path.dedup();
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_funnel_pulls_a_detour_tight_round_a_corner() {
        // a wall of cells x 0..3 in row y 2; from (1, 0.5) to (1, 4.5) round its right end:
        // the taut path bends at the end's corners (3, 2) and (3, 3)
        let m = GridMap::from_ascii(&[".....", ".....", "###..", ".....", "....."]).unwrap();
        let mesh = m.rect_mesh();
        let detour = [(1.0, 0.5), (4.5, 1.0), (4.5, 4.0), (1.0, 4.5)];
        let t = taut(&m, mesh, &detour).expect("a shorter path");
        assert_eq!(t.first(), Some(&(1.0, 0.5)));
        assert_eq!(t.last(), Some(&(1.0, 4.5)));
        assert!(t.contains(&(3.0, 2.0)) && t.contains(&(3.0, 3.0)), "{t:?}");
        assert!(polyline_length(&t) < polyline_length(&detour));
    }
}
