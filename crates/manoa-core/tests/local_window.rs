//! Dynamic window (Eq. 21), sampling and rollouts.

use manoa_core::local::{DynamicWindow, RobotLimits, RobotState, Rollouts, WindowParams};
use std::f64::consts::PI;

#[test]
fn window_respects_speed_and_acceleration_limits() {
    let lim = RobotLimits::default();
    let mut s = RobotState::at_rest(0.0, 0.0, 0.0);
    s.v_mps = 0.48;
    s.omega_rps = -0.6;
    let w = DynamicWindow::new(&s, &lim, 0.1);
    assert!((w.v_min_mps - 0.43).abs() < 1e-12);
    assert_eq!(w.v_max_mps, lim.max_speed_mps); // capped at v_max
    assert_eq!(w.omega_min_rps, -lim.max_yaw_rate_rps); // capped at −ω_max
    assert!((w.omega_max_rps - (-0.6 + lim.max_yaw_accel_rps2 * 0.1)).abs() < 1e-12);
    // at rest: v never negative
    let w0 = DynamicWindow::new(&RobotState::at_rest(0.0, 0.0, 0.0), &lim, 0.1);
    assert_eq!(w0.v_min_mps, 0.0);
}

#[test]
fn sampling_includes_ends_and_zero_yaw_rate() {
    let w = DynamicWindow {
        v_min_mps: 0.013,
        v_max_mps: 0.057,
        omega_min_rps: -0.0349,
        omega_max_rps: 0.0351,
    };
    let mut out = Vec::new();
    w.sample(0.01, 0.01, &mut out);
    let vs: Vec<f64> = out.iter().map(|c| c.0).collect();
    assert!(vs.iter().all(|&v| (0.013..=0.057).contains(&v)));
    assert!(out.iter().any(|c| c.1 == 0.0));
    assert!(out.iter().any(|c| c.0 == 0.013 && c.1 == -0.0349));
    assert!(out.iter().any(|c| c.0 == 0.057 && c.1 == 0.0351));
    // 0.013, 0.02..0.05, 0.057 = 6 speeds; −0.0349, −0.03..0.03, 0.0351 = 9 yaw rates
    assert_eq!(out.len(), 6 * 9);
}

#[test]
fn rollouts_follow_the_exact_arc() {
    let p = WindowParams::default();
    let s = RobotState::at_rest(1.0, 2.0, 0.3);
    let cmds = [(0.5, 0.0), (0.5, 0.4), (0.0, 0.4)];
    let mut r = Rollouts::default();
    r.generate(&s, &cmds, p.steps(), p.dt_s);
    assert_eq!(r.len(), 3);
    assert_eq!(r.poses(), 31);
    assert!((r.horizon_s() - 3.0).abs() < 1e-12);
    // straight line
    let e = r.end(0);
    assert!((e[0] - (1.0 + 1.5 * 0.3f64.cos())).abs() < 1e-12);
    assert!((e[1] - (2.0 + 1.5 * 0.3f64.sin())).abs() < 1e-12);
    // arc of radius v/ω = 1.25 about the centre left of the robot
    let (cx, cy) = (1.0 - 1.25 * 0.3f64.sin(), 2.0 + 1.25 * 0.3f64.cos());
    for k in 0..31 {
        let [x, y] = r.pose(1, k);
        assert!(((x - cx).hypot(y - cy) - 1.25).abs() < 1e-9);
        let th = 0.3 + 0.4 * 0.1 * k as f64;
        assert!((x - (cx + 1.25 * th.sin())).abs() < 1e-9);
    }
    assert!((r.theta_end_rad[1] - (0.3 + 1.2)).abs() < 1e-12);
    // turning on the spot
    assert_eq!(r.end(2), [1.0, 2.0]);
    // every step matches RobotState::advanced
    let mut q = s;
    for _ in 0..30 {
        q = q.advanced(0.5, 0.4, 0.1);
    }
    assert!((q.x_m - r.end(1)[0]).abs() < 1e-9 && (q.y_m - r.end(1)[1]).abs() < 1e-9);
    // bounding box contains all poses
    let bb = r.bbox_m[1];
    assert!((0..31).all(|k| (bb[0]..=bb[2]).contains(&r.pose(1, k)[0])));
    let _ = PI;
}

#[test]
fn matched_window_has_about_8000_rollouts() {
    let lim = RobotLimits {
        max_speed_mps: 1.0,
        max_accel_mps2: 100.0,
        max_yaw_accel_rps2: 100.0,
        ..RobotLimits::default()
    };
    let mut s = RobotState::at_rest(0.0, 0.0, 0.0);
    s.v_mps = 0.5;
    let w = DynamicWindow::new(&s, &lim, 0.1);
    let mut out = Vec::new();
    w.sample(0.01, 1f64.to_radians(), &mut out);
    assert_eq!(out.len(), 101 * 81);
}

#[test]
fn braking_decelerates_at_the_limit() {
    let lim = RobotLimits::default();
    let mut s = RobotState::at_rest(0.0, 0.0, 0.0);
    s.v_mps = 0.03;
    s.omega_rps = 0.5;
    let (v, w) = lim.brake(&s, 0.1);
    assert_eq!(v, 0.0);
    assert!((w - (0.5 - lim.max_yaw_accel_rps2 * 0.1).max(0.0)).abs() < 1e-12);
}
