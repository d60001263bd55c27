//! Safe-interval path planning (SIPP; Phillips & Likhachev 2011, the single-robot search of
//! Andreychuk & Yakovlev 2018's prioritized planner) for one disc robot on the lattice, among
//! the reserved timed paths of the robots planned before it.
//!
//! A search state is a lattice point and one of its *safe intervals* (a maximal time interval
//! in which no reserved disc comes within the pair's gap of the point); its cost is the
//! earliest arrival time. From a state the robot may wait (within the interval) and then take
//! one move at the planning speed; the earliest departure whose move meets no reserved disc
//! (tried every [`DEPART_STEP_S`]) gives the arrival in each safe interval of the neighbour.
//! The robot's exact start and goal are two extra nodes joined to the lattice points near them.
//! The goal counts only in a safe interval that never ends (the robot stays there); so does
//! any lattice point within `goal_radius_m` of the goal (the simulator's arrival tolerance:
//! a robot stops where it arrives, and that is where it stays). The heuristic is the static
//! lattice distance to the goal, less `goal_radius_m`, at the planning speed.

use super::lattice::Lattice;
use super::reservation::{KeptIntervals, Piece, Reservations, TimedPath, near_conflicts};
use crate::grid::GridMap;
use crate::local::context::dist;
use std::cmp::Ordering;
use std::collections::{BTreeMap, BinaryHeap};

/// Departure times are tried this far apart when a move meets a reserved disc, s.
pub const DEPART_STEP_S: f64 = 0.1;

/// The departures of one move whose nearby pieces are gathered at once, s (speed only: every
/// departure is tested against every piece that exists while it runs).
const GATHER_S: f64 = 2.0;

/// One visit of a node on a planned path: where, when the robot arrives, when it leaves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Waypoint {
    /// Position, m.
    pub position: [f64; 2],
    /// Arrival time, s.
    pub arrive_s: f64,
    /// Departure time, s (`∞` at the goal).
    pub depart_s: f64,
}

/// What one search needs.
#[derive(Debug, Clone, Copy)]
pub struct Query<'a> {
    /// The static map (for the start and goal joins).
    pub map: &'a GridMap,
    /// The lattice of the robot's clearance.
    pub lattice: &'a Lattice,
    /// The clearance its centre keeps from blocked cells, m.
    pub clearance_m: f64,
    /// Start position, m.
    pub start: [f64; 2],
    /// Goal position, m.
    pub goal: [f64; 2],
    /// Planning speed, m/s.
    pub speed_mps: f64,
    /// Latest arrival considered, s.
    pub max_time_s: f64,
    /// Most states expanded before the search gives up.
    pub max_expansions: usize,
    /// Earliest departure from the start, s (a delayed departure, see [`super::schedule`]).
    pub depart_after_s: f64,
    /// A lattice point this close to the goal ends the path too, m.
    pub goal_radius_m: f64,
}

/// Why a search found no timed path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Failure {
    /// The start or goal joins no lattice point.
    Unattached,
    /// No timed path within the time limit (or the expansion limit).
    NoPath,
}

#[derive(Debug, Clone, Copy)]
struct State {
    node: usize,
    interval: usize,
    arrive_s: f64,
    /// Departure from the parent, s.
    depart_parent_s: f64,
    parent: usize,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Open(f64, f64, usize);

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0)
            .then(o.1.total_cmp(&self.1))
            .then(o.2.cmp(&self.2))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

/// Join radius of the start and goal to the lattice, in steps (1.5: the nearest few points).
const JOIN_STEPS: f64 = 1.5;

/// Searches the earliest-arrival timed path of `q` among `res` (`gap(piece)`: the pair's gap,
/// ≤ 0 to ignore a piece); returns its waypoints (start first, goal last).
pub fn plan(
    q: &Query<'_>,
    res: &mut Reservations,
    gap: &dyn Fn(&Piece) -> f64,
) -> Result<Vec<Waypoint>, Failure> {
    plan_kept(q, res, gap, None)
}

/// [`plan`], with the lattice points' safe intervals read through `kept` and the gaps by
/// owner beside it, which the moves' tests read too ([`Reservations::safe_intervals_kept`],
/// [`Reservations::near_move_by`], whose promises about the gaps the caller keeps); the same
/// path.
pub fn plan_kept(
    q: &Query<'_>,
    res: &mut Reservations,
    gap: &dyn Fn(&Piece) -> f64,
    mut kept: Option<(&mut KeptIntervals, &[f64])>,
) -> Result<Vec<Waypoint>, Failure> {
    let lat = q.lattice;
    let n = lat.len();
    let (start, goal) = (n, n + 1);
    let join = |p: [f64; 2]| {
        let c = q.clearance_m.min(q.map.clearance_m(p[0], p[1]));
        let mut r = JOIN_STEPS * lat.step_m;
        loop {
            let a = lat.attach(q.map, p, r, c);
            if !a.is_empty() || r > 4.0 * lat.step_m {
                return a;
            }
            r += lat.step_m;
        }
    };
    let start_join = join(q.start);
    let goal_join = join(q.goal);
    let direct = dist(q.start, q.goal) <= JOIN_STEPS * lat.step_m
        && super::lattice::segment_clear(
            q.map,
            q.start,
            q.goal,
            q.clearance_m
                .min(q.map.clearance_m(q.start[0], q.start[1]))
                .min(q.map.clearance_m(q.goal[0], q.goal[1])),
        );
    if (start_join.is_empty() || goal_join.is_empty()) && !direct {
        return Err(Failure::Unattached);
    }
    let goal_links: BTreeMap<usize, f64> = goal_join.iter().copied().collect();
    let h_dist = lat.distances_cached(&goal_join);
    let v = q.speed_mps.max(1e-6);
    let pos = |u: usize| -> [f64; 2] {
        if u == start {
            q.start
        } else if u == goal {
            q.goal
        } else {
            lat.point(u)
        }
    };
    let h = |u: usize| -> f64 {
        if u == goal {
            0.0
        } else if u == start {
            start_join.iter().map(|&(p, d)| d + h_dist[p]).fold(
                if direct {
                    dist(q.start, q.goal)
                } else {
                    f64::INFINITY
                },
                f64::min,
            ) / v
        } else {
            (h_dist[u] - q.goal_radius_m).max(0.0) / v
        }
    };
    let ends = |u: usize| u == goal || (u < n && dist(lat.point(u), q.goal) <= q.goal_radius_m);
    // each node's safe intervals, computed on first use (borrowed, not cloned, by each use)
    let mut intervals: Vec<Option<Vec<(f64, f64)>>> = vec![None; n + 2];
    fn safe<'a>(
        intervals: &'a mut [Option<Vec<(f64, f64)>>],
        kept: &mut Option<(&mut KeptIntervals, &[f64])>,
        u: usize,
        res: &mut Reservations,
        at: [f64; 2],
        gap: &dyn Fn(&Piece) -> f64,
    ) -> &'a [(f64, f64)] {
        // the start and the goal (the last two nodes) are the robot's own
        let lattice_point = u + 2 < intervals.len();
        intervals[u].get_or_insert_with(|| match kept {
            Some((k, row)) if lattice_point => res.safe_intervals_kept(k, u, at, gap, row),
            _ => res.safe_intervals(at, gap),
        })
    }
    let s0 = safe(&mut intervals, &mut kept, start, res, pos(start), gap);
    if s0.first().is_none_or(|iv| iv.0 > 0.0) {
        return Err(Failure::NoPath); // a reserved disc covers the start now
    }
    let mut states = vec![State {
        node: start,
        interval: 0,
        arrive_s: 0.0,
        depart_parent_s: 0.0,
        parent: usize::MAX,
    }];
    // best arrival per (node, interval)
    let mut best: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n + 2];
    // the pieces an edge's moves may meet, gathered once for its departure times
    let mut near: Vec<(Piece, f64)> = Vec::new();
    let get = |b: &Vec<Vec<(usize, f64)>>, u: usize, k: usize| {
        b[u].iter().find(|e| e.0 == k).map(|e| e.1)
    };
    best[start].push((0, 0.0));
    let mut open = BinaryHeap::new();
    open.push(Open(h(start), 0.0, 0));
    let mut expansions = 0;
    let mut succ: Vec<(usize, f64)> = Vec::new();
    while let Some(Open(_, g, si)) = open.pop() {
        let s = states[si];
        if get(&best, s.node, s.interval).is_some_and(|b| b < g) {
            continue;
        }
        if ends(s.node)
            && safe(&mut intervals, &mut kept, s.node, res, pos(s.node), gap)[s.interval]
                .1
                .is_infinite()
        {
            return Ok(unwind(&states, si, &pos));
        }
        expansions += 1;
        if expansions > q.max_expansions {
            break;
        }
        let here = safe(&mut intervals, &mut kept, s.node, res, pos(s.node), gap)[s.interval];
        succ.clear();
        if s.node == start {
            succ.extend(start_join.iter().copied());
            if direct {
                succ.push((goal, dist(q.start, q.goal)));
            }
        } else {
            succ.extend(lat.moves_from(s.node));
            if let Some(&d) = goal_links.get(&s.node) {
                succ.push((goal, d));
            }
        }
        for &(u, len) in &succ {
            let tau = len / v;
            let a = pos(s.node);
            let b = pos(u);
            for (k, &(lo, hi)) in safe(&mut intervals, &mut kept, u, res, b, gap)
                .iter()
                .enumerate()
            {
                if u == goal && hi.is_finite() {
                    continue;
                }
                let mut t = s.arrive_s.max(lo - tau);
                if s.node == start {
                    t = t.max(q.depart_after_s);
                }
                if t > here.1 || t + tau >= hi {
                    if lo - tau > here.1 {
                        break; // later intervals start later still
                    }
                    continue;
                }
                let latest = here.1.min(hi - tau);
                let limit = latest.min(res.settled_s + tau + DEPART_STEP_S);
                let mut found = None;
                // the pieces near the move are gathered for the departures up to `gathered`
                // (a window of GATHER_S at a time: most moves leave at the first departure
                // tried, and a wait long enough reads what it needs)
                let mut gathered = f64::NEG_INFINITY;
                loop {
                    if t > gathered {
                        gathered = (t + GATHER_S).min(latest.max(t));
                        let row = kept.as_ref().map(|k| k.1);
                        res.near_move_by(a, b, (t, gathered + tau), gap, row, &mut near);
                    }
                    if !near_conflicts(&near, a, b, t, t + tau) {
                        found = Some(t);
                        break;
                    }
                    t += DEPART_STEP_S;
                    if t > limit || t >= latest {
                        break;
                    }
                }
                let Some(t) = found else { continue };
                let arrive = t + tau;
                if arrive > q.max_time_s {
                    continue;
                }
                if get(&best, u, k).is_some_and(|b| b <= arrive) {
                    continue;
                }
                match best[u].iter_mut().find(|e| e.0 == k) {
                    Some(e) => e.1 = arrive,
                    None => best[u].push((k, arrive)),
                }
                states.push(State {
                    node: u,
                    interval: k,
                    arrive_s: arrive,
                    depart_parent_s: t,
                    parent: si,
                });
                let f = arrive + h(u);
                if f.is_finite() {
                    open.push(Open(f, arrive, states.len() - 1));
                }
            }
        }
    }
    Err(Failure::NoPath)
}

/// The waypoints from the start to state `si`.
fn unwind(states: &[State], si: usize, pos: &dyn Fn(usize) -> [f64; 2]) -> Vec<Waypoint> {
    let mut chain = Vec::new();
    let mut k = si;
    while k != usize::MAX {
        chain.push(k);
        k = states[k].parent;
    }
    chain.reverse();
    let mut out: Vec<Waypoint> = Vec::with_capacity(chain.len());
    for (idx, &k) in chain.iter().enumerate() {
        let s = states[k];
        let depart = chain
            .get(idx + 1)
            .map_or(f64::INFINITY, |&n| states[n].depart_parent_s);
        out.push(Waypoint {
            position: pos(s.node),
            arrive_s: s.arrive_s,
            depart_s: depart,
        });
    }
    out
}

/// The timed path of a list of waypoints (a wait is two points at one position).
pub fn timed_path(w: &[Waypoint]) -> TimedPath {
    let mut points = Vec::with_capacity(w.len() * 2);
    let mut times = Vec::with_capacity(w.len() * 2);
    for p in w {
        points.push(p.position);
        times.push(p.arrive_s);
        if p.depart_s.is_finite() && p.depart_s > p.arrive_s {
            points.push(p.position);
            times.push(p.depart_s);
        }
    }
    TimedPath {
        points,
        times_s: times,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn open_map() -> GridMap {
        GridMap::new(20, 10, 0.5).unwrap()
    }

    /// From (1, 2.5) to (9, 2.5) at 0.5 m/s, clearance 0.5 m.
    fn query<'a>(map: &'a GridMap, lat: &'a Lattice) -> Query<'a> {
        Query {
            map,
            lattice: lat,
            clearance_m: 0.5,
            start: [1.0, 2.5],
            goal: [9.0, 2.5],
            speed_mps: 0.5,
            max_time_s: 100.0,
            max_expansions: 100_000,
            depart_after_s: 0.0,
            goal_radius_m: 0.0,
        }
    }

    #[test]
    fn without_reservations_the_path_is_straight_and_on_time() {
        let map = open_map();
        let lat = Lattice::new(&map, 0.15, 0.5);
        let q = query(&map, &lat);
        let mut res = Reservations::new(10.0, 5.0, 1.0);
        let w = plan(&q, &mut res, &|_| 1.0).unwrap();
        let last = w.last().unwrap();
        assert_eq!(last.position, [9.0, 2.5]);
        assert!((last.arrive_s - 16.0).abs() < 0.2, "{}", last.arrive_s);
    }

    #[test]
    fn a_crossing_robot_makes_the_second_wait_or_detour_without_conflict() {
        let map = open_map();
        let lat = Lattice::new(&map, 0.15, 0.5);
        let mut res = Reservations::new(10.0, 5.0, 1.0);
        // the first robot crosses x = 5 downwards at t ≈ 8 s
        let first = TimedPath {
            points: vec![[5.0, 4.5], [5.0, 0.5]],
            times_s: vec![6.0, 10.0],
        };
        let mut pieces = vec![Piece {
            p0: [5.0, 4.5],
            p1: [5.0, 4.5],
            t0_s: 0.0,
            t1_s: 6.0,
            owner: 0,
            start_hold: false,
        }];
        pieces.extend(first.pieces(0));
        for p in pieces {
            res.add(p);
        }
        let q = query(&map, &lat);
        let w = plan(&q, &mut res, &|_| 1.0).unwrap();
        let tp = timed_path(&w);
        // sampled every 0.05 s, the two stay at least the gap apart
        let mut t = 0.0;
        while t < tp.end_s() + 1.0 {
            let a = tp.at(t);
            let b = if t < 6.0 { [5.0, 4.5] } else { first.at(t) };
            assert!(dist(a, b) >= 0.99, "t = {t}: {a:?} {b:?}");
            t += 0.05;
        }
        assert!(tp.end_s() > 16.0 && tp.end_s() < 30.0, "{}", tp.end_s());
    }
}
