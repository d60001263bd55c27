//! Deviation-from-the-danger-zone term `devi_danger(v, ω)` (paper Eqs. 32–46). Higher is
//! better. Our reading of the OCR-garbled equations (recorded in `docs/paper-notes.md`):
//!
//! * Braking distance now, Eq. 32: `brak0 = max(v0²/(2·a_v,max), 5·r_obstacle)`.
//! * Every sensed moving obstacle `j` enters the means. If `|x0 − o_j| > brak0` it is safe:
//!   `dist_j = |x0 − o_j|`, `angl_j = π/2` (Eqs. 33–34).
//! * A moving obstacle within `brak0` (Eqs. 36–43): `θ2 = θ_obs,j − π`, `θ3` = bearing from
//!   `x0` to `o_j`, `θ1` = the candidate's direction of travel over `Δt` (the chord of the
//!   arc, `θ0 + ω·Δt/2`). The *danger cone* is the smaller arc between `θ1` and `θ2`, widened
//!   on both sides by the obstacle's angular half-width `asin((r + r_j + r_obstacle)/|x0 − o_j|)`
//!   (without it a head-on obstacle, `θ1 = θ2 = θ3`, would fall in an empty open interval).
//!   If `θ3` lies in the cone the candidate is judged after `Δt`: `dist_j = |x_end − o_j,end|`
//!   (Eq. 40, `o_j,end` predicted at constant velocity), and, if that is within the end
//!   braking distance `max(v²/(2·a_v,max), 5·r_obstacle)` (Eq. 39), `angl_j` = the angular
//!   distance between the bearing `θ7` from `x_end` to `o_j,end` and the bisector of the cone
//!   between `θ5` (the heading at `x_end`) and `θ6 = θ2` (Eqs. 41–43, the bisector of the
//!   smaller arc), else `π/2`. Outside the cone: `dist_j = |x0 − o_j|`, `angl_j = π/2`
//!   (Eqs. 37–38).
//! * A static obstacle within `brak0` (Eqs. 44–46): every blocked cell (the outside of the map
//!   included) whose square lies within `brak0` of `x0`; the cone collapses (`θ2 = θ1`),
//!   `dist_j` = the distance from `x0` to the square, `angl_j = 0` if `θ1` points at the
//!   cell centre within its angular half-width `asin((r + res·√2/2)/|x0 − c_j|)`, else `π/2`.
//!   A moving obstacle at rest (speed < 1e-9 m/s) is treated the same way.
//!
//! **Cost** (the same values, computed differently): the static cells enter once per cycle,
//! not once per candidate. One look-up in the map's distance field (computed once per map)
//! skips them all when `x0`'s clearance exceeds `brak0` (the usual case in open space). Their
//! distances enter the means as one sum (it does not depend on the candidate), and their angle
//! terms as the number of cells whose angular interval `[bearing − half, bearing + half]`
//! contains the candidate's `θ1`, found by two binary searches in the sorted interval ends —
//! `O(log S)` per candidate instead of `O(S)` for `S` cells (S grows as 1/res²: about 1,200
//! cells within 1 m on a 0.05 m map). The moving obstacles' sums are taken obstacle by obstacle
//! across all candidates (each candidate's sum still in the obstacles' order: the same bits), so
//! an obstacle whose term does not depend on the candidate is one vector add.
//! * `devi_danger = β1·mean_j dist_j + β2·mean_j angl_j` (Eq. 35, β1 = β2 = 0.5); 0 when no
//!   obstacle enters the means. Angles are wrapped to `[−π, π)`. Units: a mix of metres and
//!   radians, as in the paper (normalization makes the mix harmless).
//!
//! Moving obstacles are always predicted here (their headings are the point of the term).

use super::params::finite;
use super::{Critic, CriticDef, CriticParams, Score};
use crate::local::context::{LocalContext, dist};
use crate::local::robot::wrap_angle;
use std::f64::consts::FRAC_PI_2;

/// Eq. 32's factor on `r_obstacle` for the minimum braking distance (paper: 5).
pub const MIN_BRAKING_FACTOR: f64 = 5.0;

/// The static cells within the braking distance of one cycle, reduced to what the candidates
/// need: the sum of their distances and their angular intervals (wrapped to `[−π, π]`, an
/// interval across ±π split in two), as sorted starts and sorted ends.
#[derive(Debug, Clone, Default)]
struct StaticCells {
    count: usize,
    dist_sum_m: f64,
    starts: Vec<f64>,
    ends: Vec<f64>,
}

impl StaticCells {
    fn clear(&mut self) {
        self.count = 0;
        self.dist_sum_m = 0.0;
        self.starts.clear();
        self.ends.clear();
    }

    /// Adds a cell at distance `d` (m) seen at `bearing` with angular half-width `half`.
    fn push(&mut self, d: f64, bearing: f64, half: f64) {
        use std::f64::consts::PI;
        self.count += 1;
        self.dist_sum_m += d;
        let lo = bearing - half;
        let hi = bearing + half;
        // bearing ∈ [−π, π], half ∈ [0, π/2]: the interval crosses at most one of ±π
        if lo < -PI {
            self.add(lo + 2.0 * PI, PI);
            self.add(-PI, hi);
        } else if hi > PI {
            self.add(lo, PI);
            self.add(-PI, hi - 2.0 * PI);
        } else {
            self.add(lo, hi);
        }
    }

    fn add(&mut self, lo: f64, hi: f64) {
        self.starts.push(lo);
        self.ends.push(hi);
    }

    fn finish(&mut self) {
        self.starts.sort_unstable_by(f64::total_cmp);
        self.ends.sort_unstable_by(f64::total_cmp);
    }

    /// How many cells' intervals contain the angle `x` (in `[−π, π)`): the starts at or below
    /// `x` less the ends below it. A cell split across ±π is counted once (its parts meet only
    /// at ±π, and `x < π`; at `x = −π` both parts hold it only if one ends exactly at −π, which
    /// a split never makes).
    fn covering(&self, x: f64) -> usize {
        let started = self.starts.partition_point(|&a| a <= x);
        let ended = self.ends.partition_point(|&b| b < x);
        started - ended
    }
}

/// A moving obstacle's per-cycle terms (they do not depend on the candidate).
#[derive(Debug, Clone, Copy)]
enum MovingPoint {
    /// Beyond `brak0`: `dist_j = |x0 − o_j|`, `angl_j = π/2`.
    Far { d0: f64 },
    /// Within `brak0` and at rest: judged like a static point.
    AtRest { d0: f64, theta3: f64, half: f64 },
    /// Within `brak0` and moving: the cone test and, inside it, the end-point terms.
    Moving {
        d0: f64,
        theta3: f64,
        half: f64,
        theta2: f64,
        pe: [f64; 2],
    },
}

/// The danger-zone critic (see the module docs).
#[derive(Debug, Clone)]
pub struct DangerZoneCritic {
    /// β1 of Eq. 35 (paper: 0.5).
    pub beta_distance: f64,
    /// β2 of Eq. 35 (paper: 0.5).
    pub beta_angle: f64,
    /// Whether static cells within the braking distance enter the means (Eqs. 44–46).
    pub include_static: bool,
    brak0_m: f64,
    statics: StaticCells,
    moving: Vec<MovingPoint>,
}

/// The danger-zone critic's parameters: `beta_distance` and `beta_angle` (β1, β2 of Eq. 35,
/// finite, default 0.5 each) and `include_static` (Eqs. 44–46, default true).
pub const PARAMS: [&str; 3] = ["beta_distance", "beta_angle", "include_static"];

/// The registry entry of the danger-zone critic.
pub const DEF: CriticDef = CriticDef {
    name: "danger_zone",
    params: &PARAMS,
    build,
};

fn build(p: &CriticParams) -> crate::Result<Box<dyn Critic>> {
    let d = DangerZoneCritic::default();
    Ok(Box::new(DangerZoneCritic {
        beta_distance: p.number("beta_distance", d.beta_distance, finite)?,
        beta_angle: p.number("beta_angle", d.beta_angle, finite)?,
        include_static: p.flag("include_static", d.include_static)?,
        ..d
    }))
}

impl Default for DangerZoneCritic {
    fn default() -> Self {
        DangerZoneCritic {
            beta_distance: 0.5,
            beta_angle: 0.5,
            include_static: true,
            brak0_m: 0.0,
            statics: StaticCells::default(),
            moving: Vec::new(),
        }
    }
}

/// Braking distance `max(v²/(2a), 5·r_obstacle)` (Eqs. 32, 39), m.
pub fn braking_distance_m(v_mps: f64, max_accel_mps2: f64, r_obstacle_m: f64) -> f64 {
    (v_mps * v_mps / (2.0 * max_accel_mps2)).max(MIN_BRAKING_FACTOR * r_obstacle_m)
}

/// Whether bearing `b` lies in the smaller arc between `a1` and `a2`, widened by `half`.
///
/// ```
/// use manoa_core::local::critics::danger_zone::in_cone;
/// assert!(in_cone(0.5, 0.0, 1.0, 0.0));
/// assert!(!in_cone(-0.5, 0.0, 1.0, 0.0));
/// assert!(in_cone(0.0, 0.0, 0.0, 0.1)); // head-on, degenerate cone
/// ```
pub fn in_cone(b: f64, a1: f64, a2: f64, half: f64) -> bool {
    let span = wrap_angle(a2 - a1);
    let x = wrap_angle(b - a1);
    if span >= 0.0 {
        x >= -half && x <= span + half
    } else {
        x >= span - half && x <= half
    }
}

/// `angl_j` after `Δt` (Eqs. 41–43): the angular distance from the bearing `theta7` to the
/// bisector of the smaller arc between `theta5` and `theta6`, in `[0, π]`.
pub fn bisector_distance(theta5: f64, theta6: f64, theta7: f64) -> f64 {
    let bis = theta5 + 0.5 * wrap_angle(theta6 - theta5);
    wrap_angle(bis - theta7).abs()
}

impl Critic for DangerZoneCritic {
    fn name(&self) -> &'static str {
        "danger_zone"
    }

    /// Its per-cycle data depend on the state, the obstacles and the horizon only.
    fn prepare_refined(&mut self, _ctx: &LocalContext<'_>) {}
    fn prepare(&mut self, ctx: &LocalContext<'_>) {
        let l = &ctx.limits;
        self.brak0_m = braking_distance_m(ctx.state.v_mps, l.max_accel_mps2, l.safety_distance_m);
        self.statics.clear();
        self.moving.clear();
        let x0 = ctx.state.position();
        let horizon = ctx.rollouts.horizon_s();
        for ob in ctx.obstacles {
            let p0 = [ob.x_m, ob.y_m];
            let d0 = dist(x0, p0);
            self.moving.push(if d0 > self.brak0_m {
                MovingPoint::Far { d0 }
            } else {
                let theta3 = (p0[1] - x0[1]).atan2(p0[0] - x0[0]);
                let half = ((l.radius_m + ob.radius_m + l.safety_distance_m) / d0.max(1e-12))
                    .min(1.0)
                    .asin();
                if ob.speed_mps() < 1e-9 {
                    MovingPoint::AtRest { d0, theta3, half }
                } else {
                    MovingPoint::Moving {
                        d0,
                        theta3,
                        half,
                        theta2: wrap_angle(ob.heading_rad() - std::f64::consts::PI),
                        pe: ob.at(horizon, true),
                    }
                }
            });
        }
        if !self.include_static {
            return;
        }
        let map = ctx.map;
        let res = map.resolution_m();
        let (x0, y0) = (ctx.state.x_m, ctx.state.y_m);
        let b = self.brak0_m;
        // one look-up in the distance field: no blocked square (nor the border) within brak0
        // (`min(clearance, cap) > b` for any cap above b is `clearance > b`; the scan of an
        // exact look-up grows with the cap)
        let cap = b * (1.0 + 1e-9) + 1e-12;
        if map.contains_world(x0, y0) && map.clearance_capped_m(x0, y0, cap) > b {
            return;
        }
        let i0 = ((x0 - b) / res).floor() as i64;
        let i1 = ((x0 + b) / res).floor() as i64;
        let j0 = ((y0 - b) / res).floor() as i64;
        let j1 = ((y0 + b) / res).floor() as i64;
        let half_diag = res * std::f64::consts::FRAC_1_SQRT_2;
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
                self.statics.push(
                    d,
                    (cy - y0).atan2(cx - x0),
                    ((l.radius_m + half_diag) / dc.max(1e-12)).min(1.0).asin(),
                );
            }
        }
        self.statics.finish();
    }

    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]) {
        let n = ctx.obstacles.len() + self.statics.count;
        if n == 0 {
            out.fill(Score::Value(0.0));
            return;
        }
        let l = &ctx.limits;
        let th0 = ctx.state.theta_rad;
        let ro = ctx.rollouts;
        let horizon = ro.horizon_s();
        let nc = out.len();
        // candidate-major sums in the obstacles' order, computed obstacle by obstacle across all
        // candidates: each candidate's sum is added in the same order (the same bits), and an
        // obstacle's term that is the same for every candidate is one vector add
        // the far obstacles before the first near one add the same terms to every candidate's
        // sums, in the same order: one sum for all (the same bits)
        let split = (self.moving.iter())
            .position(|m| !matches!(m, MovingPoint::Far { .. }))
            .unwrap_or(self.moving.len());
        let (mut d_far, mut a_far) = (0.0f64, 0.0f64);
        for m in &self.moving[..split] {
            if let MovingPoint::Far { d0 } = *m {
                d_far += d0;
                a_far += FRAC_PI_2;
            }
        }
        let nf = n as f64;
        if split == self.moving.len() && self.statics.count == 0 {
            let v = self.beta_distance * d_far / nf + self.beta_angle * a_far / nf;
            out.fill(Score::Value(v));
            return;
        }
        let theta1: Vec<f64> = (0..nc)
            .map(|c| wrap_angle(th0 + 0.5 * ro.omega_rps[c] * horizon))
            .collect();
        let mut sd = vec![d_far; nc];
        let mut sa = vec![a_far; nc];
        for m in &self.moving[split..] {
            match *m {
                MovingPoint::Far { d0 } => {
                    for (d, a) in sd.iter_mut().zip(sa.iter_mut()) {
                        *d += d0;
                        *a += FRAC_PI_2;
                    }
                }
                MovingPoint::AtRest { d0, theta3, half } => {
                    for ((d, a), &t1) in sd.iter_mut().zip(sa.iter_mut()).zip(&theta1) {
                        *d += d0;
                        *a += if wrap_angle(theta3 - t1).abs() <= half {
                            0.0
                        } else {
                            FRAC_PI_2
                        };
                    }
                }
                MovingPoint::Moving {
                    d0,
                    theta3,
                    half,
                    theta2,
                    pe,
                } => {
                    for (c, ((d, a), &t1)) in
                        sd.iter_mut().zip(sa.iter_mut()).zip(&theta1).enumerate()
                    {
                        let (dj, aj) = if in_cone(theta3, t1, theta2, half) {
                            let xe = ro.end(c);
                            let de = dist(xe, pe);
                            let brak_end = braking_distance_m(
                                ro.v_mps[c],
                                l.max_accel_mps2,
                                l.safety_distance_m,
                            );
                            let a = if de > brak_end {
                                FRAC_PI_2
                            } else {
                                let theta5 = wrap_angle(ro.theta_end_rad[c]);
                                let theta7 = (pe[1] - xe[1]).atan2(pe[0] - xe[0]);
                                bisector_distance(theta5, theta2, theta7)
                            };
                            (de, a)
                        } else {
                            (d0, FRAC_PI_2)
                        };
                        *d += dj;
                        *a += aj;
                    }
                }
            }
        }
        for (c, o) in out.iter_mut().enumerate() {
            let (mut d, mut a) = (sd[c], sa[c]);
            if self.statics.count > 0 {
                // Eqs. 44–46 summed over the static cells: angl_j = 0 for the cells θ1 points at
                let pointed = self.statics.covering(theta1[c]);
                d += self.statics.dist_sum_m;
                a += FRAC_PI_2 * (self.statics.count - pointed) as f64;
            }
            *o = Score::Value(self.beta_distance * d / nf + self.beta_angle * a / nf);
        }
    }
}
