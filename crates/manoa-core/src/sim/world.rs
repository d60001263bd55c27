//! The simulated world: the static map, the robots with their planners and guides, the
//! moving obstacles, and one fixed-dt step from a single snapshot.

use super::coordination::{Coordination, SharedState};
use super::obstacles::{MovingObstacle, sense};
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
    /// The scenario's global planner found no path for it: it stays at its start (an outcome,
    /// not an error).
    #[serde(rename = "no_path")]
    NoPath,
}

impl RunStatus {
    /// `"reached"`, `"collision"`, `"timeout"`, `"no_path"` (or `"running"`).
    pub fn as_str(self) -> &'static str {
        match self {
            RunStatus::Running => "running",
            RunStatus::Reached => "reached",
            RunStatus::Collision => "collision",
            RunStatus::Timeout => "timeout",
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
        }
    }

    /// The robot's radius, m.
    pub fn radius_m(&self) -> f64 {
        self.planner.limits.radius_m
    }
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
        }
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
        if let Some(c) = &mut self.coordination {
            let shared: Vec<Option<SharedState>> = self
                .robots
                .iter()
                .map(|r| (r.status == RunStatus::Running).then(|| shared_state(r)))
                .collect();
            c.decide(&shared, dt);
        }
        for (i, robot) in self.robots.iter_mut().enumerate() {
            if robot.status != RunStatus::Running {
                cmds.push((0.0, 0.0));
                continue;
            }
            let p = robot.state.position();
            seen.clear();
            sense(&self.obstacles, p, range, &mut seen);
            for (j, (s, r)) in snapshot.iter().enumerate() {
                if j != i && dist(p, s.position()) - r <= range {
                    seen.push(ObstacleView {
                        x_m: s.x_m,
                        y_m: s.y_m,
                        vx_mps: s.v_mps * s.theta_rad.cos(),
                        vy_mps: s.v_mps * s.theta_rad.sin(),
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
            let (s_i, g_i) = robot.guide.segment();
            let obs = Observation {
                map: &self.map,
                state: robot.state,
                interim_start_m: s_i,
                interim_goal_m: g_i,
                obstacles: &seen,
            };
            let d = robot.planner.command(&obs, false);
            let holding = self
                .coordination
                .as_ref()
                .is_some_and(|c| c.holding[i] && !c.params.keep_out);
            if holding {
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
        let judged: Vec<RunStatus> = (0..self.robots.len())
            .map(|i| {
                let r = &self.robots[i];
                if r.status != RunStatus::Running {
                    r.status
                } else if self.clearance_m(i) <= 0.0 {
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
    }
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
