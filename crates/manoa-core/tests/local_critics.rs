//! Each critic against hand-computed values; the evaluator; the presets.

use manoa_core::GridMap;
use manoa_core::local::critics::{
    ClearanceCritic, Critic, DangerZoneCritic, GoalDistanceCritic, HeadingCritic,
    PathFollowingCritic, Score, VelocityCritic,
};
use manoa_core::local::{
    Evaluator, LocalContext, Normalization, Observation, ObstacleView, Predict, Prediction,
    RobotLimits, RobotState, Rollouts, WindowParams, dwa, idwa,
};
use std::f64::consts::{FRAC_PI_2, PI};

struct Setup {
    map: GridMap,
    state: RobotState,
    rollouts: Rollouts,
    obstacles: Vec<ObstacleView>,
    start: [f64; 2],
    goal: [f64; 2],
    predict: bool,
    /// Obstacles predicted with reflections off the map (when `predict`).
    reflect: bool,
}

impl Setup {
    fn new(state: RobotState, cmds: &[(f64, f64)]) -> Self {
        let mut rollouts = Rollouts::default();
        rollouts.generate(&state, cmds, 30, 0.1);
        Setup {
            map: GridMap::new(20, 20, 1.0).unwrap(),
            state,
            rollouts,
            obstacles: Vec::new(),
            start: [state.x_m, state.y_m],
            goal: [10.0, 5.0],
            predict: false,
            reflect: false,
        }
    }

    /// The shared prediction over the 30 rollout poses and a 2 s extension.
    fn prediction(&self) -> Prediction {
        let mode = match (self.predict, self.reflect) {
            (false, _) => Predict::Snapshot,
            (true, false) => Predict::ConstantVelocity,
            (true, true) => Predict::Reflect,
        };
        // the reflected prediction depends on its length (a disc that cannot reach a wall in
        // that time goes straight): the clearance critic's own, 30 poses without extension
        let poses = if self.reflect { 30 } else { 50 };
        Prediction::new(&self.map, &self.obstacles, mode, poses, 0.1)
    }

    fn ctx<'a>(&'a self, prediction: &'a Prediction) -> LocalContext<'a> {
        LocalContext {
            map: &self.map,
            state: self.state,
            limits: RobotLimits::default(),
            interim_start_m: self.start,
            interim_goal_m: self.goal,
            obstacles: &self.obstacles,
            prediction,
            rollouts: &self.rollouts,
        }
    }

    fn score(&self, critic: &mut dyn Critic) -> Vec<Score> {
        let p = self.prediction();
        let ctx = self.ctx(&p);
        critic.prepare(&ctx);
        let mut out = vec![Score::Value(f64::NAN); self.rollouts.len()];
        critic.score(&ctx, &mut out);
        out
    }
}

fn val(s: Score) -> f64 {
    s.value().expect("legal")
}

fn close(a: f64, b: f64) {
    assert!((a - b).abs() < 1e-9, "{a} != {b}");
}

#[test]
fn heading_hand_values() {
    let s = Setup::new(RobotState::at_rest(5.0, 5.0, 0.0), &[(0.0, 0.0)]);
    close(val(s.score(&mut HeadingCritic)[0]), PI);
    let mut s2 = Setup::new(RobotState::at_rest(5.0, 5.0, 0.0), &[(0.0, 0.0)]);
    s2.goal = [5.0, 10.0];
    close(val(s2.score(&mut HeadingCritic)[0]), FRAC_PI_2);
    s2.goal = [0.0, 5.0]; // behind
    close(val(s2.score(&mut HeadingCritic)[0]), 0.0);
}

#[test]
fn velocity_and_goal_distance_hand_values() {
    let s = Setup::new(
        RobotState::at_rest(5.0, 5.0, 0.0),
        &[(0.5, 0.0), (0.0, 0.0)],
    );
    let v = s.score(&mut VelocityCritic);
    close(val(v[0]), 0.5);
    close(val(v[1]), 0.0);
    // Eq. 31: 1.5·5 − |(6.5, 5) − (10, 5)| = 7.5 − 3.5
    let g = s.score(&mut GoalDistanceCritic);
    close(val(g[0]), 4.0);
    close(val(g[1]), 2.5);
}

#[test]
fn path_following_hand_values() {
    let mut s = Setup::new(
        RobotState::at_rest(5.0, 5.0, FRAC_PI_2),
        &[(0.5, 0.0), (0.0, 0.0)],
    );
    s.goal = [11.0, 5.0];
    let p = s.score(&mut PathFollowingCritic);
    // end (5, 6.5): projection p = 0 ≤ 0 → P = start, dist_line0 = 1.5; 6/3 − 1.5
    close(val(p[0]), 0.5);
    // end = start: dist_line0 = 5·0.2 = 1
    close(val(p[1]), 1.0);
    // beyond the goal: P = goal
    let mut s2 = Setup::new(RobotState::at_rest(10.5, 5.0, 0.0), &[(0.5, 0.0)]);
    s2.start = [5.0, 5.0];
    s2.goal = [11.0, 5.0];
    close(val(s2.score(&mut PathFollowingCritic)[0]), 2.0 - 1.0);
}

#[test]
fn clearance_hand_values_and_gate() {
    let mut s = Setup::new(
        RobotState::at_rest(5.0, 5.0, 0.0),
        &[(0.5, 0.0), (1.0, 0.0)],
    );
    s.obstacles.push(ObstacleView {
        x_m: 8.5,
        y_m: 5.0,
        vx_mps: 0.0,
        vy_mps: 0.0,
        radius_m: 0.5,
    });
    let mut c = ClearanceCritic::new(2.0);
    let out = s.score(&mut c);
    // end (6.5, 5): 2.0 − 0.3 − 0.5
    close(val(out[0]), 1.2);
    assert_eq!(out[1], Score::Illegal("collision"));
    // a static wall: robot 1 m from the border, heading at it
    let s2 = Setup::new(RobotState::at_rest(1.0, 5.0, PI), &[(0.0, 0.0), (0.5, 0.0)]);
    let out2 = s2.score(&mut c);
    close(val(out2[0]), 0.7);
    assert_eq!(out2[1], Score::Illegal("collision"));
}

#[test]
fn a_growing_disc_counts_once_it_comes_within_the_cap() {
    // 2.1 m beyond the cap's reach without growth; 0.1 m/s of growth over 3 s brings it to 1.8 m
    for predict in [false, true] {
        let mut s = Setup::new(RobotState::at_rest(5.0, 5.0, 0.0), &[(0.0, 0.0)]);
        s.predict = predict;
        s.obstacles.push(ObstacleView {
            x_m: 7.9,
            y_m: 5.0,
            vx_mps: 0.0,
            vy_mps: 0.0,
            radius_m: 0.5,
        });
        let mut c = ClearanceCritic::new(2.0);
        close(val(s.score(&mut c)[0]), 2.0);
        c.growth_mps = 0.1;
        close(val(s.score(&mut c)[0]), 2.9 - 0.8 - 0.3);
    }
}

#[test]
fn prediction_sees_what_the_snapshot_misses() {
    let mut s = Setup::new(RobotState::at_rest(5.0, 5.0, 0.0), &[(0.5, 0.0)]);
    s.obstacles.push(ObstacleView {
        x_m: 9.0,
        y_m: 5.0,
        vx_mps: -0.6,
        vy_mps: 0.0,
        radius_m: 0.5,
    });
    let mut c = ClearanceCritic::new(2.0);
    close(val(s.score(&mut c)[0]), 1.7); // snapshot: (9 − 6.5) − 0.8
    s.predict = true;
    assert_eq!(s.score(&mut c)[0], Score::Illegal("collision")); // it arrives at 7.2
}

#[test]
fn danger_zone_prefers_the_evasive_candidate() {
    let mut st = RobotState::at_rest(5.0, 5.0, 0.0);
    st.v_mps = 0.1;
    let mut s = Setup::new(st, &[(0.1, 0.0), (0.1, 0.5)]);
    s.obstacles.push(ObstacleView {
        x_m: 5.95,
        y_m: 5.0,
        vx_mps: -0.2,
        vy_mps: 0.0,
        radius_m: 0.2,
    });
    let out = s.score(&mut DangerZoneCritic::default());
    // straight: both end on the x axis 0.05 m apart, the obstacle dead ahead on the
    // bisector: dist 0.05, angl 0 → 0.5·0.05
    close(val(out[0]), 0.025);
    // evasive: hand-computed from Eqs. 40–43
    let (xe, ye) = (
        5.0 + 0.4 * 0.75f64.sin() * 0.75f64.cos(),
        5.0 + 0.4 * 0.75f64.sin().powi(2),
    );
    let (ox, oy) = (5.95 - 0.6, 5.0);
    let de = (xe - ox).hypot(ye - oy);
    let theta7 = (oy - ye).atan2(ox - xe);
    let angl = (0.75 - theta7).abs();
    close(val(out[1]), 0.5 * de + 0.5 * angl);
    assert!(val(out[1]) > val(out[0]));
    // far obstacles are safe: dist = |x0 − o|, angl = π/2 for every candidate
    s.obstacles[0].x_m = 9.0;
    let far = s.score(&mut DangerZoneCritic::default());
    close(val(far[0]), 0.5 * 4.0 + 0.5 * FRAC_PI_2);
    close(val(far[1]), val(far[0]));
}

#[test]
fn danger_zone_static_cells() {
    let mut s = Setup::new(
        RobotState::at_rest(5.2, 5.5, 0.0),
        &[(0.0, 0.0), (0.0, 40f64.to_radians())],
    );
    s.map.set_blocked(6, 5, true);
    let out = s.score(&mut DangerZoneCritic::default());
    close(val(out[0]), 0.5 * 0.8); // pointing at the cell: angl 0
    close(val(out[1]), 0.5 * 0.8 + 0.5 * FRAC_PI_2); // turned away (1.05 rad > 0.88 half-width)
}

#[test]
fn evaluator_min_max_and_single_candidate() {
    let s = Setup::new(
        RobotState::at_rest(5.0, 5.0, 0.0),
        &[(0.0, 0.0), (0.25, 0.0), (0.5, 0.0)],
    );
    let mut ev = Evaluator::new(Normalization::MinMax).with(Box::new(VelocityCritic), 1.0);
    let out = ev.evaluate(&s.ctx(&s.prediction()), true);
    assert_eq!(out.best, Some(2));
    let e = out.evaluation.unwrap();
    assert_eq!(e.rows[1].normalized, vec![0.5]);
    assert_eq!(e.rows[1].raw, vec![0.25]);
    let s1 = Setup::new(RobotState::at_rest(5.0, 5.0, 0.0), &[(0.25, 0.0)]);
    let o1 = ev.evaluate(&s1.ctx(&s1.prediction()), true);
    assert_eq!(o1.best, Some(0));
    assert_eq!(o1.evaluation.unwrap().rows[0].normalized, vec![0.0]);
    // sum-to-one
    let mut ev2 = Evaluator::new(Normalization::SumToOne).with(Box::new(VelocityCritic), 1.0);
    let e2 = ev2
        .evaluate(&s.ctx(&s.prediction()), true)
        .evaluation
        .unwrap();
    close(e2.rows[2].normalized[0], 0.5 / 0.75);
}

#[test]
fn weight_zero_disables_but_gates_still_reject() {
    let mut s = Setup::new(
        RobotState::at_rest(5.0, 5.0, 0.0),
        &[(0.5, 0.0), (1.0, 0.0)],
    );
    s.obstacles.push(ObstacleView {
        x_m: 8.5,
        y_m: 5.0,
        vx_mps: 0.0,
        vy_mps: 0.0,
        radius_m: 0.5,
    });
    let mut ev = Evaluator::new(Normalization::MinMax)
        .with(Box::new(ClearanceCritic::new(2.0)), 0.0)
        .with(Box::new(VelocityCritic), 1.0)
        .with(Box::new(HeadingCritic), 0.0);
    let out = ev.evaluate(&s.ctx(&s.prediction()), true);
    assert_eq!(out.best, Some(0));
    assert_eq!(out.rejections, vec![("clearance", "collision", 1)]);
    assert_eq!(
        out.evaluation.unwrap().critics,
        vec!["clearance", "velocity"]
    );
}

#[test]
fn planner_brakes_when_nothing_is_admissible() {
    let map = GridMap::new(20, 20, 1.0).unwrap();
    let mut p = idwa(RobotLimits::default(), WindowParams::default());
    assert_eq!(p.label(), "IDWA");
    assert_eq!(
        dwa(RobotLimits::default(), WindowParams::default()).label(),
        "DWA"
    );
    let mut st = RobotState::at_rest(5.0, 5.0, 0.0);
    st.v_mps = 0.3;
    st.omega_rps = 0.1;
    // a ring of obstacles closing in
    let obstacles: Vec<ObstacleView> = (0..12)
        .map(|k| {
            let a = k as f64 * PI / 6.0;
            ObstacleView {
                x_m: 5.0 + 1.0 * a.cos(),
                y_m: 5.0 + 1.0 * a.sin(),
                vx_mps: -0.3 * a.cos(),
                vy_mps: -0.3 * a.sin(),
                radius_m: 0.3,
            }
        })
        .collect();
    let obs = Observation {
        map: &map,
        state: st,
        interim_start_m: [5.0, 5.0],
        interim_goal_m: [15.0, 5.0],
        obstacles: &obstacles,
    };
    let d = p.command(&obs, true);
    assert!(d.braking);
    assert_eq!(d.admissible, 0);
    close(d.v_mps, 0.25);
    assert!(d.omega_rps.abs() < 0.1);
    assert_eq!(d.rejections[0].0, "clearance");
}

/// A head-on obstacle (r 0.5 m, 0.5 m/s) 1.2 m from the robot's disc, the robot at rest.
fn head_on(x_m: f64) -> Setup {
    let mut s = Setup::new(
        RobotState::at_rest(5.0, 5.0, 0.0),
        &[(0.0, 0.0), (0.05, 0.0)],
    );
    s.obstacles.push(ObstacleView {
        x_m,
        y_m: 5.0,
        vx_mps: -0.5,
        vy_mps: 0.0,
        radius_m: 0.5,
    });
    s.predict = true;
    s
}

#[test]
fn contact_tiers_keep_the_latest_touch() {
    // gap(t) = 1.2 − 0.5·t standing, 1.2 − 0.55·t creeping: both meet the 0.2 m margin
    // within 3 s, so classic DWA rejects both
    let s = head_on(7.0);
    let mut c = ClearanceCritic::new(2.0);
    let out = s.score(&mut c);
    assert!(out.iter().all(|o| *o == Score::Illegal("collision")));
    // tiers: the first touch (gap ≤ 0.02 m) comes at 2.4 s standing, 2.2 s creeping; the
    // standing one stays, scored by its minimum gap over 3 s, 1.2 − 1.5
    c.tiered = true;
    let out = s.score(&mut c);
    close(val(out[0]), -0.3);
    assert_eq!(out[1], Score::Illegal("collision"));
    // a touch within the braking time (0 m/s: dt = 0.1 s) leaves nothing: maximum braking
    let s = head_on(5.83);
    let out = s.score(&mut c);
    assert!(out.iter().all(|o| *o == Score::Illegal("collision")));
}

#[test]
fn extension_checks_moving_obstacles_past_the_rollout() {
    // gap(t) = 2.2 − 0.5·t: the margin is met at 4 s, after Δt = 3 s
    let s = head_on(8.0);
    let mut c = ClearanceCritic::new(2.0);
    close(val(s.score(&mut c)[0]), 0.7);
    c.extension_s = 2.0;
    assert_eq!(s.score(&mut c)[0], Score::Illegal("collision"));
}

#[test]
fn reflection_prediction_matches_the_simulator() {
    use manoa_core::sim::MovingObstacle;
    // an obstacle heading away from the robot towards the border comes back after it
    let mut s = Setup::new(RobotState::at_rest(5.0, 2.4, 0.0), &[(0.0, 0.0)]);
    let o = MovingObstacle {
        x_m: 5.0,
        y_m: 0.9,
        vx_mps: 0.0,
        vy_mps: -0.5,
        radius_m: 0.3,
    };
    s.obstacles.push(o.view());
    s.predict = true;
    let mut c = ClearanceCritic::new(2.0);
    // straight line: the nearest pose is the first, y = 0.85: 1.55 − 0.6
    close(val(s.score(&mut c)[0]), 0.95);
    s.reflect = true;
    let mut m = o;
    let mut want = f64::INFINITY;
    for _ in 0..30 {
        m.step(&s.map, 0.1);
        want = want.min((2.4 - m.y_m).hypot(5.0 - m.x_m) - 0.6);
    }
    assert!(want < 0.9, "it must come back ({want})");
    close(val(s.score(&mut c)[0]), want);
}

/// The clearance critic's scores (cap 2 m, set up by `configure`) of rollouts of `cmds` (3 s at
/// 0.1 s) from `state` towards `goal`, with no moving obstacles.
fn clearance_scores(
    map: &GridMap,
    state: RobotState,
    goal: [f64; 2],
    cmds: &[(f64, f64)],
    configure: impl Fn(&mut ClearanceCritic),
) -> Vec<Score> {
    let mut rollouts = Rollouts::default();
    rollouts.generate(&state, cmds, 30, 0.1);
    let prediction = Prediction::new(map, &[], Predict::ConstantVelocity, 30, 0.1);
    let ctx = LocalContext {
        map,
        state,
        limits: RobotLimits::default(),
        interim_start_m: [state.x_m, state.y_m],
        interim_goal_m: goal,
        obstacles: &[],
        prediction: &prediction,
        rollouts: &rollouts,
    };
    let mut c = ClearanceCritic::new(2.0);
    configure(&mut c);
    c.prepare(&ctx);
    let mut out = vec![Score::Value(f64::NAN); rollouts.len()];
    c.score(&ctx, &mut out);
    out
}

#[test]
fn clearance_from_the_distance_field_equals_the_square_scan() {
    // a 0.1 m map with walls and blocks near the robot, rollouts of every kind
    let mut map = GridMap::new(100, 80, 0.1).unwrap();
    for j in 0..80 {
        map.set_blocked(60, j, !(35..=47).contains(&j));
    }
    for i in 20..30 {
        map.set_blocked(i, 52, true);
    }
    let state = RobotState {
        x_m: 4.0,
        y_m: 4.1,
        theta_rad: 0.3,
        v_mps: 0.4,
        omega_rps: 0.1,
    };
    let cmds: Vec<(f64, f64)> = (0..9)
        .flat_map(|a| (0..7).map(move |b| (0.1 * a as f64, -0.6 + 0.2 * b as f64)))
        .collect();
    let run = |field_cells: i64| {
        clearance_scores(&map, state, [9.0, 4.1], &cmds, |c| {
            c.field_cells = field_cells
        })
    };
    let (scan, field) = (run(i64::MAX), run(0));
    let mut illegal = 0;
    for (a, b) in scan.iter().zip(&field) {
        match (a, b) {
            (Score::Value(x), Score::Value(y)) => assert!((x - y).abs() < 1e-9, "{x} vs {y}"),
            (Score::Illegal(_), Score::Illegal(_)) => illegal += 1,
            other => panic!("differ: {other:?}"),
        }
    }
    assert!(illegal < scan.len(), "some rollouts are admissible");
}

#[test]
fn clearance_bounded_by_the_distance_transform_equals_the_full_sum_bit_for_bit() {
    // a 0.03 m map with ragged walls (a SLAM map's: every row of a wall ends a cell or two off)
    // and a speckled block, a robot in the aisle between, rollouts of every kind
    let mut rng = manoa_core::rng_from_seed(23);
    use rand::RngExt;
    for trial in 0..6 {
        let mut map = GridMap::new(200, 160, 0.03).unwrap();
        for j in 0..160 {
            let (a, b) = (60 + rng.random_range(0..3), 140 - rng.random_range(0..3));
            for i in 0..a {
                map.set_blocked(i, j, true);
            }
            for i in b..200 {
                map.set_blocked(i, j, true);
            }
        }
        for _ in 0..40 {
            map.set_blocked(rng.random_range(90..110), rng.random_range(100..120), true);
        }
        let state = RobotState {
            x_m: 2.3 + 0.02 * trial as f64,
            y_m: 1.2,
            theta_rad: 1.2 + 0.1 * trial as f64,
            v_mps: 0.4,
            omega_rps: 0.1,
        };
        let cmds: Vec<(f64, f64)> = (0..9)
            .flat_map(|a| (0..9).map(move |b| (0.1 * a as f64, -0.8 + 0.2 * b as f64)))
            .collect();
        let run = |bounds_rects: usize| {
            clearance_scores(&map, state, [2.3, 4.0], &cmds, |c| {
                c.bounds_rects = bounds_rects
            })
        };
        let (full, bounded) = (run(usize::MAX), run(0));
        let mut values = 0;
        for (a, b) in full.iter().zip(&bounded) {
            match (a, b) {
                (Score::Value(x), Score::Value(y)) => {
                    assert_eq!(x.to_bits(), y.to_bits(), "trial {trial}: {x} vs {y}");
                    values += 1;
                }
                (Score::Illegal(p), Score::Illegal(q)) => assert_eq!(p, q),
                other => panic!("trial {trial} differs: {other:?}"),
            }
        }
        assert!(values > 0, "some rollouts are admissible");
    }
}
