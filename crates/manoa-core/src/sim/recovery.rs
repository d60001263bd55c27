//! Frozen robots: stuck detection and the recovery the stack does by itself (ours, beyond the
//! paper; issue 11 "no frozen robot").
//!
//! **Stuck.** A running robot that is not holding for a named reason (a secondary departure of
//! [`super::coordination`] — its hold or its keep-out row — for at most `max_wait_s` without a
//! break, since the robot it waits for may be stuck itself; or a recovery wait, below) and whose
//! every logged position of the last `window_s` (10 s) lies within `min_motion_m` (5 cm) of its
//! position now. A run that ends at the time limit with a stuck robot gives it the status
//! `deadlock`, not `timeout`.
//!
//! **Recovery**, simplest first, on the grid around the robot (8-connected Dijkstra over the
//! cells whose centre keeps the robot's radius plus 2 cm from the static obstacles, up to
//! `search_radius_m` of path):
//! * *Blocked by robots that outrank it* (the coordination's rank, else the shorter remaining
//!   guide, ties by index) or by moving obstacles only: it **yields into free space** — it
//!   drives (by its own local planner, the route's key nodes as a temporary guide) to the
//!   nearest reachable cell at least `margin_m` clear of every blocker's disc and of every
//!   blocking robot's remaining guide (or, if none is, the cell farthest from them: it backs
//!   out), then waits there, braking, until no blocking robot has a conflict zone with it
//!   ([`super::coordination::conflict`]) or `max_wait_s` passes, and resumes its guide. A robot
//!   that may reverse (`min_speed_mps < 0`) backs out with reverse speeds when its planner
//!   prefers them.
//! * *Blocked by robots it outranks*: it keeps its guide (it **hands nothing over**: they
//!   yield to it).
//! * *Blocked by a robot that holds for it* (prioritized coordination: the plans' order of
//!   passage gives it the way, but the holding robot stands in it): that robot **backs off**
//!   by a robot's diameter beyond their gap and waits there until it has passed.
//! * *Blocked by nothing that moves* (a local minimum of the local planner among static
//!   obstacles): it **re-plans around** — it drives along the grid route to the reachable cell
//!   nearest its interim goal, then resumes its guide.
//!
//! An escape that lasts more than `max_escape_s` is abandoned. After a recovery the robot is
//! judged afresh (a new `window_s` of history).

use super::coordination::dist_to_polyline;
use crate::grid::GridMap;
use crate::local::GuidePath;
use crate::local::context::dist;
use serde::{Deserialize, Serialize};
use std::collections::{BinaryHeap, VecDeque};

/// Recovery parameters (chosen).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RecoveryParams {
    /// Whether stuck robots recover (false: detection only, for the status `deadlock`).
    pub enabled: bool,
    /// The stuck test's window, s (10).
    pub window_s: f64,
    /// A robot that stayed within this distance over the window is stuck, m (0.05).
    pub min_motion_m: f64,
    /// Another robot or moving obstacle blocks a stuck robot when the gap between their discs
    /// is below this, m (1.0).
    pub blocker_gap_m: f64,
    /// How far (path length on the grid) an escape pose may be, m (4.0).
    pub search_radius_m: f64,
    /// Gap kept by an escape pose from the blockers' discs and guides, m (0.6: the others'
    /// safety distance and room to pass).
    pub margin_m: f64,
    /// An escape pose is reached within this distance, m (0.15).
    pub arrive_tolerance_m: f64,
    /// Longest wait at an escape pose, and longest secondary-departure hold that still counts
    /// as a named reason, s (30).
    pub max_wait_s: f64,
    /// Longest drive to an escape pose, s (20).
    pub max_escape_s: f64,
}

impl Default for RecoveryParams {
    fn default() -> Self {
        RecoveryParams {
            enabled: true,
            window_s: 10.0,
            min_motion_m: 0.05,
            blocker_gap_m: 1.0,
            search_radius_m: 4.0,
            margin_m: 0.6,
            arrive_tolerance_m: 0.15,
            max_wait_s: 30.0,
            max_escape_s: 20.0,
        }
    }
}

/// What a robot is doing about being stuck.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    /// Following its guide.
    Normal,
    /// Driving to an escape pose along a temporary guide; `yield_to` lists the robots it makes
    /// room for (empty: a re-plan around static obstacles).
    Escape {
        /// The temporary guide (the robot's position first, the escape pose last).
        guide: GuidePath,
        /// Robots it yields to.
        yield_to: Vec<usize>,
        /// When the escape started, s.
        since_s: f64,
        /// A back-off to make room for a robot it outranks (then it waits only until that
        /// robot is parked).
        retreat: bool,
    },
    /// Waiting at an escape pose for the robots it yields to.
    Wait {
        /// Robots it yields to.
        yield_to: Vec<usize>,
        /// When the wait started, s.
        since_s: f64,
        /// See [`Mode::Escape`]'s `retreat`.
        retreat: bool,
    },
}

/// One robot's stuck detector and recovery state.
#[derive(Debug, Clone)]
pub struct Recovery {
    /// The positions of the stuck test's window, holds included.
    motion: VecDeque<[f64; 2]>,
    /// Positions logged since the robot last held for a named reason (that one included).
    unheld: usize,
    /// The current mode.
    pub mode: Mode,
    /// Recoveries started (escapes and re-plans).
    pub count: u32,
    /// No recovery starts before this time, s (a full window after the last one ended).
    pub quiet_until_s: f64,
    /// How long a secondary departure has held the robot without a break, s.
    pub held_for_s: f64,
}

impl Default for Recovery {
    fn default() -> Self {
        Recovery {
            motion: VecDeque::new(),
            unheld: 0,
            mode: Mode::Normal,
            count: 0,
            quiet_until_s: 0.0,
            held_for_s: 0.0,
        }
    }
}

impl Recovery {
    /// Logs the position `p` of this step; a robot `held` for a named reason starts a fresh
    /// history. `len` = window steps + 1.
    pub fn observe(&mut self, p: [f64; 2], held: bool, len: usize) {
        self.unheld = if held { 1 } else { self.unheld + 1 };
        self.motion.push_back(p);
        while self.motion.len() > len {
            self.motion.pop_front();
        }
    }

    /// Whether the robot stood within `min_motion_m` over the last `len` positions, holds
    /// included (a robot that holds for a robot that holds in turn does not move).
    pub fn is_still(&self, len: usize, min_motion_m: f64) -> bool {
        let Some(&now) = self.motion.back() else {
            return false;
        };
        self.motion.len() >= len && self.motion.iter().all(|&q| dist(q, now) < min_motion_m)
    }

    /// Whether the last `len` positions, none of them logged before the robot last held for a
    /// named reason, all lie within `min_motion_m` of the newest.
    pub fn is_stuck(&self, len: usize, min_motion_m: f64) -> bool {
        self.unheld >= len && self.is_still(len, min_motion_m)
    }

    /// Whether the robot waits for a named reason (a recovery wait).
    pub fn is_waiting(&self) -> bool {
        matches!(self.mode, Mode::Wait { .. })
    }
}

/// Something that blocks a stuck robot: a disc, and for a robot its remaining guide.
#[derive(Debug, Clone)]
pub struct Blocker {
    /// Centre, m.
    pub position: [f64; 2],
    /// Radius, m.
    pub radius_m: f64,
    /// A robot's remaining guide (its position first); `None` for a moving obstacle.
    pub path: Option<Vec<[f64; 2]>>,
}

/// The gap from a disc of radius `r` at `c` to `b` (and to its guide), m.
fn gap_to(c: [f64; 2], r: f64, b: &Blocker) -> f64 {
    let d = match &b.path {
        Some(p) => dist_to_polyline(c, p).min(dist(c, b.position)),
        None => dist(c, b.position),
    };
    d - r - b.radius_m
}

/// What an escape aims at.
#[derive(Debug, Clone, Copy)]
pub enum Aim<'a> {
    /// Room for these blockers: the nearest pose `margin_m` clear of their discs and guides,
    /// else the one farthest from them.
    Yield(&'a [Blocker]),
    /// Back off: the nearest pose whose gap to every disc of [`EscapeQuery::avoid`] is at least
    /// this, m, else the one farthest from them.
    Retreat(f64),
    /// Progress: the pose nearest this point (the interim goal), at least one cell away.
    Toward([f64; 2]),
}

/// An escape request for one robot.
#[derive(Debug, Clone, Copy)]
pub struct EscapeQuery<'a> {
    /// Where the robot is, m.
    pub position: [f64; 2],
    /// Its radius, m.
    pub radius_m: f64,
    /// The static clearance beyond the radius its local planner keeps (its safety distance),
    /// m: cells closer cost three times as much.
    pub safety_m: f64,
    /// Discs the route keeps clear of (radius + their radius + 5 cm): the robots that block it.
    pub avoid: &'a [Blocker],
    /// What it aims at.
    pub aim: Aim<'a>,
}

/// Dijkstra entry: cost (reversed for the max-heap), cell index.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Entry(f64, usize);

impl Eq for Entry {}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// The smallest gap from a disc of radius `r` at `c` to the blockers (`with_paths`: their
/// guides too), m (∞ without blockers).
fn min_gap(c: [f64; 2], r: f64, bs: &[Blocker], with_paths: bool) -> f64 {
    bs.iter()
        .map(|b| {
            if with_paths {
                gap_to(c, r, b)
            } else {
                dist(c, b.position) - r - b.radius_m
            }
        })
        .fold(f64::INFINITY, f64::min)
}

/// An escape route (see the module docs): the key nodes from the robot's position to the
/// escape pose, or `None` when no reachable pose improves on staying.
pub fn escape_route(
    map: &GridMap,
    q: &EscapeQuery<'_>,
    params: &RecoveryParams,
) -> Option<Vec<[f64; 2]>> {
    let (p, r_m) = (q.position, q.radius_m);
    let res = map.resolution_m();
    let (w, h) = (map.width(), map.height());
    let (si, sj) = map.world_to_cell(p[0], p[1])?;
    let reach = (params.search_radius_m / res).ceil() as usize + 1;
    let (i0, i1) = (si.saturating_sub(reach), (si + reach).min(w - 1));
    let (j0, j1) = (sj.saturating_sub(reach), (sj + reach).min(h - 1));
    let bw = i1 - i0 + 1;
    let idx = |i: usize, j: usize| (j - j0) * bw + (i - i0);
    let n = bw * (j1 - j0 + 1);
    let centre = |k: usize| {
        let (cx, cy) = map.cell_centre(i0 + k % bw, j0 + k / bw);
        [cx, cy]
    };
    // per cell: None blocked for the route, else the cost factor
    let factor: Vec<Option<f64>> = (0..n)
        .map(|k| {
            let c = centre(k);
            let clear = map.clearance_capped_m(c[0], c[1], r_m + q.safety_m + 0.01);
            if clear < r_m + 0.02 || min_gap(c, r_m, q.avoid, false) < 0.05 {
                None
            } else if clear < r_m + q.safety_m {
                Some(3.0)
            } else {
                Some(1.0)
            }
        })
        .collect();
    let mut cost = vec![f64::INFINITY; n];
    let mut parent = vec![usize::MAX; n];
    let s0 = idx(si, sj);
    cost[s0] = 0.0;
    let mut heap = BinaryHeap::from([Entry(0.0, s0)]);
    let mut best: Option<(f64, f64, usize)> = None; // (primary, tie, cell)
    let score = |c: [f64; 2], k_cost: f64| -> Option<(f64, f64)> {
        let (g, need) = match q.aim {
            Aim::Yield(bs) => (min_gap(c, r_m, bs, true), params.margin_m),
            Aim::Retreat(gap) => (min_gap(c, r_m, q.avoid, false), gap),
            Aim::Toward(goal) => return (k_cost >= res * 0.99).then(|| (dist(c, goal), k_cost)),
        };
        Some(if g >= need {
            (k_cost, -g) // the nearest clear pose
        } else {
            (1e9 - g, k_cost) // else the farthest from them
        })
    };
    while let Some(Entry(c0, k)) = heap.pop() {
        if c0 > cost[k] {
            continue;
        }
        if let Some((a, b)) = score(centre(k), c0)
            && best.is_none_or(|(ba, bb, _)| (a, b) < (ba, bb))
        {
            best = Some((a, b, k));
        }
        let (i, j) = ((i0 + k % bw) as i64, (j0 + k / bw) as i64);
        for (di, dj) in [
            (-1i64, 0i64),
            (1, 0),
            (0, -1),
            (0, 1),
            (-1, -1),
            (-1, 1),
            (1, -1),
            (1, 1),
        ] {
            let (ni, nj) = (i + di, j + dj);
            if ni < i0 as i64 || nj < j0 as i64 || ni > i1 as i64 || nj > j1 as i64 {
                continue;
            }
            let at = |a: i64, b: i64| idx(a as usize, b as usize);
            let nk = at(ni, nj);
            let Some(f) = factor[nk] else { continue };
            if di != 0 && dj != 0 && (factor[at(ni, j)].is_none() || factor[at(i, nj)].is_none()) {
                continue;
            }
            let step = if di != 0 && dj != 0 {
                res * std::f64::consts::SQRT_2
            } else {
                res
            };
            let nc = c0 + step * f;
            if nc <= 3.0 * params.search_radius_m && nc < cost[nk] {
                cost[nk] = nc;
                parent[nk] = k;
                heap.push(Entry(nc, nk));
            }
        }
    }
    let (_, _, mut k) = best?;
    if k == s0 {
        return None; // staying is no escape
    }
    let gap_of = |c: [f64; 2]| match q.aim {
        Aim::Yield(bs) => Some((min_gap(c, r_m, bs, true), params.margin_m)),
        Aim::Retreat(gap) => Some((min_gap(c, r_m, q.avoid, false), gap)),
        Aim::Toward(_) => None,
    };
    if let (Some((here, _)), Some((there, need))) = (gap_of(p), gap_of(centre(k)))
        && there < need
        && there <= here + 0.1
    {
        return None; // nowhere better to go
    }
    let mut cells = Vec::new();
    while k != usize::MAX {
        cells.push(centre(k));
        k = parent[k];
    }
    cells.reverse();
    cells[0] = p;
    Some(key_nodes(map, &cells, r_m, q.safety_m))
}

/// Greedy line-of-sight thinning of a cell route: from each kept node, the farthest later
/// node whose straight segment (sampled every half cell) keeps from the static obstacles the
/// robot's radius plus its safety distance — or, where the route itself comes closer, as much
/// as the route's cells between the two nodes keep.
fn key_nodes(map: &GridMap, route: &[[f64; 2]], r_m: f64, safety_m: f64) -> Vec<[f64; 2]> {
    let step = 0.5 * map.resolution_m();
    let cap = r_m + safety_m + 0.01; // only "keeps r + safety?" and smaller values matter
    let clearance: Vec<f64> = route
        .iter()
        .map(|c| map.clearance_capped_m(c[0], c[1], cap))
        .collect();
    let clear = |a: [f64; 2], b: [f64; 2], need: f64| {
        let n = (dist(a, b) / step).ceil().max(1.0) as usize;
        (0..=n).all(|k| {
            let f = k as f64 / n as f64;
            map.clearance_capped_m(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), cap) >= need
        })
    };
    let mut out = vec![route[0]];
    let mut at = 0;
    while at + 1 < route.len() {
        let mut next = at + 1;
        let mut worst = clearance[at + 1];
        let mut best = at + 1;
        for (k, &c) in clearance.iter().enumerate().skip(at + 2) {
            worst = worst.min(c);
            let need = (r_m + safety_m).min(worst - 0.01).max(r_m);
            if clear(route[at], route[k], need) {
                best = k;
            } else if k > best + 8 {
                break; // far past the last visible node
            }
        }
        next = next.max(best);
        out.push(route[next]);
        at = next;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_still_history_is_stuck_and_a_hold_resets_it() {
        let mut r = Recovery::default();
        for k in 0..101 {
            r.observe([1.0 + 1e-4 * k as f64, 1.0], false, 101);
        }
        assert!(r.is_stuck(101, 0.05));
        r.observe([1.0, 1.0], true, 101);
        assert!(!r.is_stuck(101, 0.05));
        let mut m = Recovery::default();
        for k in 0..101 {
            m.observe([0.01 * k as f64, 1.0], false, 101);
        }
        assert!(!m.is_stuck(101, 0.05)); // moved 1 m
    }

    #[test]
    fn a_yielding_robot_escapes_into_the_bay() {
        // a 1.4 m corridor (rows 0–6 of 0.2 m cells) with a 2 m × 1.4 m bay above x ∈ [5, 7]
        let rows: Vec<String> = (0..14)
            .map(|jt| {
                let j = 13 - jt;
                (0..60)
                    .map(|i| {
                        if j < 7 || (25..35).contains(&i) {
                            '.'
                        } else {
                            '@'
                        }
                    })
                    .collect()
            })
            .collect();
        let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
        let mut map = GridMap::from_ascii(&refs).unwrap();
        map.set_resolution_m(0.2).unwrap();
        let other = Blocker {
            position: [5.6, 0.7],
            radius_m: 0.3,
            path: Some(vec![[5.6, 0.7], [11.2, 0.7]]),
        };
        let blockers = std::slice::from_ref(&other);
        let q = EscapeQuery {
            position: [6.4, 0.7],
            radius_m: 0.3,
            safety_m: 0.2,
            avoid: blockers,
            aim: Aim::Yield(blockers),
        };
        let route = escape_route(&map, &q, &RecoveryParams::default()).unwrap();
        let end = *route.last().unwrap();
        assert!(end[1] > 1.4 && (5.0..7.0).contains(&end[0]), "{route:?}");
        assert!(gap_to(end, 0.3, &other) >= 0.6);
    }
}
