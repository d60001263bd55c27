//! Prioritized planning in space–time (Andreychuk & Yakovlev 2018; the authors' AA-SIPP-m):
//! robots in priority order each plan a timed path ([`super::sipp`]) that avoids the timed
//! paths of the robots before them, with their two techniques:
//!
//! - **start reservation**: the start disc of every robot not planned yet is reserved from
//!   time 0 for `start_reserve_s`, so that earlier robots do not plan through robots that have
//!   not left;
//! - **re-scheduling**: a robot that finds no timed path moves to the top of the order and all
//!   are planned again, at most `max_reschedules` times (an order tried before ends it); the
//!   attempt that planned the most robots is kept, and a robot left without a timed path
//!   drives on its global guide, reactively. An attempt stops as soon as its failures leave it
//!   unable to plan more robots than the kept one (what it would plan after that decides
//!   nothing: the next attempt needs only its first failure), which gives the same schedule.
//! - **delayed departures** (ours): when the failing robot has been at the top before (a
//!   symmetric conflict, e.g. two robots head-on in a corridor whose bay neither can reach
//!   before the other passes it), the robots ahead of it in the order instead leave their
//!   starts `delay_step_s` later than in the last attempt, giving it time to get out of the
//!   way. Attempts that repeat an (order, delays) pair end this phase.
//! - **random restarts** (ours): if that phase ends without a timed path for every robot, up
//!   to `random_restarts` attempts with a random order and random departure delays (multiples
//!   of `delay_step_s`, at most 8) follow, from a generator seeded by the robot count (the
//!   same scenario gives the same schedule).
//!
//! **Gap** of a pair (chosen): the sum of the radii plus `margin_m`; for two robots whose
//! starts (or goals) are closer than that, slightly less than that distance (else neither could
//! stand at its start, or reach its goal).

use super::lattice::Lattice;
use super::reservation::{KeptIntervals, Piece, Reservations, TimedPath};
use super::sipp::{self, Query, Waypoint, timed_path};
use crate::grid::GridMap;
use crate::local::context::dist;
use rand::RngExt;
use rand::seq::SliceRandom;
use std::collections::{BTreeMap, BTreeSet};

/// A robot to plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Agent {
    /// Start position, m.
    pub start: [f64; 2],
    /// Goal position, m.
    pub goal: [f64; 2],
    /// Disc radius, m.
    pub radius_m: f64,
    /// Clearance its centre keeps from blocked cells, m (radius plus safety distance).
    pub clearance_m: f64,
    /// Planning speed, m/s.
    pub speed_mps: f64,
    /// A timed path may end this close to the goal, m (see [`super::sipp::Query`]).
    pub goal_radius_m: f64,
}

/// Parameters of the prioritized planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScheduleParams {
    /// Extra gap between two robots' discs, m.
    pub margin_m: f64,
    /// How long the start of a robot not planned yet is reserved, s.
    pub start_reserve_s: f64,
    /// Most re-schedulings.
    pub max_reschedules: usize,
    /// Target lattice step, m (see [`super::lattice::step_for`]).
    pub lattice_m: f64,
    /// Latest arrival considered, s.
    pub max_time_s: f64,
    /// Most states one search expands.
    pub max_expansions: usize,
    /// Added to the departure delay of the robots ahead of a failing robot, s.
    pub delay_step_s: f64,
    /// Random restarts after the re-scheduling (see the module docs).
    pub random_restarts: usize,
}

/// One robot's timed plan.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The node visits, start first.
    pub waypoints: Vec<Waypoint>,
    /// The same as a timed path.
    pub path: TimedPath,
}

/// The result of prioritized planning.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    /// The priority order of the kept attempt (robot indices, highest first).
    pub order: Vec<usize>,
    /// Each robot's timed plan (`None`: no timed path in the kept attempt).
    pub plans: Vec<Option<Plan>>,
    /// Re-schedulings done.
    pub reschedules: usize,
    /// Random restarts done.
    pub restarts: usize,
    /// Each robot's departure delay in the kept attempt, s.
    pub delays_s: Vec<f64>,
    /// The pair gaps used, m (`gaps[i][j]`).
    pub gaps: Vec<Vec<f64>>,
}

/// The gap of every pair (see the module docs).
pub fn pair_gaps(agents: &[Agent], margin_m: f64) -> Vec<Vec<f64>> {
    let n = agents.len();
    let mut g = vec![vec![0.0; n]; n];
    for i in 0..n {
        for j in 0..n {
            if i == j {
                continue;
            }
            let (a, b) = (&agents[i], &agents[j]);
            let touch = a.radius_m + b.radius_m;
            let near = dist(a.start, b.start).min(dist(a.goal, b.goal)) - 0.01;
            g[i][j] = (touch + margin_m).min(near.max(touch + 0.01));
        }
    }
    g
}

/// The lattices of one map by (step target, clearance), each built once and kept for the
/// plannings that follow (a re-planning on the same map builds none). Only for one map: a
/// world keeps its own ([`crate::sim::World::lattices`]).
#[derive(Debug, Clone, Default)]
pub struct Lattices(BTreeMap<(u64, u64), Lattice>);

impl Lattices {
    /// The lattice of `map` for `target_m` and `clearance_m`, built on first use.
    pub fn get(&mut self, map: &GridMap, target_m: f64, clearance_m: f64) -> &Lattice {
        self.0
            .entry((target_m.to_bits(), clearance_m.to_bits()))
            .or_insert_with(|| Lattice::new(map, target_m, clearance_m))
    }
}

/// Plans every robot in `order` (see the module docs).
pub fn schedule(map: &GridMap, agents: &[Agent], order: &[usize], p: &ScheduleParams) -> Schedule {
    schedule_cached(map, agents, order, p, &mut Lattices::default())
}

/// [`schedule`] with the map's lattices kept in `cache` (the same plans).
pub fn schedule_cached(
    map: &GridMap,
    agents: &[Agent],
    order: &[usize],
    p: &ScheduleParams,
    cache: &mut Lattices,
) -> Schedule {
    let n = agents.len();
    let gaps = pair_gaps(agents, p.margin_m);
    for a in agents {
        cache.get(map, p.lattice_m, a.clearance_m);
    }
    let lattices: BTreeMap<u64, &Lattice> = agents
        .iter()
        .map(|a| {
            let key = (p.lattice_m.to_bits(), a.clearance_m.to_bits());
            (a.clearance_m.to_bits(), &cache.0[&key])
        })
        .collect();
    let largest = gaps.iter().flatten().copied().fold(0.0, f64::max);
    let pad = largest.max(0.1);
    let (w, h) = map.size_m();
    let mut order = order.to_vec();
    let mut delays = vec![0.0f64; n];
    let key = |o: &[usize], d: &[f64]| -> (Vec<usize>, Vec<u64>) {
        (o.to_vec(), d.iter().map(|x| x.to_bits()).collect())
    };
    let mut tried: BTreeSet<(Vec<usize>, Vec<u64>)> = BTreeSet::new();
    let mut topped: BTreeSet<usize> = BTreeSet::new();
    type Kept = (usize, Vec<usize>, Vec<Option<Plan>>, Vec<f64>);
    let mut kept: Option<Kept> = None;
    let mut reschedules = 0;
    let mut restarts = 0;
    let mut random_phase = false;
    let mut rng = crate::rng_from_seed(crate::derive_seed(n as u64, &["schedule"]));
    if let Some(&f) = order.first() {
        topped.insert(f);
    }
    loop {
        tried.insert(key(&order, &delays));
        let mut res = Reservations::new(w, h, pad);
        for (j, a) in agents.iter().enumerate() {
            res.add(Piece {
                p0: a.start,
                p1: a.start,
                t0_s: 0.0,
                t1_s: p.start_reserve_s,
                owner: j,
                start_hold: true,
            });
        }
        // what the searches of this attempt read of the lattice points' safe intervals (the
        // first n pieces are the start holds; no gap exceeds `largest`)
        let mut known = KeptIntervals::new(n, largest);
        let mut planned = vec![false; n];
        let mut plans: Vec<Option<Plan>> = vec![None; n];
        let mut first_failure = None;
        let mut failures = 0;
        let best = kept.as_ref().map_or(0, |k| k.0);
        for &i in &order {
            if n - failures <= best {
                // this attempt can no longer plan more robots than the kept one: the rest of
                // it decides nothing (the next attempt needs only its first failure)
                break;
            }
            let a = &agents[i];
            let q = Query {
                map,
                lattice: lattices[&a.clearance_m.to_bits()],
                clearance_m: a.clearance_m,
                start: a.start,
                goal: a.goal,
                speed_mps: a.speed_mps,
                max_time_s: p.max_time_s,
                max_expansions: p.max_expansions,
                depart_after_s: delays[i],
                goal_radius_m: a.goal_radius_m,
            };
            let gap = |pc: &Piece| -> f64 {
                if pc.owner == i || (pc.start_hold && planned[pc.owner]) {
                    0.0
                } else {
                    gaps[i][pc.owner]
                }
            };
            // every piece after the start holds is a planned robot's: its gap is gaps[i][owner]
            match sipp::plan_kept(&q, &mut res, &gap, Some((&mut known, &gaps[i]))) {
                Ok(wps) => {
                    let path = timed_path(&wps);
                    for pc in path.pieces(i) {
                        res.add(pc);
                    }
                    plans[i] = Some(Plan {
                        waypoints: wps,
                        path,
                    });
                    planned[i] = true;
                }
                Err(_) => {
                    first_failure.get_or_insert(i);
                    failures += 1;
                }
            }
        }
        let count = plans.iter().filter(|x| x.is_some()).count();
        if kept.as_ref().is_none_or(|k| count > k.0) {
            kept = Some((count, order.clone(), plans, delays.clone()));
        }
        let Some(f) = first_failure else { break };
        if reschedules >= p.max_reschedules || random_phase {
            if restarts >= p.random_restarts {
                break;
            }
            // a random restart
            random_phase = true;
            restarts += 1;
            order.shuffle(&mut rng);
            for d in delays.iter_mut() {
                *d = p.delay_step_s * rng.random_range(0..=8) as f64;
            }
            continue;
        }
        if topped.insert(f) {
            let mut next = vec![f];
            next.extend(order.iter().copied().filter(|&k| k != f));
            order = next;
        } else {
            let at = order.iter().position(|&k| k == f).expect("in the order");
            for &k in &order[..at] {
                delays[k] += p.delay_step_s;
            }
        }
        reschedules += 1;
        if tried.contains(&key(&order, &delays)) {
            random_phase = true; // the next failure restarts at random
        }
    }
    let (_, order, plans, delays_s) = kept.expect("one attempt");
    Schedule {
        order,
        plans,
        reschedules,
        restarts,
        delays_s,
        gaps,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Checks every pair of timed paths every 0.05 s: never closer than the gap (less 1 mm).
    fn assert_separated(s: &Schedule) {
        let paths: Vec<&TimedPath> = s.plans.iter().map(|p| &p.as_ref().unwrap().path).collect();
        let end = paths.iter().map(|p| p.end_s()).fold(0.0, f64::max) + 1.0;
        for i in 0..paths.len() {
            for j in i + 1..paths.len() {
                let mut t = 0.0;
                while t < end {
                    let d = dist(paths[i].at(t), paths[j].at(t));
                    assert!(d >= s.gaps[i][j] - 1e-3, "{i} {j} at {t}: {d}");
                    t += 0.05;
                }
            }
        }
    }

    fn params() -> ScheduleParams {
        ScheduleParams {
            margin_m: 0.3,
            start_reserve_s: 10.0,
            max_reschedules: 8,
            lattice_m: 0.15,
            max_time_s: 300.0,
            max_expansions: 200_000,
            delay_step_s: 5.0,
            random_restarts: 0,
        }
    }

    fn agent(s: [f64; 2], g: [f64; 2]) -> Agent {
        Agent {
            start: s,
            goal: g,
            radius_m: 0.3,
            clearance_m: 0.5,
            speed_mps: 0.4,
            goal_radius_m: 0.0,
        }
    }

    #[test]
    fn four_robots_swapping_on_a_circle_get_separated_timed_paths() {
        let map = GridMap::new(24, 24, 0.5).unwrap();
        let c = 6.0;
        let agents: Vec<Agent> = (0..4)
            .map(|k| {
                let a = std::f64::consts::FRAC_PI_2 * k as f64;
                let (x, y) = (4.0 * a.cos(), 4.0 * a.sin());
                agent([c + x, c + y], [c - x, c - y])
            })
            .collect();
        let s = schedule(&map, &agents, &[0, 1, 2, 3], &params());
        assert!(s.plans.iter().all(Option::is_some));
        assert_separated(&s);
    }

    #[test]
    fn head_on_in_a_corridor_with_a_bay_one_robot_pulls_into_the_bay() {
        // 12 m × 4 m at 0.1 m: a 1.4 m corridor (y 1.0–2.4) and a bay x 5.2–6.8, y 2.4–3.6
        let map = GridMap::from_fn(120, 40, 0.1, |i, j| {
            let (x, y) = ((i as f64 + 0.5) * 0.1, (j as f64 + 0.5) * 0.1);
            let corridor = (1.0..2.4).contains(&y);
            let bay = (5.2..6.8).contains(&x) && (2.4..3.6).contains(&y);
            !(corridor || bay)
        })
        .unwrap();
        let agents = vec![
            agent([1.0, 1.7], [11.0, 1.7]),
            agent([11.0, 1.7], [1.0, 1.7]),
        ];
        let s = schedule(&map, &agents, &[0, 1], &params());
        assert!(s.plans.iter().all(Option::is_some), "{:?}", s.order);
        assert_separated(&s);
        // the second robot (by the kept order) enters the bay
        let second = s.order[1];
        let w = &s.plans[second].as_ref().unwrap().waypoints;
        assert!(w.iter().any(|p| p.position[1] > 2.5), "never in the bay");
    }
}
