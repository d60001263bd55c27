//! The simulated world: the static map, the robots with their planners and guides, the
//! moving obstacles, and one fixed-dt step from a single snapshot.

use super::coordination::{Coordination, CoordinationParams, SharedState, conflict};
use super::obstacles::MovingObstacle;
use super::recovery::{Aim, Blocker, EscapeQuery, Mode, Recovery, RecoveryParams, escape_route};
use super::spatial::SpatialIndex;
use crate::fleet::execute::{Command, Executor};
use crate::grid::GridMap;
use crate::local::context::{Observation, ObstacleView, dist};
use crate::local::{GuidePath, LocalPlanner, RobotState};
use serde::{Deserialize, Serialize};

/// Simulation parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimParams {
    /// Fixed step (and control period), s (0.1).
    pub dt_s: f64,
    /// Time limit, s (chosen: 300, above the paper's longest mean moving time, 260 s).
    pub max_time_s: f64,
    /// A robot has arrived when its centre is within this distance of its final goal, m
    /// (chosen: 0.5).
    pub goal_tolerance_m: f64,
    /// The guide switches to the next interim pair within this distance of `goal_i`, m
    /// (chosen: 1.0).
    pub switch_tolerance_m: f64,
    /// Robots sense moving obstacles and other robots within this range, m (chosen: 5.0).
    pub sensing_range_m: f64,
}

impl Default for SimParams {
    fn default() -> Self {
        SimParams {
            dt_s: 0.1,
            max_time_s: 300.0,
            goal_tolerance_m: 0.5,
            switch_tolerance_m: 1.0,
            sensing_range_m: 5.0,
        }
    }
}

impl SimParams {
    /// Checks every field; errors name `sim.<field>`.
    pub fn validate(&self) -> crate::Result<()> {
        for (k, v, strict) in [
            ("dt_s", self.dt_s, true),
            ("max_time_s", self.max_time_s, true),
            ("goal_tolerance_m", self.goal_tolerance_m, false),
            ("switch_tolerance_m", self.switch_tolerance_m, false),
            ("sensing_range_m", self.sensing_range_m, false),
        ] {
            let ok = v.is_finite() && if strict { v > 0.0 } else { v >= 0.0 };
            if !ok {
                return Err(crate::Error::param(
                    format!("sim.{k}"),
                    v,
                    if strict {
                        "must be > 0"
                    } else {
                        "must be ≥ 0"
                    },
                ));
            }
        }
        if self.max_time_s / self.dt_s > 1e7 {
            return Err(crate::Error::param(
                "sim.max_time_s",
                self.max_time_s,
                "more than 10⁷ steps of dt_s",
            ));
        }
        Ok(())
    }

    /// Number of steps before the time limit.
    pub fn max_steps(&self) -> usize {
        (self.max_time_s / self.dt_s).round() as usize
    }
}

/// A robot's run status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunStatus {
    /// Still driving (only during a run).
    Running,
    /// Arrived within the goal tolerance without collision.
    Reached,
    /// Touched an obstacle, the border or another robot.
    Collision,
    /// The time limit passed first.
    Timeout,
    /// The time limit passed while the robot was stuck (see [`super::recovery`]): not at its
    /// goal, not holding for a named reason, less than 5 cm moved in the last 10 s.
    Deadlock,
    /// The scenario's global planner found no path for it: it stays at its start (an outcome,
    /// not an error).
    #[serde(rename = "no_path")]
    NoPath,
}

impl RunStatus {
    /// `"reached"`, `"collision"`, `"timeout"`, `"deadlock"`, `"no_path"` (or `"running"`).
    pub fn as_str(self) -> &'static str {
        match self {
            RunStatus::Running => "running",
            RunStatus::Reached => "reached",
            RunStatus::Collision => "collision",
            RunStatus::Timeout => "timeout",
            RunStatus::Deadlock => "deadlock",
            RunStatus::NoPath => "no_path",
        }
    }
}

/// One robot in the world.
#[derive(Debug)]
pub struct SimRobot {
    /// Current state.
    pub state: RobotState,
    /// Its guide (interim start and end points).
    pub guide: GuidePath,
    /// Its local planner (owns the robot's limits).
    pub planner: LocalPlanner,
    /// Run status.
    pub status: RunStatus,
    /// The length of its global path when its guide is one (planned by a global planner), m;
    /// `None` for a given or straight guide. The episode's growth and deviation are measured
    /// against it.
    pub global_length_m: Option<f64>,
}

impl SimRobot {
    /// A running robot at rest at its guide's first node, heading along the guide's first
    /// segment.
    pub fn on_guide(guide: GuidePath, planner: LocalPlanner) -> Self {
        let (a, b) = (guide.nodes()[0], guide.nodes()[1]);
        SimRobot {
            state: RobotState::at_rest(a[0], a[1], (b[1] - a[1]).atan2(b[0] - a[0])),
            guide,
            planner,
            status: RunStatus::Running,
            global_length_m: None,
        }
    }

    /// The robot's radius, m.
    pub fn radius_m(&self) -> f64 {
        self.planner.limits.radius_m
    }
}

/// What plans a world's robots again between its steps: prioritized coordination's re-planning
/// implements it (the world holds it, so this module needs nothing of the planner's).
pub trait Replanner: std::fmt::Debug + Send {
    /// Plans `world`'s robots again if they are off their plans (the replanner decides when);
    /// returns whether it did. `world.replanning` is empty during the call.
    fn replan_if_off(&mut self, world: &mut World) -> bool;
    /// The coordination's parameters it plans with.
    fn params(&self) -> &super::coordination::CoordinationParams;
    /// Re-plannings so far.
    fn count(&self) -> usize;
}

/// The world state.
#[derive(Debug)]
pub struct World {
    /// The static map (raw).
    pub map: GridMap,
    /// The robots, in a stable order (their index is their id).
    pub robots: Vec<SimRobot>,
    /// The moving obstacles.
    pub obstacles: Vec<MovingObstacle>,
    /// Simulation parameters.
    pub params: SimParams,
    /// Current time, s.
    pub t_s: f64,
    /// Steps done.
    pub steps: usize,
    /// Priority coordination of the robots (`None`: every robot only sees the others as moving
    /// obstacles).
    pub coordination: Option<Coordination>,
    /// Stuck detection and recovery parameters (see [`super::recovery`]).
    pub recovery_params: RecoveryParams,
    /// Each robot's stuck detector and recovery state (resized to the robots at every step).
    pub recovery: Vec<Recovery>,
    /// [`World::clearance_m`] of every robot that was running before the last step, on its
    /// new pose (NaN for the others), capped at [`World::clearance_caps_m`].
    pub clearance_after_step_m: Vec<f64>,
    /// Per robot, the clearance above which [`World::clearance_after_step_m`] need not be exact,
    /// m (missing: ∞, always exact; the episode sets each robot's smallest clearance so far,
    /// which keeps the run's minimum exact; any cap ≥ 0 keeps the collision test exact).
    pub clearance_caps_m: Vec<f64>,
    /// Under prioritized coordination, the executor of the robots' timed plans (see
    /// [`crate::fleet::execute`]).
    pub executor: Option<Executor>,
    /// Under prioritized coordination, what plans the robots again when they are off their
    /// plans ([`Replanner`]).
    pub replanning: Option<Box<dyn Replanner>>,
    /// When `Some`, every step appends here the inputs of each robot's local-planner command
    /// ([`PlannerCall`]): recorded runs replay through fresh planners with the same inputs, a
    /// benchmark of the local planner that does not depend on what the decisions do to the run
    /// (`examples/fleet_timing.rs`, `replay`). `None` (the default): nothing is kept.
    pub recorder: Option<Vec<PlannerCall>>,
    /// The prioritized coordination's lattices of this world's map, kept between its plannings.
    pub lattices: crate::fleet::schedule::Lattices,
    /// Wall time of the global planning that built this world (every robot's route), ms; set by
    /// the builder ([`super::scenario::Scenario::build_world`]), 0 otherwise.
    pub global_ms: f64,
    /// This step's timed-plan command per robot (`None`: no plan, or not running).
    plan_cmds: Vec<Option<Command>>,
    /// Per robot, how long it has waited at a hold point for a robot that does not move, s.
    plan_stale_s: Vec<f64>,
    /// Per robot, whether its wait at a hold point is for a named reason this step (the
    /// robot it waits for moves, or waits for one that does).
    plan_fresh: Vec<bool>,
    /// Per robot on a timed plan, whether it is turning in place toward its interim goal
    /// (see [`PLAN_SPIN_ABOVE_RAD`]).
    plan_spin: Vec<bool>,
}

/// The inputs of one local-planner command in a step ([`World::recorder`]): replaying them
/// through a planner of the same kind, in order per robot, gives the same commands.
#[derive(Debug, Clone)]
pub struct PlannerCall {
    /// The robot (index into [`World::robots`]).
    pub robot: usize,
    /// The planner's limits for this command (a timed plan's speed cap applied).
    pub limits: crate::local::RobotLimits,
    /// Whether the robot drove a timed plan ([`LocalPlanner::follow_plan`]).
    pub on_plan: bool,
    /// The robot's state.
    pub state: RobotState,
    /// The interim start, m.
    pub interim_start_m: [f64; 2],
    /// The interim goal, m.
    pub interim_goal_m: [f64; 2],
    /// What the robot sensed (moving obstacles, the other robots, keep-out discs).
    pub obstacles: Vec<ObstacleView>,
    /// The planner's command `(v, ω)` (m/s, rad/s), before the world's own adjustments.
    pub command: (f64, f64),
}

impl PlannerCall {
    /// Replays this command on `planner` (of the recording's kind) over `map`.
    pub fn replay(&self, planner: &mut LocalPlanner, map: &GridMap) -> crate::local::Decision {
        planner.limits = self.limits;
        planner.follow_plan(self.on_plan);
        planner.command(
            &Observation {
                map,
                state: self.state,
                interim_start_m: self.interim_start_m,
                interim_goal_m: self.interim_goal_m,
                obstacles: &self.obstacles,
            },
            false,
        )
    }
}

impl World {
    /// A world at time 0 without coordination (set [`World::coordination`] to add it).
    pub fn new(
        map: GridMap,
        robots: Vec<SimRobot>,
        obstacles: Vec<MovingObstacle>,
        params: SimParams,
    ) -> Self {
        World {
            map,
            robots,
            obstacles,
            params,
            t_s: 0.0,
            steps: 0,
            coordination: None,
            recovery_params: RecoveryParams::default(),
            recovery: Vec::new(),
            clearance_after_step_m: Vec::new(),
            clearance_caps_m: Vec::new(),
            executor: None,
            replanning: None,
            recorder: None,
            lattices: Default::default(),
            plan_cmds: Vec::new(),
            plan_stale_s: Vec::new(),
            plan_fresh: Vec::new(),
            plan_spin: Vec::new(),
            global_ms: 0.0,
        }
    }

    /// Positions in the stuck test's window (window steps + 1).
    fn stuck_len(&self) -> usize {
        (self.recovery_params.window_s / self.params.dt_s).round() as usize + 1
    }

    /// Whether running robot `i` is stuck now (see [`super::recovery`]).
    pub fn is_stuck(&self, i: usize) -> bool {
        self.robots[i].status == RunStatus::Running
            && self.recovery.get(i).is_some_and(|r| {
                !r.is_waiting() && r.is_stuck(self.stuck_len(), self.recovery_params.min_motion_m)
            })
    }

    /// Whether robot `i` holds for a named reason this step: a secondary departure (its hold
    /// or its keep-out row) or a recovery wait (the traces' `holding` flags).
    ///
    /// A secondary departure that has held the robot for more than
    /// [`RecoveryParams::max_wait_s`] without a break no longer counts: the robot it waits for
    /// may itself be stuck.
    pub fn held(&self, i: usize) -> bool {
        let departure = self
            .coordination
            .as_ref()
            .is_some_and(|c| c.holding[i] || !c.keep_out[i].is_empty());
        let fresh = self
            .recovery
            .get(i)
            .is_none_or(|r| r.held_for_s <= self.recovery_params.max_wait_s);
        let planned = self.plan_fresh.get(i).copied().unwrap_or(false);
        (departure && fresh) || planned || self.recovery.get(i).is_some_and(Recovery::is_waiting)
    }

    /// Robot `i`'s timed-plan command of the last step (prioritized coordination).
    pub fn plan_command(&self, i: usize) -> Option<Command> {
        self.plan_cmds.get(i).copied().flatten()
    }

    /// Computes every running robot's timed-plan command (prioritized coordination), which
    /// holds are for a named reason (the robot waited for moves, or waits itself for a robot
    /// that moves), and releases a robot that has waited `window_s` for robots that do not.
    fn update_plans(&mut self) {
        let n = self.robots.len();
        self.plan_cmds.clear();
        self.plan_cmds.resize(n, None);
        self.plan_stale_s.resize(n, 0.0);
        self.plan_fresh.clear();
        self.plan_fresh.resize(n, false);
        if self.executor.is_none() {
            return;
        }
        let len = self.stuck_len();
        let ex = self.executor.as_mut().expect("checked");
        let stopped: Vec<bool> = self
            .robots
            .iter()
            .map(|r| r.status != RunStatus::Running)
            .collect();
        let stop = |j: usize| stopped[j];
        for (i, r) in self.robots.iter().enumerate() {
            if r.status == RunStatus::Running {
                self.plan_cmds[i] = ex.command(
                    i,
                    r.state.position(),
                    r.planner.limits.max_accel_mps2,
                    self.params.dt_s,
                    &stop,
                );
            }
        }
        let moving: Vec<bool> = (0..n)
            .map(|j| {
                !stopped[j]
                    && self
                        .recovery
                        .get(j)
                        .is_none_or(|r| !r.is_still(len, self.recovery_params.min_motion_m))
            })
            .collect();
        // fixpoint: a wait is fresh if the robot waited for moves or has a fresh wait itself
        let waits: Vec<Option<usize>> = self
            .plan_cmds
            .iter()
            .map(|c| c.and_then(|c| c.waiting_for))
            .collect();
        let mut fresh = vec![false; n];
        loop {
            let mut changed = false;
            for i in 0..n {
                if let Some(j) = waits[i]
                    && !fresh[i]
                    && (moving[j] || fresh[j])
                {
                    fresh[i] = true;
                    changed = true;
                }
            }
            if !changed {
                break;
            }
        }
        for i in 0..n {
            if waits[i].is_some() && !fresh[i] {
                self.plan_stale_s[i] += self.params.dt_s;
                if self.plan_stale_s[i] > self.recovery_params.window_s {
                    ex.release(i, &stop);
                    self.plan_stale_s[i] = 0.0;
                }
            } else {
                self.plan_stale_s[i] = 0.0;
            }
        }
        self.plan_fresh = fresh;
    }

    /// Whether robot `j` outranks robot `i`: the coordination's rank; without coordination
    /// the shorter guide (fixed for the run, as the coordination's priorities), ties by index.
    fn outranks(&self, j: usize, i: usize) -> bool {
        if let Some(c) = &self.coordination {
            return c.rank[j] < c.rank[i];
        }
        let (lj, li) = (
            self.robots[j].guide.length_m(),
            self.robots[i].guide.length_m(),
        );
        lj < li - 1e-9 || ((lj - li).abs() <= 1e-9 && j < i)
    }

    /// Updates every running robot's stuck detector and recovery mode (before the robots
    /// decide; `shared` holds every running robot's shared state).
    fn update_recovery(&mut self, shared: &[Option<SharedState>]) {
        let n = self.robots.len();
        self.recovery.resize_with(n, Recovery::default);
        let len = self.stuck_len();
        let p = self.recovery_params;
        let cparams = self
            .coordination
            .as_ref()
            .map_or_else(CoordinationParams::default, |c| c.params);
        // robots parked at an escape pose, waiting for others to pass
        let parked: Vec<bool> = self
            .recovery
            .iter()
            .map(|r| matches!(r.mode, Mode::Wait { retreat: false, .. }))
            .collect();
        for i in 0..n {
            if self.robots[i].status != RunStatus::Running {
                continue;
            }
            let pos = self.robots[i].state.position();
            let departure = self
                .coordination
                .as_ref()
                .is_some_and(|c| c.holding[i] || !c.keep_out[i].is_empty());
            let r = &mut self.recovery[i];
            r.held_for_s = if departure {
                r.held_for_s + self.params.dt_s
            } else {
                0.0
            };
            let held = self.held(i);
            self.recovery[i].observe(pos, held, len);
            if !p.enabled {
                continue;
            }
            let t = self.t_s;
            let next = match &mut self.recovery[i].mode {
                Mode::Normal => None,
                Mode::Escape {
                    guide,
                    yield_to,
                    since_s,
                    retreat,
                } => {
                    guide.update(pos);
                    if dist(pos, guide.final_goal()) <= p.arrive_tolerance_m {
                        Some(if yield_to.is_empty() {
                            Mode::Normal
                        } else {
                            Mode::Wait {
                                yield_to: std::mem::take(yield_to),
                                since_s: t,
                                retreat: *retreat,
                            }
                        })
                    } else if t - *since_s > p.max_escape_s {
                        Some(Mode::Normal)
                    } else {
                        None
                    }
                }
                Mode::Wait {
                    yield_to,
                    since_s,
                    retreat,
                } => {
                    let me = shared[i].as_ref().expect("running");
                    let clear = yield_to.iter().all(|&j| {
                        shared[j].as_ref().is_none_or(|other| {
                            conflict(me, other, &cparams).is_none() || (*retreat && parked[j])
                        })
                    });
                    (clear || t - *since_s > p.max_wait_s).then_some(Mode::Normal)
                }
            };
            if let Some(m) = next {
                self.recovery[i].mode = m;
                self.recovery[i].quiet_until_s = t + p.window_s;
            }
            if self.recovery[i].mode == Mode::Normal
                && t >= self.recovery[i].quiet_until_s
                && self.recovery[i].is_stuck(len, p.min_motion_m)
                && !held
                && !self.start_recovery(i, shared)
            {
                self.recovery[i].quiet_until_s = t + 1.0; // try again in a second
            }
        }
    }

    /// Plans the recovery of stuck robot `i` (see [`super::recovery`]); returns whether a
    /// recovery started (its own, or the back-off of a robot that blocks its escape).
    fn start_recovery(&mut self, i: usize, shared: &[Option<SharedState>]) -> bool {
        let p = self.recovery_params;
        let pos = self.robots[i].state.position();
        let r = self.robots[i].radius_m();
        let near = |q: [f64; 2], rq: f64| dist(pos, q) - r - rq < p.blocker_gap_m;
        let mut robots = Vec::new();
        let mut yield_to = Vec::new();
        let mut outranked = false;
        for (j, s) in shared.iter().enumerate() {
            let Some(s) = s else { continue };
            if j == i || !near(s.position, s.radius_m) {
                continue;
            }
            // a robot already making room for it does not count against it
            let yielding = match &self.recovery[j].mode {
                Mode::Escape { yield_to, .. } | Mode::Wait { yield_to, .. } => {
                    yield_to.contains(&i)
                }
                Mode::Normal => false,
            };
            outranked |= self.outranks(j, i) && !yielding;
            yield_to.push(j);
            robots.push(Blocker {
                position: s.position,
                radius_m: s.radius_m,
                path: Some(s.path.clone()),
            });
        }
        let parked = yield_to.iter().all(|&j| self.recovery[j].is_waiting());
        // prioritized: a robot that holds for `i` (the plans' order of passage gives `i` the way)
        // but stands in its way backs off
        let holders: Vec<usize> = yield_to
            .iter()
            .copied()
            .filter(|&j| {
                self.recovery[j].mode == Mode::Normal
                    && self.plan_command(j).and_then(|c| c.waiting_for) == Some(i)
            })
            .collect();
        if !holders.is_empty() {
            let mut any = false;
            for j in holders {
                any |= self.back_off(j, i);
            }
            if any {
                return true;
            }
        }
        if !yield_to.is_empty() && !outranked && !parked {
            return true; // the robots that block it are making room for it
        }
        let me = &self.robots[i];
        let mut blockers = robots.clone();
        // robots that stopped for good (arrived, collided, without a path) are still discs: the
        // escape route keeps clear of them, though nobody waits for them
        let mut avoid = robots.clone();
        for (j, q) in self.robots.iter().enumerate() {
            let pq = q.state.position();
            if j != i && q.status != RunStatus::Running && near(pq, q.radius_m()) {
                avoid.push(Blocker {
                    position: pq,
                    radius_m: q.radius_m(),
                    path: None,
                });
            }
        }
        for o in &self.obstacles {
            if near([o.x_m, o.y_m], o.radius_m) {
                blockers.push(Blocker {
                    position: [o.x_m, o.y_m],
                    radius_m: o.radius_m,
                    path: None,
                });
            }
        }
        let q = EscapeQuery {
            position: pos,
            radius_m: r,
            safety_m: me.planner.limits.safety_distance_m,
            avoid: &avoid,
            aim: if blockers.is_empty() || (!outranked && parked) {
                // nothing that moves blocks it, or only robots parked for it: re-plan around
                Aim::Toward(me.guide.segment().1)
            } else {
                Aim::Yield(&blockers)
            },
        };
        if let Some(route) = escape_route(&self.map, &q, &p) {
            let yield_to = if outranked { yield_to } else { Vec::new() };
            return self.begin_escape(i, route, yield_to, false);
        }
        if !outranked {
            return false;
        }
        // no way out past them: the robots that outrank it and block its way back off
        let mut any = false;
        for &j in &yield_to {
            if self.recovery[j].mode != Mode::Normal || !self.outranks(j, i) {
                continue;
            }
            any |= self.back_off(j, i);
        }
        any
    }

    /// Robot `j` backs off from robot `i` (by a robot's diameter beyond their gap), then waits
    /// until `i` has passed; returns whether a route was found.
    fn back_off(&mut self, j: usize, i: usize) -> bool {
        let (pos, r) = (self.robots[i].state.position(), self.robots[i].radius_m());
        let rj = self.robots[j].radius_m();
        let pj = self.robots[j].state.position();
        let me_disc = [Blocker {
            position: pos,
            radius_m: r,
            path: None,
        }];
        let gap = dist(pj, pos) - r - rj;
        let q = EscapeQuery {
            position: pj,
            radius_m: rj,
            safety_m: self.robots[j].planner.limits.safety_distance_m,
            avoid: &me_disc,
            aim: Aim::Retreat(gap + 2.0 * r),
        };
        match escape_route(&self.map, &q, &self.recovery_params) {
            Some(route) => self.begin_escape(j, route, vec![i], true),
            None => false,
        }
    }

    /// Puts robot `i` on an escape route.
    fn begin_escape(
        &mut self,
        i: usize,
        route: Vec<[f64; 2]>,
        yield_to: Vec<usize>,
        retreat: bool,
    ) -> bool {
        let Ok(guide) = GuidePath::new(route, self.recovery_params.arrive_tolerance_m) else {
            return false;
        };
        let rec = &mut self.recovery[i];
        rec.count += 1;
        rec.mode = Mode::Escape {
            guide,
            yield_to,
            since_s: self.t_s,
            retreat,
        };
        true
    }

    /// The distance from robot `i`'s disc to the nearest static obstacle or border, moving
    /// obstacle disc or other robot disc, m (≤ 0 means a collision).
    pub fn clearance_m(&self, i: usize) -> f64 {
        let s = &self.robots[i].state;
        let r = self.robots[i].radius_m();
        let p = s.position();
        let mut c = self.map.clearance_m(p[0], p[1]) - r;
        for o in &self.obstacles {
            c = c.min(dist(p, [o.x_m, o.y_m]) - r - o.radius_m);
        }
        for (j, q) in self.robots.iter().enumerate() {
            if j != i {
                c = c.min(dist(p, q.state.position()) - r - q.radius_m());
            }
        }
        c
    }

    /// Whether any robot is still running.
    pub fn running(&self) -> bool {
        self.robots.iter().any(|r| r.status == RunStatus::Running)
    }

    /// One fixed-dt step: every running robot decides from the same snapshot (obstacles and
    /// the other robots where they are now; other robots are sensed as moving obstacles with
    /// their current velocity), then all robots and obstacles move, then arrivals and
    /// collisions are judged on the new poses. The result does not depend on robot order.
    pub fn step(&mut self) {
        let dt = self.params.dt_s;
        let range = self.params.sensing_range_m;
        let mut cmds = Vec::with_capacity(self.robots.len());
        let mut seen: Vec<ObstacleView> = Vec::new();
        let snapshot: Vec<(RobotState, f64)> = self
            .robots
            .iter()
            .map(|r| (r.state, r.radius_m()))
            .collect();
        for robot in self.robots.iter_mut() {
            if robot.status == RunStatus::Running {
                robot.guide.update(robot.state.position());
            }
        }
        let shared: Vec<Option<SharedState>> = self
            .robots
            .iter()
            .map(|r| (r.status == RunStatus::Running).then(|| shared_state(r)))
            .collect();
        if let Some(c) = &mut self.coordination {
            c.decide(&shared, dt);
        }
        let replanned = match self.replanning.take() {
            Some(mut r) => {
                let did = r.replan_if_off(self);
                self.replanning = Some(r);
                did
            }
            None => false,
        };
        if replanned {
            for robot in self.robots.iter_mut() {
                if robot.status == RunStatus::Running {
                    robot.guide.update(robot.state.position());
                }
            }
        }
        self.update_plans();
        self.update_recovery(&shared);
        let (obstacle_index, max_obstacle_r) = self.obstacle_index();
        let (robot_index, max_robot_r) = self.robot_index();
        let mut near = Vec::new();
        self.plan_spin.resize(self.robots.len(), false);
        for (i, robot) in self.robots.iter_mut().enumerate() {
            if robot.status != RunStatus::Running {
                cmds.push((0.0, 0.0));
                continue;
            }
            let p = robot.state.position();
            seen.clear();
            // what `sense` sees (the same order), from the index's candidates
            obstacle_index.near(p, range + max_obstacle_r, &mut near);
            for &k in &near {
                let o = &self.obstacles[k];
                if dist(p, [o.x_m, o.y_m]) - o.radius_m <= range {
                    seen.push(o.view());
                }
            }
            let n_moving = seen.len();
            robot_index.near(p, range + max_robot_r, &mut near);
            for &j in &near {
                let (s, r) = &snapshot[j];
                if j != i && dist(p, s.position()) - r <= range {
                    let (vx, vy) = match self.plan_cmds.get(j).copied().flatten() {
                        // a robot on a timed plan: its speed (at most its cap) toward its
                        // interim goal, along its shared path
                        Some(c) => {
                            let d = [c.interim_goal[0] - s.x_m, c.interim_goal[1] - s.y_m];
                            let l = d[0].hypot(d[1]);
                            let v = s.v_mps.min(c.speed_cap_mps).max(0.0);
                            if l > 1e-6 {
                                (v * d[0] / l, v * d[1] / l)
                            } else {
                                (0.0, 0.0)
                            }
                        }
                        None => (s.v_mps * s.theta_rad.cos(), s.v_mps * s.theta_rad.sin()),
                    };
                    seen.push(ObstacleView {
                        x_m: s.x_m,
                        y_m: s.y_m,
                        vx_mps: vx,
                        vy_mps: vy,
                        radius_m: *r,
                    });
                }
            }
            if let Some(c) = &self.coordination {
                for &(centre, r) in &c.keep_out[i] {
                    seen.push(ObstacleView {
                        x_m: centre[0],
                        y_m: centre[1],
                        vx_mps: 0.0,
                        vy_mps: 0.0,
                        radius_m: r,
                    });
                }
            }
            let plan = self.plan_cmds.get(i).copied().flatten();
            robot.planner.follow_plan(plan.is_some());
            let (s_i, g_i) = match (&self.recovery[i].mode, plan) {
                (Mode::Escape { guide, .. }, _) => guide.segment(),
                (Mode::Normal | Mode::Wait { .. }, Some(c)) => (c.interim_start, c.interim_goal),
                (Mode::Normal | Mode::Wait { .. }, None) => robot.guide.segment(),
            };
            if self.recovery[i].is_waiting() {
                // a recovery wait at the escape pose: brake
                cmds.push(robot.planner.limits.brake(&robot.state, dt));
                continue;
            }
            if matches!(self.recovery[i].mode, Mode::Escape { .. })
                && let Some(cmd) = spin_toward(&robot.state, &robot.planner.limits, g_i, dt)
            {
                cmds.push(cmd);
                continue;
            }
            let obs = Observation {
                map: &self.map,
                state: robot.state,
                interim_start_m: s_i,
                interim_goal_m: g_i,
                obstacles: &seen,
            };
            // a planner that escapes (IDWA+) leaves a hold, a speed cap or a turn in place when
            // nothing it may do keeps clear of contact (GateOptions::escape) and a moving
            // obstacle — not a robot, which keeps to the plans — would meet it where it stands
            let escapes = robot.planner.escapes()
                && seen[..n_moving].iter().any(|o| {
                    let reach =
                        robot.planner.limits.radius_m + robot.planner.limits.safety_distance_m;
                    meets_standing(&robot.state, reach, o, ESCAPE_LOOKAHEAD_S)
                });
            // a timed plan that gives way to a moving obstacle's threat (plan_gives_way)
            let gives_way = escapes
                && plan.is_some()
                && self
                    .replanning
                    .as_ref()
                    .is_some_and(|r| r.params().plan_gives_way);
            // a robot on a timed plan, allowed to move, whose interim goal lies far off its
            // heading turns in place first (a disc's turn in place touches nothing; the local
            // planner alone may stand still there)
            if let Some(c) = plan
                && self.recovery[i].mode == Mode::Normal
            {
                let off = dist(robot.state.position(), c.interim_goal);
                let bearing = (c.interim_goal[1] - robot.state.y_m)
                    .atan2(c.interim_goal[0] - robot.state.x_m);
                let err = crate::local::wrap_angle(bearing - robot.state.theta_rad).abs();
                let movable = off > PLAN_SPIN_MIN_OFFSET_M && c.speed_cap_mps > 0.05;
                self.plan_spin[i] = movable
                    && (err > PLAN_SPIN_ABOVE_RAD
                        || (self.plan_spin[i] && err > PLAN_SPIN_UNTIL_RAD));
                if self.plan_spin[i]
                    && let Some(cmd) =
                        spin_toward(&robot.state, &robot.planner.limits, c.interim_goal, dt)
                {
                    let d = escapes.then(|| robot.planner.command(&obs, false));
                    match d {
                        Some(d) if d.threatened || gives_way => cmds.push((d.v_mps, d.omega_rps)),
                        _ => cmds.push(cmd),
                    }
                    continue;
                }
            }
            // a timed plan's speed cap (never asking for more than the deceleration limit)
            let full = robot.planner.limits.max_speed_mps;
            let slowest = robot.state.v_mps - robot.planner.limits.max_accel_mps2 * dt;
            let cap = match plan {
                Some(c) if !matches!(self.recovery[i].mode, Mode::Escape { .. }) && !gives_way => {
                    c.speed_cap_mps.max(slowest).max(0.0).min(full)
                }
                _ => full,
            };
            robot.planner.limits.max_speed_mps = cap;
            let mut d = robot.planner.command(&obs, false);
            if let Some(rec) = &mut self.recorder {
                rec.push(PlannerCall {
                    robot: i,
                    limits: robot.planner.limits,
                    on_plan: plan.is_some(),
                    state: robot.state,
                    interim_start_m: s_i,
                    interim_goal_m: g_i,
                    obstacles: seen.clone(),
                    command: (d.v_mps, d.omega_rps),
                });
            }
            robot.planner.limits.max_speed_mps = full;
            if cap < full && escapes && d.threatened {
                d = robot.planner.command(&obs, false);
            } else if cap < full {
                d.v_mps = d.v_mps.max(slowest.min(cap));
            }
            let holding = self
                .coordination
                .as_ref()
                .is_some_and(|c| c.holding[i] && !c.params.keep_out);
            if holding && !(escapes && d.threatened) {
                // secondary departure at the hold point: maximum braking, the planner's yaw rate
                let dv = robot.planner.limits.max_accel_mps2 * dt;
                cmds.push(((robot.state.v_mps - dv).max(0.0), d.omega_rps));
            } else {
                cmds.push((d.v_mps, d.omega_rps));
            }
        }
        for (robot, &(v, w)) in self.robots.iter_mut().zip(&cmds) {
            if robot.status == RunStatus::Running {
                robot.state = robot.state.advanced(v, w, dt);
            } else {
                robot.state.v_mps = 0.0;
                robot.state.omega_rps = 0.0;
            }
        }
        for o in &mut self.obstacles {
            o.step(&self.map, dt);
        }
        self.steps += 1;
        self.t_s = self.steps as f64 * dt;
        let tol = self.params.goal_tolerance_m;
        let indices = (self.obstacle_index(), self.robot_index());
        let mut near = Vec::new();
        let mut clearance = vec![f64::NAN; self.robots.len()];
        for (i, c) in clearance.iter_mut().enumerate() {
            if self.robots[i].status == RunStatus::Running {
                *c = self.clearance_indexed_m(i, &indices, &mut near);
            }
        }
        let judged: Vec<RunStatus> = (0..self.robots.len())
            .map(|i| {
                let r = &self.robots[i];
                if r.status != RunStatus::Running {
                    r.status
                } else if clearance[i] <= 0.0 {
                    RunStatus::Collision
                } else if dist(r.state.position(), r.guide.final_goal()) <= tol {
                    RunStatus::Reached
                } else {
                    RunStatus::Running
                }
            })
            .collect();
        for (r, s) in self.robots.iter_mut().zip(judged) {
            r.status = s;
        }
        self.clearance_after_step_m = clearance;
    }

    /// The moving obstacles' index (cells of the sensing range) and their largest radius.
    fn obstacle_index(&self) -> (SpatialIndex, f64) {
        let pts: Vec<[f64; 2]> = self.obstacles.iter().map(|o| [o.x_m, o.y_m]).collect();
        let r = self
            .obstacles
            .iter()
            .map(|o| o.radius_m)
            .fold(0.0, f64::max);
        (self.index_of(&pts), r)
    }

    /// The robots' index (cells of the sensing range) and their largest radius.
    fn robot_index(&self) -> (SpatialIndex, f64) {
        let pts: Vec<[f64; 2]> = self.robots.iter().map(|r| r.state.position()).collect();
        let r = self.robots.iter().map(|r| r.radius_m()).fold(0.0, f64::max);
        (self.index_of(&pts), r)
    }

    fn index_of(&self, pts: &[[f64; 2]]) -> SpatialIndex {
        let (w, h) = self.map.size_m();
        SpatialIndex::build(pts, w, h, self.params.sensing_range_m.max(1.0))
    }

    /// `min(clearance_m(i), cap)` with `cap` = [`World::clearance_caps_m`]`[i]` (∞ if
    /// missing), from the indices: only the discs and static cells within the cap (or the
    /// sensing range) of robot `i`'s disc are examined, every disc only when the cap is larger
    /// and none is within the sensing range.
    fn clearance_indexed_m(
        &self,
        i: usize,
        ((obstacles, ro), (robots, rr)): &((SpatialIndex, f64), (SpatialIndex, f64)),
        near: &mut Vec<usize>,
    ) -> f64 {
        let cap = self
            .clearance_caps_m
            .get(i)
            .copied()
            .unwrap_or(f64::INFINITY)
            .max(0.0);
        let reach = cap.min(self.params.sensing_range_m.max(1.0));
        let p = self.robots[i].state.position();
        let r = self.robots[i].radius_m();
        let mut c = f64::INFINITY;
        obstacles.near(p, r + ro + reach, near);
        for &k in near.iter() {
            let o = &self.obstacles[k];
            c = c.min(dist(p, [o.x_m, o.y_m]) - r - o.radius_m);
        }
        robots.near(p, r + rr + reach, near);
        for &j in near.iter() {
            if j != i {
                let q = &self.robots[j];
                c = c.min(dist(p, q.state.position()) - r - q.radius_m());
            }
        }
        let discs = if c <= reach || cap <= reach {
            c.min(cap) // every disc nearer than `reach` was examined
        } else {
            // nothing that moves within the sensing range and a larger cap: every disc
            let mut all = f64::INFINITY;
            for o in &self.obstacles {
                all = all.min(dist(p, [o.x_m, o.y_m]) - r - o.radius_m);
            }
            for (j, q) in self.robots.iter().enumerate() {
                if j != i {
                    all = all.min(dist(p, q.state.position()) - r - q.radius_m());
                }
            }
            all.min(cap)
        };
        let static_cap = discs.min(cap).max(0.0) + r;
        discs.min(self.map.clearance_capped_m(p[0], p[1], static_cap) - r)
    }
}

/// How far ahead a robot on a timed plan (or held) looks for a moving obstacle that would meet
/// it where it stands before it leaves its plan to escape, s (chosen: 5, the gate's horizon
/// and extension).
pub const ESCAPE_LOOKAHEAD_S: f64 = 5.0;

/// Whether the disc `o`, at its velocity, comes within `reach_m` + its radius of a robot
/// standing at `s` within `horizon_s`.
fn meets_standing(s: &RobotState, reach_m: f64, o: &ObstacleView, horizon_s: f64) -> bool {
    let (dx, dy) = (o.x_m - s.x_m, o.y_m - s.y_m);
    let v2 = o.vx_mps * o.vx_mps + o.vy_mps * o.vy_mps;
    let t = if v2 > 0.0 {
        (-(dx * o.vx_mps + dy * o.vy_mps) / v2).clamp(0.0, horizon_s)
    } else {
        0.0
    };
    (dx + o.vx_mps * t).hypot(dy + o.vy_mps * t) < reach_m + o.radius_m
}

/// Heading error to the interim goal above which a robot on a timed plan turns in place,
/// rad (chosen: 1.2, about 70°).
pub const PLAN_SPIN_ABOVE_RAD: f64 = 1.2;

/// A robot on a timed plan turning in place does so until its heading error is below this,
/// rad (chosen: 0.5, as the recovery's).
pub const PLAN_SPIN_UNTIL_RAD: f64 = 0.5;

/// A robot on a timed plan turns in place only toward an interim goal farther than this, m
/// (chosen: 0.2).
pub const PLAN_SPIN_MIN_OFFSET_M: f64 = 0.2;

/// Heading error above which an escaping robot turns in place before its local planner drives
/// on, rad (chosen: 0.5).
const SPIN_ABOVE_RAD: f64 = 0.5;

/// The recovery's turn in place toward `target` (a disc robot's turn in place touches
/// nothing): braking to a stop, yaw rate toward the target within the yaw limits; `None` when
/// the heading error is below [`SPIN_ABOVE_RAD`].
fn spin_toward(
    s: &RobotState,
    l: &crate::local::RobotLimits,
    target: [f64; 2],
    dt_s: f64,
) -> Option<(f64, f64)> {
    let bearing = (target[1] - s.y_m).atan2(target[0] - s.x_m);
    let err = crate::local::wrap_angle(bearing - s.theta_rad);
    if err.abs() <= SPIN_ABOVE_RAD {
        return None;
    }
    let (v, _) = l.brake(s, dt_s);
    let dw = l.max_yaw_accel_rps2 * dt_s;
    // the fastest yaw rate that can still stop at the target heading
    let stop = (2.0 * l.max_yaw_accel_rps2 * err.abs()).sqrt();
    let want = err.signum() * stop.min(l.max_yaw_rate_rps);
    let w = want.clamp(s.omega_rps - dw, s.omega_rps + dw);
    Some((v, w))
}

/// What robot `r` shares with the others (see [`super::coordination`]).
fn shared_state(r: &SimRobot) -> SharedState {
    let p = r.state.position();
    let mut path = vec![p];
    path.extend_from_slice(&r.guide.nodes()[r.guide.index() + 1..]);
    SharedState {
        position: p,
        speed_mps: r.state.v_mps,
        path,
        max_speed_mps: r.planner.limits.max_speed_mps,
        max_accel_mps2: r.planner.limits.max_accel_mps2,
        radius_m: r.radius_m(),
    }
}
