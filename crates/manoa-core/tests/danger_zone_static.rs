//! The danger-zone term's static cells (Eqs. 44–46), computed once per cycle (a distance-field
//! look-up, one distance sum, interval counts), against the plain per-candidate loop over the
//! cells on random maps at several resolutions: the same values.

use manoa_core::GridMap;
use manoa_core::local::critics::danger_zone::braking_distance_m;
use manoa_core::local::critics::{Critic, DangerZoneCritic, Score};
use manoa_core::local::{
    LocalContext, Predict, Prediction, RobotLimits, RobotState, Rollouts, wrap_angle,
};
use rand::RngExt;
use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2};

/// Eqs. 44–46 as the plain loop: every candidate over every blocked cell within `brak0`.
fn reference(ctx: &LocalContext<'_>) -> Vec<f64> {
    let l = &ctx.limits;
    let map = ctx.map;
    let res = map.resolution_m();
    let (x0, y0) = (ctx.state.x_m, ctx.state.y_m);
    let b = braking_distance_m(ctx.state.v_mps, l.max_accel_mps2, l.safety_distance_m);
    let mut cells = Vec::new();
    let (i0, i1) = (
        ((x0 - b) / res).floor() as i64,
        ((x0 + b) / res).floor() as i64,
    );
    let (j0, j1) = (
        ((y0 - b) / res).floor() as i64,
        ((y0 + b) / res).floor() as i64,
    );
    for j in j0..=j1 {
        for i in i0..=i1 {
            if !map.is_blocked(i, j) {
                continue;
            }
            let (lx, ly) = (i as f64 * res, j as f64 * res);
            let dx = (lx - x0).max(0.0).max(x0 - lx - res);
            let dy = (ly - y0).max(0.0).max(y0 - ly - res);
            let d = dx.hypot(dy);
            if d > b {
                continue;
            }
            let (cx, cy) = (lx + 0.5 * res, ly + 0.5 * res);
            let dc = (cx - x0).hypot(cy - y0);
            let half = ((l.radius_m + res * FRAC_1_SQRT_2) / dc.max(1e-12))
                .min(1.0)
                .asin();
            cells.push((d, (cy - y0).atan2(cx - x0), half));
        }
    }
    let ro = ctx.rollouts;
    (0..ro.len())
        .map(|c| {
            if cells.is_empty() {
                return 0.0;
            }
            let theta1 = wrap_angle(ctx.state.theta_rad + 0.5 * ro.omega_rps[c] * ro.horizon_s());
            let (mut sd, mut sa) = (0.0, 0.0);
            for &(d, bearing, half) in &cells {
                sd += d;
                sa += if wrap_angle(bearing - theta1).abs() <= half {
                    0.0
                } else {
                    FRAC_PI_2
                };
            }
            let n = cells.len() as f64;
            0.5 * sd / n + 0.5 * sa / n
        })
        .collect()
}

#[test]
fn the_static_cells_once_per_cycle_give_the_per_candidate_loop_values() {
    let mut rng = manoa_core::rng_from_seed(11);
    let (mut compared, mut with_cells) = (0, 0);
    for &res in &[1.0, 0.2, 0.05] {
        let cells = (8.0 / res) as usize;
        let mut map = GridMap::new(cells, cells, res).unwrap();
        // random blocks of 0.4 m (or one cell)
        let side = ((0.4 / res) as usize).max(1);
        for _ in 0..12 {
            let (i, j) = (
                rng.random_range(0..cells - side),
                rng.random_range(0..cells - side),
            );
            for jj in j..j + side {
                for ii in i..i + side {
                    map.set_blocked(ii, jj, true);
                }
            }
        }
        for _ in 0..40 {
            let (x, y) = (rng.random_range(0.05..7.95), rng.random_range(0.05..7.95));
            let mut state = RobotState::at_rest(x, y, rng.random_range(-3.1..3.1));
            state.v_mps = rng.random_range(0.0..0.5);
            let cmds: Vec<(f64, f64)> = (0..73)
                .map(|k| (0.2, -0.7 + 1.4 * k as f64 / 72.0))
                .collect();
            let mut rollouts = Rollouts::default();
            rollouts.generate(&state, &cmds, 30, 0.1);
            let prediction = Prediction::new(&map, &[], Predict::ConstantVelocity, 30, 0.1);
            let ctx = LocalContext {
                map: &map,
                state,
                limits: RobotLimits::default(),
                interim_start_m: [x, y],
                interim_goal_m: [4.0, 4.0],
                obstacles: &[],
                prediction: &prediction,
                rollouts: &rollouts,
            };
            let mut critic = DangerZoneCritic::default();
            critic.prepare(&ctx);
            let mut out = vec![Score::Value(f64::NAN); rollouts.len()];
            critic.score(&ctx, &mut out);
            let want = reference(&ctx);
            with_cells += usize::from(want.iter().any(|&w| w != 0.0));
            for (got, want) in out.iter().zip(want) {
                let got = got.value().unwrap();
                assert!(
                    (got - want).abs() < 1e-9,
                    "res {res}, at ({x}, {y}): {got} vs {want}"
                );
                compared += 1;
            }
        }
    }
    assert_eq!(compared, 3 * 40 * 73);
    assert!(
        with_cells >= 30,
        "{with_cells} poses had static cells within brak0"
    );
}
