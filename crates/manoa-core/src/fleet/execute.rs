//! Following timed plans in the simulator, robust to delays: the plans fix an **order of
//! passage** (an action-dependency graph, Hönig et al. 2019), not a timetable.
//!
//! For every waypoint `k` of robot `i` and every other robot `j` that comes within the pair's
//! gap of `k` before `i` gets there, the last waypoint `m'` that `j` reaches before `i` reaches
//! `k` (by the plans' times) is a *dependency*: `i` may not go on to `k` until `j` has reached
//! `m'` (or come within the lag allowance, [`LAG_M`] by default, of path of it). Every dependency points back in plan time,
//! so they form no cycle, however late a robot runs; the plan keeps `j` a gap away from `k`
//! when `i` gets there, and the coordination margin covers the lag and a lattice step. A robot's **hold point** is the last
//! waypoint before its first unmet dependency; it follows its path (the local planner's
//! interim start and goal: its last reached waypoint and the point `lookahead_m` further on,
//! never beyond the hold point) with its speed capped so that it can stop at the hold point
//! (`v ≤ √(2·0.8·a·d)`). A robot that has stopped for good (arrived, collided) satisfies every
//! dependency on it.

use super::schedule::Schedule;
use crate::local::context::{dist, point_segment_m};
use std::collections::BTreeMap;

/// How far (path length) a robot may lag behind the waypoint another waits for, m, by default
/// (`coordination.plan_lag_m`; chosen: 0.5 on training scenes, where 0.25 — session 6's, inside
/// the coordination margin — held dense crowds to a crawl, 1.0 lost IDWA's doorway and 2.0 let
/// IDWA+'s robots meet, `docs/paper-notes.md`, "The plans' lag allowance"): robots that follow
/// each other closely in the plan then move together instead of one waypoint at a time.
pub const LAG_M: f64 = 0.5;

/// One robot's plan being followed.
#[derive(Debug, Clone, PartialEq)]
struct Track {
    points: Vec<[f64; 2]>,
    /// Arc length to each waypoint, m.
    arc_m: Vec<f64>,
    /// Planned arrival at the goal, s.
    end_s: f64,
    /// Per waypoint, the dependencies `(robot, waypoint)`.
    deps: Vec<Vec<(u32, u32)>>,
    /// Last waypoint reached.
    progress: usize,
    /// Dependencies of waypoints up to this one are no longer enforced (a release).
    released: usize,
}

/// What one robot does this step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    /// Interim start for the local planner, m.
    pub interim_start: [f64; 2],
    /// Interim goal for the local planner, m.
    pub interim_goal: [f64; 2],
    /// Speed cap, m/s (`∞` when the robot may drive to its goal).
    pub speed_cap_mps: f64,
    /// The robot it waits for at its hold point, when the hold is near (the cap is below the
    /// robot's maximum speed).
    pub waiting_for: Option<usize>,
}

/// The executor of a [`Schedule`].
#[derive(Debug, Clone, PartialEq)]
pub struct Executor {
    tracks: Vec<Option<Track>>,
    /// How far ahead of the last reached waypoint the interim goal lies, m (chosen: 1.0).
    pub lookahead_m: f64,
    /// A waypoint is reached within this distance, m.
    pub reach_m: f64,
    /// Holds per robot (a hold that lasts several steps counts once).
    pub holds: Vec<u32>,
    /// Time spent at a hold point per robot, s.
    pub wait_time_s: Vec<f64>,
    holding: Vec<bool>,
    /// The priority order of the schedule (robot indices, highest first).
    pub order: Vec<usize>,
    /// Re-schedulings the schedule took.
    pub reschedules: usize,
    /// Each robot's departure delay, s.
    pub delays_s: Vec<f64>,
}

impl Executor {
    /// The executor of `s` (its waypoints and pair gaps); `step_m` is the lattice step.
    pub fn new(s: &Schedule, step_m: f64) -> Self {
        Executor::with_lag(s, step_m, LAG_M)
    }

    /// [`Executor::new`] with the lag allowance `lag_m` (path length, m) in place of [`LAG_M`].
    pub fn with_lag(s: &Schedule, step_m: f64, lag_m: f64) -> Self {
        let n = s.plans.len();
        let mut tracks: Vec<Option<Track>> = s
            .plans
            .iter()
            .map(|p| {
                p.as_ref().map(|p| {
                    let points: Vec<[f64; 2]> = p.waypoints.iter().map(|w| w.position).collect();
                    let mut arc = vec![0.0];
                    for w in points.windows(2) {
                        arc.push(arc.last().unwrap() + dist(w[0], w[1]));
                    }
                    Track {
                        deps: vec![Vec::new(); points.len()],
                        points,
                        arc_m: arc,
                        end_s: p.path.end_s(),
                        progress: 0,
                        released: 0,
                    }
                })
            })
            .collect();
        // dependencies: for each (i, k) and j that comes within the gap of k before i gets
        // there, the last waypoint m' of j that j reaches before i reaches k
        // j's waypoints by squares of the largest gap: the first index in each square
        let side = s.gaps.iter().flatten().copied().fold(0.1, f64::max);
        let cell = |p: [f64; 2]| ((p[0] / side).floor() as i64, (p[1] / side).floor() as i64);
        let first_in: Vec<BTreeMap<(i64, i64), usize>> = s
            .plans
            .iter()
            .map(|p| {
                let mut m = BTreeMap::new();
                if let Some(p) = p {
                    for (k, w) in p.waypoints.iter().enumerate() {
                        m.entry(cell(w.position)).or_insert(k);
                    }
                }
                m
            })
            .collect();
        for (i, pi) in s.plans.iter().enumerate() {
            let Some(pi) = pi else { continue };
            let mut deps = vec![Vec::new(); pi.waypoints.len()];
            for (j, pj) in s.plans.iter().enumerate() {
                let Some(pj) = pj.as_ref().filter(|_| j != i) else {
                    continue;
                };
                let g = s.gaps[i][j];
                let arrive_j: Vec<f64> = pj.waypoints.iter().map(|w| w.arrive_s).collect();
                let arc_j = &tracks[j].as_ref().expect("planned").arc_m;
                for (k, wk) in pi.waypoints.iter().enumerate() {
                    let before = arrive_j.partition_point(|&t| t < wk.arrive_s);
                    // the first of j's waypoints in the squares around k: a bound for the scan
                    let (ci, cj) = cell(wk.position);
                    let mut from = usize::MAX;
                    for di in -1..=1 {
                        for dj in -1..=1 {
                            if let Some(&f) = first_in[j].get(&(ci + di, cj + dj)) {
                                from = from.min(f);
                            }
                        }
                    }
                    if from >= before {
                        continue;
                    }
                    let near = pj.waypoints[from..before]
                        .iter()
                        .any(|wm| dist(wk.position, wm.position) < g);
                    if near {
                        // `j` may lag its plan by up to `lag_m` of path (earlier waypoints
                        // still point back in time: no cycle)
                        let m = before - 1;
                        let lagged = arc_j[..=m].partition_point(|&a| a < arc_j[m] - lag_m);
                        deps[k].push((j as u32, lagged.min(m) as u32));
                    }
                }
            }
            tracks[i].as_mut().expect("planned").deps = deps;
        }
        Executor {
            tracks,
            lookahead_m: 1.0,
            reach_m: (1.5 * step_m).max(0.25),
            holds: vec![0; n],
            wait_time_s: vec![0.0; n],
            holding: vec![false; n],
            order: s.order.clone(),
            reschedules: s.reschedules,
            delays_s: s.delays_s.clone(),
        }
    }

    /// Whether robot `i` has a timed plan.
    pub fn has_plan(&self, i: usize) -> bool {
        self.tracks.get(i).is_some_and(Option::is_some)
    }

    /// The plan's path of robot `i` (its waypoints' positions).
    pub fn path(&self, i: usize) -> Option<&[[f64; 2]]> {
        self.tracks.get(i)?.as_ref().map(|t| t.points.as_slice())
    }

    /// How far robot `i` at `pos` is off its plan's path near its progress (the segments from
    /// two waypoints behind to four ahead), m; `None` without a plan.
    pub fn deviation_m(&self, i: usize, pos: [f64; 2]) -> Option<f64> {
        let t = self.tracks.get(i)?.as_ref()?;
        let n = t.points.len();
        let (a, b) = (t.progress.saturating_sub(2), (t.progress + 4).min(n - 1));
        let mut d = dist(pos, t.points[a]);
        for k in a..b {
            d = d.min(point_segment_m(pos, t.points[k], t.points[k + 1]));
        }
        Some(d)
    }

    /// Robot `i`'s planned arrival at its goal, s.
    pub fn planned_arrival_s(&self, i: usize) -> Option<f64> {
        self.tracks.get(i)?.as_ref().map(|t| t.end_s)
    }

    /// What holds robot `i`: its hold point, and the robot, waypoint and that robot's progress
    /// it waits for (`None` when it may drive to its goal); for diagnostics.
    pub fn blocking(&self, i: usize) -> Option<(usize, usize, usize, usize)> {
        self.tracks.get(i)?.as_ref()?;
        let (k, j, m) = self.first_unmet(i, &|_| false)?;
        let pj = self.tracks[j].as_ref().map_or(usize::MAX, |o| o.progress);
        Some((k - 1, j, m, pj))
    }

    /// Robot `i`'s last reached waypoint.
    pub fn progress(&self, i: usize) -> Option<usize> {
        self.tracks.get(i)?.as_ref().map(|t| t.progress)
    }

    /// Robot `i`'s first waypoint ahead with an unmet dependency, the robot and the waypoint
    /// it waits for; `stopped(j)`: robot `j` has stopped for good (its dependencies are met).
    fn first_unmet(
        &self,
        i: usize,
        stopped: &dyn Fn(usize) -> bool,
    ) -> Option<(usize, usize, usize)> {
        let t = self.tracks[i].as_ref().expect("planned");
        for k in (t.progress + 1).max(t.released + 1)..t.points.len() {
            for &(j, m) in &t.deps[k] {
                let (j, m) = (j as usize, m as usize);
                let done = stopped(j) || self.tracks[j].as_ref().is_none_or(|o| o.progress >= m);
                if !done {
                    return Some((k, j, m));
                }
            }
        }
        None
    }

    /// The hold point of robot `i` (see the module docs) and the robot it waits for there;
    /// `stopped(j)`: robot `j` has stopped for good.
    fn hold(&self, i: usize, stopped: &dyn Fn(usize) -> bool) -> (usize, Option<usize>) {
        match self.first_unmet(i, stopped) {
            Some((k, j, _)) => (k - 1, Some(j)),
            None => (
                self.tracks[i].as_ref().expect("planned").points.len() - 1,
                None,
            ),
        }
    }

    /// Updates robot `i`'s progress from its position `pos` and returns its command
    /// (`max_accel_mps2`: its deceleration limit; `dt_s`: the step, for the hold count).
    pub fn command(
        &mut self,
        i: usize,
        pos: [f64; 2],
        max_accel_mps2: f64,
        dt_s: f64,
        stopped: &dyn Fn(usize) -> bool,
    ) -> Option<Command> {
        self.tracks.get(i)?.as_ref()?;
        let (hold, waiting) = self.hold(i, stopped);
        let reach = self.reach_m;
        let t = self.tracks[i].as_mut().expect("planned");
        // progress: the furthest waypoint within `reach` of the robot among those at most
        // `lookahead_m` of path ahead (a path that comes back past a point — into a bay and
        // out — is not skipped), or one passed (the projection beyond the next waypoint, near
        // the segment); never beyond the hold point
        loop {
            let base = t.arc_m[t.progress];
            let mut best = None;
            for k in t.progress + 1..=hold {
                if t.arc_m[k] - base > self.lookahead_m {
                    break;
                }
                if dist(pos, t.points[k]) <= reach {
                    best = Some(k);
                }
            }
            if let Some(k) = best {
                t.progress = k;
                continue;
            }
            // or the waypoint in that window nearest the robot, when it is nearer than the last
            // reached one and within `2 reach` (the local planner cut a corner of the path)
            let here = dist(pos, t.points[t.progress]);
            let mut nearest: Option<(usize, f64)> = None;
            for k in t.progress + 1..=hold {
                if t.arc_m[k] - base > self.lookahead_m {
                    break;
                }
                let d = dist(pos, t.points[k]);
                if d < here && d <= 2.0 * reach && nearest.is_none_or(|(_, b)| d < b) {
                    nearest = Some((k, d));
                }
            }
            if let Some((k, _)) = nearest {
                t.progress = k;
                continue;
            }
            if t.progress >= hold {
                break;
            }
            let (a, b) = (t.points[t.progress], t.points[t.progress + 1]);
            let l = dist(a, b);
            if l > 1e-9 {
                let along = ((pos[0] - a[0]) * (b[0] - a[0]) + (pos[1] - a[1]) * (b[1] - a[1])) / l;
                let off =
                    ((pos[0] - a[0]) * (b[1] - a[1]) - (pos[1] - a[1]) * (b[0] - a[0])).abs() / l;
                if along >= l && off <= 2.0 * reach {
                    t.progress += 1;
                    continue;
                }
            }
            break;
        }
        let p = t.progress;
        let next = (p + 1).min(hold.max(p));
        // distance left to the hold point along the path
        let to_hold = if hold > p {
            dist(pos, t.points[p + 1]) + (t.arc_m[hold] - t.arc_m[p + 1])
        } else {
            0.0
        };
        let last = t.points.len() - 1;
        let cap = if hold >= last {
            f64::INFINITY
        } else {
            (2.0 * 0.8 * max_accel_mps2 * (to_hold - 0.05).max(0.0)).sqrt()
        };
        // the interim goal: `lookahead_m` along the path from the next waypoint, not past the hold
        let target_arc = (t.arc_m[next] + self.lookahead_m).min(t.arc_m[hold]);
        let mut g = t.points[hold];
        for k in next..hold {
            if t.arc_m[k + 1] >= target_arc {
                let (a, b) = (t.points[k], t.points[k + 1]);
                let l = t.arc_m[k + 1] - t.arc_m[k];
                let f = if l > 1e-12 {
                    (target_arc - t.arc_m[k]) / l
                } else {
                    1.0
                };
                g = [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
                break;
            }
        }
        let near_hold = waiting.is_some() && to_hold <= self.lookahead_m;
        if near_hold && !self.holding[i] {
            self.holds[i] += 1;
        }
        if near_hold {
            self.wait_time_s[i] += dt_s;
        }
        self.holding[i] = near_hold;
        Some(Command {
            interim_start: t.points[p],
            interim_goal: g,
            speed_cap_mps: cap,
            waiting_for: waiting.filter(|_| near_hold),
        })
    }

    /// Robot `i` no longer waits for its current dependency (the robot it waits for is stuck
    /// itself): the dependencies up to its next unmet one are dropped.
    pub fn release(&mut self, i: usize, stopped: &dyn Fn(usize) -> bool) {
        let (hold, _) = self.hold(i, stopped);
        if let Some(t) = self.tracks[i].as_mut() {
            t.released = t.released.max(hold + 1);
        }
    }
}
