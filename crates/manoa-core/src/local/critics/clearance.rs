//! Clearance term `dist(v, ω)` (paper Eqs. 22, 47) and the admissibility gate. Higher is
//! better.
//!
//! For each pose `k ≥ 1` of a rollout, the *gap* is the distance from the robot's disc
//! (radius `radius_m`) to the nearest static obstacle (blocked square or map border, exact:
//! the border analytically, the blocked squares near the rollout by point-to-square distance,
//! over the map's boundary rectangles [`crate::grid::DistanceField::boundary_rects`], each the
//! minimum over its squares) or moving-obstacle disc — where the obstacle is now (DWA's
//! snapshot) or predicted at constant velocity at the pose's time (IDWA), as the cycle's shared
//! [`crate::local::Prediction`] gives them (the critic reads [`Critic::predicted_poses`] of its
//! poses: the rollout's and the extension's; a context must carry at least that many). The score
//! is the rollout's minimum gap, capped at `cap_m` (metres).
//!
//! **Admissibility** (Fox, Burgard & Thrun 1997's admissible velocities). A rollout *meets*
//! an obstacle at the first pose whose gap is below the safety margin `safety_distance_m`
//! (the disc of radius robot + safety meets the obstacle). It is
//! [`Score::Illegal`]`("collision")` if that happens within the time the robot needs to brake
//! to a stop, `v/a_v,max + dt`; a later contact leaves it admissible, scored by its gap at
//! the contact pose (below the margin, usually negative), so it ranks last on clearance.
//! By default (`full_horizon = true`, as PythonRobotics) any contact within `Δt` is illegal:
//! Fox's rule with moving obstacles let both planners drive into predicted contacts.
//!
//! When the robot is *already* inside the margin (gap `g0 < safety` at the
//! current pose, e.g. an obstacle came close), the margin shrinks to `g0`: a rollout is then
//! admissible only if it gets no closer than now — otherwise every candidate would be illegal
//! and the robot could only brake, even away from the obstacle. A gap ≤ 0 is always illegal.
//!
//! **Cost** (the same verdicts, bit for bit, computed with less work; issue 11, item 7): the
//! static gap comes from the map's blocked rectangles (a wall or a block is one at any
//! resolution; see [`crate::grid::DistanceField::blocked_rects`]), its square root only at poses
//! that can count; the discs' terms are pruned block by block by exact bounds
//! ([`super::moving_gap`]); the extension past the rollout's end is computed once per yaw rate
//! ([`super::extension`]); and a rollout that will be illegal for any contact stops at the first
//! contact found. A term left out is never a pose's minimum below the rollout's minimum, never a
//! contact and never a touch, so the score, the contact time and the tiers are unchanged.

use super::clearance_gate::{GATE_PARAMS, GateOptions, HIT_GAP_M, keep_latest_tier};
use super::extension::Extension;
use super::params::{CriticParams, positive};
use super::moving_gap::{Discs, GapParams, PRUNE_SLACK_M, Scratch, lower_gaps, lt_min, min_of};
use super::{Critic, CriticDef, Score};
use crate::grid::DistanceField;
use crate::local::context::{LocalContext, dist_fast};
use std::sync::atomic::{AtomicBool, Ordering};

/// Boundary rectangles (runs of blocked cells with a free 4-neighbour, see
/// [`crate::grid::DistanceField::boundary_rects`]) in the window around the robot above which the
/// static gap is looked up in the map's distance field rather than computed against the list of
/// rectangles (walls and blocks are a few rectangles at any resolution; a diagonal wall is one
/// per cell). Both give the exact distance; the list is faster while it is short.
pub const FIELD_CELLS: i64 = 1024;

/// Rectangles near a rollout above which its poses are first bounded by the distance transform
/// ([`crate::grid::DistanceField::cell_bounds`]) and only those that can count summed over the
/// rectangles: the same gaps either way; below it the two look-ups a pose cost more than they
/// save (a map of a few straight walls and blocks).
pub const BOUNDS_RECTS: usize = 8;

/// Poses per block of the bounded sum ([`BOUNDS_RECTS`]): each block reads the rectangles near it.
const BOUND_BLOCK: usize = 8;

/// In a refined stage ([`Critic::prepare_refined`]: the column's scale is given, its minimum is
/// not needed) the bounded scores' clip stays this far below the smallest value so far, m: fewer
/// terms computed, the upper bounds still near (any clip gives the same verdicts and valid
/// bounds; measured on the prioritized circle swap, 0.02 did best of 0, 0.004, 0.01, 0.05, 0.15).
const REFINED_CLIP_DROP_M: f64 = 0.02;

/// A flag a critic sets while scoring (`score` takes `&self`).
#[derive(Debug, Default)]
struct Flag(AtomicBool);

impl Clone for Flag {
    fn clone(&self) -> Self {
        Flag(AtomicBool::new(self.0.load(Ordering::Relaxed)))
    }
}

/// The buffers [`ClearanceCritic`]'s `score` fills per rollout (`score` takes `&self`).
#[derive(Debug, Default)]
struct Work {
    rel_sq: Vec<[f64; 4]>,
    /// The current rollout's poses `k ≥ 1` (`poses − 1`), written when the static gap reads them.
    px: Vec<f64>,
    py: Vec<f64>,
    gap: Vec<f64>,
    sd2: Vec<f64>,
    /// Per pose: the squared distance from its cell's centre to the nearest blocked centre
    /// ([`crate::grid::DistanceField::cell_bounds`]), grid units².
    ub: Vec<f64>,
    /// The rectangles near one block of poses.
    blk: Vec<[f64; 4]>,
    scratch: Scratch,
    /// The discs near each group's box, and whether this call has found them yet.
    group_rel: Vec<Vec<usize>>,
    /// The blocked rectangles near each group's box (found with its discs).
    group_sq: Vec<Vec<[f64; 4]>>,
    group_done: Vec<bool>,
    tiers: Vec<(f64, f64, f64)>,
}

/// [`Work`] behind a lock; a clone starts with empty buffers.
#[derive(Debug, Default)]
struct WorkCell(std::sync::Mutex<Work>);

impl Clone for WorkCell {
    fn clone(&self) -> Self {
        WorkCell::default()
    }
}

/// The clearance critic (see the module docs).
#[derive(Debug, Clone)]
pub struct ClearanceCritic {
    /// Cap of the score, m (chosen: 2.0).
    pub cap_m: f64,
    near: Vec<usize>,
    /// The blocked rectangles ([`crate::grid::DistanceField::blocked_rects`]) within reach this
    /// cycle: `[x_lo, y_lo, x_hi − res, y_hi − res]` (m; the lower-left corners of their
    /// lower-left and upper-right squares). A pose outside every blocked square has its static
    /// gap from them.
    squares: Vec<[f64; 4]>,
    /// The boundary rectangles within reach, the same way: the static gap of a pose inside a
    /// blocked square (the distance to the nearest boundary square, as ever).
    ring: Vec<[f64; 4]>,
    /// The scratch of [`Critic::score`], reused between calls.
    work: WorkCell,
    /// This cycle: the static gap comes from the map's distance field (one exact look-up per
    /// pose) instead of the list of nearby boundary rectangles — when the window around the
    /// robot holds more than [`FIELD_CELLS`] of them.
    use_field: bool,
    /// Boundary rectangles in the window above which the distance field is used (default
    /// [`FIELD_CELLS`]).
    pub field_cells: i64,
    /// Rectangles near a rollout above which its poses are bounded by the distance transform
    /// first (default [`BOUNDS_RECTS`]; the same scores at any value).
    pub bounds_rects: usize,
    margin_m: f64,
    /// Per near obstacle (this cycle): swept box padded by `r + r_j + growth + cap` (the growth
    /// over the whole horizon) `[x_lo, x_hi, y_lo, y_hi]` and `r + r_j`.
    near_box: Vec<([f64; 4], f64)>,
    /// Centres of the near obstacles at poses 1..poses (struct of arrays, `poses − 1` per
    /// obstacle): predicted at each pose's time, or now (snapshot). Shared by all rollouts.
    discs: Discs,
    /// The near obstacles' indices (into `near_box` and `discs`), nearest first.
    order: Vec<usize>,
    /// Their distances (the sort key of `order`), m.
    order_key: Vec<f64>,
    /// Every rollout's extension past its end (this cycle).
    ext: Extension,
    /// If true, any contact within the whole prediction time makes a rollout illegal
    /// (PythonRobotics' rule); if false (default), only a contact the robot could not brake
    /// before (Fox et al. 1997's admissible velocities).
    pub full_horizon: bool,
    /// Time-to-contact tiers (IDWA; off for classic DWA): if no rollout is contact-free over
    /// the whole horizon, the rollouts whose first contact comes latest (within
    /// `tier_tolerance_s` of the latest) stay admissible, scored by their minimum gap over
    /// the whole horizon; only if even the latest contact comes within the current braking
    /// time `v0/a_v,max + dt` is every rollout illegal (maximum braking).
    pub tiered: bool,
    /// Width of the admissible tier, s (default 0: only the latest first contact).
    pub tier_tolerance_s: f64,
    /// Moving obstacles are also checked this long past the rollout's end, the robot
    /// continuing its arc at the candidate's command (IDWA: 2 s; DWA: 0). A slow or
    /// stopped end state is not safe just because an approaching obstacle arrives after
    /// `Δt`. Static obstacles are checked over `Δt` only.
    pub extension_s: f64,
    /// Floor of the column's span under min–max normalization, m (IDWA: the cap; DWA: 0). With
    /// every candidate far from obstacles, a few centimetres of clearance otherwise weigh as much
    /// as the whole range: a robot at rest facing a wall 2 m ahead preferred not to move.
    pub span_floor_m: f64,
    /// Growth of a predicted obstacle's radius with the prediction's age, m/s (default 0): a
    /// tracker's constant-velocity prediction grows less certain with time, so the disc it
    /// predicts at time `t` is `r + growth·t`.
    pub growth_mps: f64,
    /// Escape when threatened ([`GateOptions::escape`]; the planner does it, [`Critic::escapes`]).
    pub escape: bool,
    /// After [`Critic::score`]: whether no rollout of the cycle was free of contact over the
    /// horizon (and the extension) — the robot is threatened whatever it does in the window.
    threatened: Flag,
    /// Whether the last prepare was [`Critic::prepare_refined`] (the column's scale is given).
    refined: bool,
}

impl ClearanceCritic {
    /// The clearance critic with the gate's options and score cap `cap_m`.
    pub fn with_gate(gate: &GateOptions, cap_m: f64) -> Self {
        let mut c = ClearanceCritic::new(cap_m);
        c.tiered = gate.tiered;
        c.tier_tolerance_s = gate.tier_tolerance_s.max(0.0);
        c.extension_s = gate.extension_s.max(0.0);
        c.span_floor_m = gate.span_floor.max(0.0) * cap_m;
        c.growth_mps = gate.growth_mps.max(0.0);
        c.escape = gate.escape;
        c
    }

    /// A critic with the given cap (metres).
    pub fn new(cap_m: f64) -> Self {
        ClearanceCritic {
            cap_m,
            near: Vec::new(),
            squares: Vec::new(),
            ring: Vec::new(),
            work: WorkCell::default(),
            use_field: false,
            field_cells: FIELD_CELLS,
            bounds_rects: BOUNDS_RECTS,
            margin_m: 0.0,
            near_box: Vec::new(),
            discs: Discs::default(),
            order: Vec::new(),
            order_key: Vec::new(),
            ext: Extension::default(),
            full_horizon: true,
            tiered: false,
            tier_tolerance_s: 0.0,
            extension_s: 0.0,
            span_floor_m: 0.0,
            growth_mps: 0.0,
            escape: false,
            threatened: Flag::default(),
            refined: false,
        }
    }

    /// Poses checked past the rollout's end (moving obstacles only).
    fn extra_poses(&self, dt: f64) -> usize {
        (self.extension_s / dt).round().max(0.0) as usize
    }

    fn cap_eff(&self, ctx: &LocalContext<'_>) -> f64 {
        self.cap_m.max(ctx.limits.safety_distance_m)
    }
}

/// The default cap of the clearance score, m (chosen).
pub const DEFAULT_CAP_M: f64 = 2.0;

/// The clearance critic's parameters: `cap_m` (the score's cap, m, > 0, default
/// [`DEFAULT_CAP_M`]) and the gate's ([`GATE_PARAMS`], read by [`GateOptions::from_params`]).
pub const PARAMS: [&str; 8] = [
    "cap_m",
    GATE_PARAMS[0],
    GATE_PARAMS[1],
    GATE_PARAMS[2],
    GATE_PARAMS[3],
    GATE_PARAMS[4],
    GATE_PARAMS[5],
    GATE_PARAMS[6],
];

/// The registry entry of the clearance critic.
pub const DEF: CriticDef = CriticDef {
    name: "clearance",
    params: &PARAMS,
    build,
};

/// The score's cap from the parameters, m (errors name the key that gave it).
pub fn cap_m(p: &CriticParams) -> crate::Result<f64> {
    p.number("cap_m", DEFAULT_CAP_M, positive)
}

fn build(p: &CriticParams) -> crate::Result<Box<dyn Critic>> {
    let cap = cap_m(p)?;
    Ok(Box::new(ClearanceCritic::with_gate(&GateOptions::from_params(p)?, cap)))
}

impl Default for ClearanceCritic {
    fn default() -> Self {
        ClearanceCritic::new(DEFAULT_CAP_M)
    }
}

impl ClearanceCritic {
    /// The extension past `ctx`'s rollouts and the nearby discs whose padded box meets the box
    /// of all of them, nearest first (`order_key`), so that the pruning's bound falls early (any
    /// order gives the same gaps).
    fn order_for(&mut self, ctx: &LocalContext<'_>, ke: usize) {
        self.ext.compute(ctx.rollouts, ke);
        let all = self.ext.all_m;
        self.order.clear();
        self.order
            .extend((0..self.near.len()).filter(|&k| meets(&self.near_box[k].0, &all)));
        let key = &self.order_key;
        self.order
            .sort_by(|&a, &b| key[a].total_cmp(&key[b]).then(a.cmp(&b)));
    }
}

impl Critic for ClearanceCritic {
    fn name(&self) -> &'static str {
        "clearance"
    }

    fn is_gate(&self) -> bool {
        true
    }

    fn min_span(&self) -> f64 {
        self.span_floor_m
    }

    fn threatened(&self) -> bool {
        self.threatened.0.load(Ordering::Relaxed)
    }

    fn escapes(&self) -> bool {
        self.escape
    }

    fn predicted_poses(&self, rollout_poses: usize, dt_s: f64) -> usize {
        rollout_poses + self.extra_poses(dt_s)
    }

    /// A later stage of [`crate::local::Refine`]: the discs, squares and margin of the window's
    /// prepare (a superset of what these rollouts can meet within the cap: their speeds are
    /// inside the window's, so the terms left out are beyond the cap and change no verdict or
    /// value); only the extension and the discs' order follow the new rollouts.
    fn prepare_refined(&mut self, ctx: &LocalContext<'_>) {
        self.refined = true;
        let ke = self.extra_poses(ctx.rollouts.dt_s());
        self.order_for(ctx, ke);
    }

    fn prepare(&mut self, ctx: &LocalContext<'_>) {
        self.refined = false;
        let cap = self.cap_eff(ctx);
        let r = ctx.limits.radius_m;
        let x0 = ctx.state.position();
        let dt = ctx.rollouts.dt_s();
        let ke = self.extra_poses(dt);
        let horizon = ctx.rollouts.horizon_s() + ke as f64 * dt;
        let reach = ctx.rollouts.v_mps.iter().fold(0.0f64, |a, &v| a.max(v)) * horizon;
        self.near.clear();
        // the static gap now matters only below the safety distance (the margin is at most that)
        let g0_cap = r + ctx.limits.safety_distance_m + 1e-6;
        let mut g0 = ctx.map.clearance_capped_m(x0[0], x0[1], g0_cap) - r;
        for (j, o) in ctx.obstacles.iter().enumerate() {
            let d = dist_fast([o.x_m, o.y_m], x0);
            g0 = g0.min(d - r - o.radius_m);
            // (the disc's growth applies to a snapshot's terms too)
            let speed = if ctx.predicts() { o.speed_mps() } else { 0.0 };
            let travel = (speed + self.growth_mps) * horizon;
            if d <= reach + travel + r + o.radius_m + cap {
                self.near.push(j);
            }
        }
        self.margin_m = g0.min(ctx.limits.safety_distance_m).max(1e-9);
        let kk = ctx.rollouts.poses().saturating_sub(1) + ke;
        self.near_box.clear();
        self.discs.clear(kk);
        // (the boxes' pad covers the discs' growth too: a term beyond it is above the cap)
        let grown = self.growth_mps * kk as f64 * dt;
        for &j in &self.near {
            let o = &ctx.obstacles[j];
            let start = self.discs.x_m.len();
            // the cycle's shared prediction (snapshot, constant velocity or reflected)
            let (xs, ys) = (&mut self.discs.x_m, &mut self.discs.y_m);
            let straight = ctx.prediction.centres_into(j, kk, xs, ys);
            let pad = r + o.radius_m + grown + cap;
            let d = match straight {
                Some(step_m) => self.discs.finish_straight(start, r + o.radius_m, step_m),
                None => self.discs.finish(start, r + o.radius_m, [o.x_m, o.y_m]),
            };
            // the box of the centres and of the disc now (`[x_min, x_max, y_min, y_max]` here)
            let c = self.discs.bbox_m[d];
            let b = [
                c[0].min(o.x_m),
                c[2].max(o.x_m),
                c[1].min(o.y_m),
                c[3].max(o.y_m),
            ];
            self.near_box.push((
                [b[0] - pad, b[1] + pad, b[2] - pad, b[3] + pad],
                r + o.radius_m,
            ));
        }
        self.order_key.clear();
        self.order_key.extend(self.near.iter().map(|&j| {
            let o = &ctx.obstacles[j];
            let (dx, dy) = (o.x_m - x0[0], o.y_m - x0[1]);
            (dx * dx + dy * dy).sqrt() - o.radius_m
        }));
        self.order_for(ctx, ke);
        // blocked cells (inside the map; the border is exact and analytic) within reach
        self.squares.clear();
        let res = ctx.map.resolution_m();
        let pad = reach + r + cap;
        let (w, h) = (ctx.map.width() as i64, ctx.map.height() as i64);
        let i0 = (((x0[0] - pad) / res).floor() as i64).max(0);
        let i1 = (((x0[0] + pad) / res).floor() as i64).min(w - 1);
        let j0 = (((x0[1] - pad) / res).floor() as i64).max(0);
        let j1 = (((x0[1] + pad) / res).floor() as i64).min(h - 1);
        // only boundary squares (blocked, with a free 4-neighbour inside the map): the point of a
        // blocked region nearest to a free point lies on the region's boundary, so the minimum over
        // them is the minimum over all (the same value, bit for bit); as the map's rectangles of
        // them, each giving the minimum over its squares
        self.ring.clear();
        if i0 <= i1 && j0 <= j1 {
            let window = [i0 as u32, j0 as u32, i1 as u32, j1 as u32];
            let field = ctx.map.distance_field();
            in_window(field.blocked_rects(), window, res, &mut self.squares);
            in_window(field.boundary_rects(), window, res, &mut self.ring);
        }
        self.use_field = self.squares.len() as i64 > self.field_cells;
        if self.use_field {
            self.squares.clear();
            self.ring.clear();
        }
    }

    fn score(&self, ctx: &LocalContext<'_>, out: &mut [Score]) {
        self.score_in(ctx, out, Mode::Exact);
    }

    /// Each rollout's minimum clipped at the smallest value of the admissible rollouts before it
    /// (a clip at or above the column's smallest value: the rollouts' smallest lower bound is the
    /// exact smallest value, and `lower_gaps` leaves out the terms that cannot come below the
    /// clip); `upper` from the static minimum and the terms computed. Verdicts exact; with tiers,
    /// no clip before a rollout free of contact (so when none is, and the tiers keep some, every
    /// value is exact). Only where the column's largest value does not count: with the scale
    /// given (a refined stage), or a span floor at least the cap (the span is the floor, as the
    /// values lie in `[0, cap]`); elsewhere every value exact, as `score`.
    fn score_bounds(&self, ctx: &LocalContext<'_>, out: &mut [Score], upper: &mut [f64]) -> bool {
        if !(self.refined || self.span_floor_m >= self.cap_m) {
            self.score(ctx, out);
            return false;
        }
        self.score_in(ctx, out, Mode::Bounded(upper));
        true
    }

    /// (When the bounded scores found no rollout free of contact, every value of theirs is
    /// exact, the tiers' included: nothing to do.)
    fn rescore(&self, ctx: &LocalContext<'_>, c: usize, out: &mut [Score]) {
        if !self.threatened() {
            self.score_in(ctx, out, Mode::One(c));
        }
    }
}

/// How [`ClearanceCritic::score_in`] scores.
enum Mode<'a> {
    /// Every rollout, exactly.
    Exact,
    /// Every rollout, each value clipped at the running minimum ([`Critic::score_bounds`]),
    /// upper bounds into the slice.
    Bounded(&'a mut [f64]),
    /// One admissible rollout exactly, after `Bounded` on the same context (its discs and
    /// rectangles per group are that call's).
    One(usize),
}

impl ClearanceCritic {
    /// [`Critic::score`] in `mode`.
    fn score_in(&self, ctx: &LocalContext<'_>, out: &mut [Score], mut mode: Mode<'_>) {
        let map = ctx.map;
        let res = map.resolution_m();
        let (wm, hm) = map.size_m();
        // the distance from a pose to the map border (0 outside the map), m
        let border_at = |x: f64, y: f64| lt_max(lt_min(lt_min(x, y), lt_min(wm - x, hm - y)), 0.0);
        // the squared static distance of a pose inside (or on) a blocked square: to the boundary
        // squares, as ever
        let inside_d2 = |x: f64, y: f64| {
            let b = border_at(x, y);
            rect_d2(b * b, &self.ring, x, y, res)
        };
        let r = ctx.limits.radius_m;
        let cap = self.cap_eff(ctx);
        let margin = self.margin_m - 1e-9;
        let ro = ctx.rollouts;
        let dt = ro.dt_s();
        let k0 = ro.poses().saturating_sub(1);
        let ke = self.extra_poses(dt);
        let kk = k0 + ke;
        let mut work = self.work.0.lock().unwrap_or_else(|e| e.into_inner());
        let Work {
            rel_sq,
            px,
            py,
            gap,
            sd2,
            ub,
            blk,
            scratch,
            group_rel,
            group_sq,
            group_done,
            tiers,
        } = &mut *work;
        // per pose k ≥ 1 of the current rollout: the gap
        gap.resize(kk, 0.0);
        // per pose (scratch): the squared static distance, and the rollout's poses
        sd2.resize(k0, 0.0);
        px.resize(k0, 0.0);
        py.resize(k0, 0.0);
        let (gap, sd2) = (&mut gap[..kk], &mut sd2[..k0]);
        let groups = self.ext.groups.len();
        if group_rel.len() < groups {
            group_rel.resize_with(groups, Vec::new);
            group_sq.resize_with(groups, Vec::new);
        }
        let one = match mode {
            Mode::One(c) => Some(c),
            _ => None,
        };
        if one.is_none() {
            group_done.clear();
            group_done.resize(groups, false);
        }
        let gp = GapParams {
            robot_step_m: 0.0,
            floor_m: lt_max(margin, HIT_GAP_M),
            growth_mps: self.growth_mps,
            dt_s: dt,
            bbox_m: [0.0; 4],
            stop_below_m: f64::NEG_INFINITY,
            gap_min_m: f64::INFINITY,
        };
        // whether some rollout so far is free of contact (one rollout alone: an admissible one
        // of a cycle that has one, `Mode::One`)
        let mut any_free = one.is_some();
        // per rollout (tiered only): first contact time (∞ if none) and minimum gap (a contact
        // found early: zeros)
        let tiered = self.tiered && one.is_none();
        if tiered {
            tiers.clear();
            tiers.resize(out.len(), (0.0, 0.0, 0.0));
        }
        // (bounded) the smallest value of the admissible rollouts so far, the clip; bounded, the
        // rollouts go last first (the values do not depend on the order, only how soon the clip
        // falls: fewer rollouts came below it so than in order, the window's last rows being
        // its fastest)
        let mut clip = f64::INFINITY;
        let n = out.len();
        let rev = matches!(mode, Mode::Bounded(_));
        let cands = one.map_or(0..n, |c| c..c + 1);
        for i in cands {
            let c = if rev { n - 1 - i } else { i };
            let out_c = &mut out[c];
            // the poses k ≥ 1 and the extension's, one path (a formula: the poses are computed
            // where they are read)
            let path = self.ext.path(ro, c);
            // obstacles whose (swept) disc can come within `cap` of this rollout's box
            let bb = self.ext.bbox_m[c];
            // the discs near this rollout's group (the same arc at other speeds); `lower_gaps`
            // tests them against the rollout's own box (a disc whose padded box misses it is
            // farther than the cap at every pose, and every gap is at most the cap, so it changes
            // no verdict; only a disc within rounding of the padded box's edge could give a term a
            // few ulps below the cap, which then counts as every other disc's terms do)
            let g = self.ext.group_of[c];
            if !group_done[g] {
                let gb = self.ext.group_bbox_m[g];
                group_rel[g].clear();
                group_rel[g].extend(
                    self.order
                        .iter()
                        .copied()
                        .filter(|&j| meets(&self.near_box[j].0, &gb)),
                );
                group_sq[g].clear();
                group_sq[g].extend(
                    self.squares
                        .iter()
                        .copied()
                        .filter(|sq| square_near(sq, &gb, r + cap, res)),
                );
                group_done[g] = true;
            }
            // the blocked rectangles near this rollout's box, from its group's (the same ones in
            // the same order as from all: the group's box holds the rollout's)
            rel_sq.clear();
            rel_sq.extend(
                group_sq[g]
                    .iter()
                    .copied()
                    .filter(|sq| square_near(sq, &bb, r + cap, res)),
            );
            // the box (so every pose) at least `cap + r` inside the border, no rectangle near:
            // the static gap is the cap at every pose, without the poses
            let inside = !self.use_field
                && rel_sq.is_empty()
                && lt_min(lt_min(bb[0], bb[1]), lt_min(wm - bb[2], hm - bb[3])) >= cap + r;
            // (the border alone reads them from the formula, below)
            if self.use_field || !rel_sq.is_empty() {
                path.lo.write(&mut px[..k0], &mut py[..k0]);
            }
            let (xs, ys) = (&px[..k0], &py[..k0]);
            gap[k0..].fill(cap);
            // static gap: exact distance to the border and the nearby blocked squares
            // (`lt_min` is `f64::min` for the finite values here, without the NaN checks);
            // `smin`, the smallest static gap
            let smin = if self.use_field {
                // the same gap from the distance field: the exact distance to the nearest blocked
                // square or the border, capped as below (squares beyond the cap never count)
                for ((g, &x), &y) in gap.iter_mut().zip(xs).zip(ys) {
                    *g = lt_min(map.clearance_m(x, y), cap + r) - r;
                }
                min_of(&gap[..k0])
            } else if inside {
                // the capped gap, the same value as below
                gap[..k0].fill((cap + r) - r);
                if k0 > 0 { (cap + r) - r } else { f64::INFINITY }
            } else if rel_sq.is_empty() {
                // √(b²) = b exactly: the border alone needs no square root
                let lo = path.lo;
                for ((g, &a), &b) in gap[..k0].iter_mut().zip(lo.a).zip(lo.b) {
                    let (x, y) = (lo.base[0] + lo.chord * a, lo.base[1] + lo.chord * b);
                    *g = lt_min(border_at(x, y), cap + r) - r;
                }
                min_of(&gap[..k0])
            } else {
                // d² ≥ fl((cap + r)²) gives √d² ≥ cap + r (√fl(a²) = a, √ monotone): the capped
                // value without the square root
                let (far, far2) = (cap + r, (cap + r) * (cap + r));
                let capped = |d2: f64| if d2 >= far2 { far } else { lt_min(d2.sqrt(), far) } - r;
                // With many rectangles near, the distance transform's bounds first (two look-ups
                // a pose): `upper`, the smallest upper bound, is at least the rollout's smallest
                // static distance, so the limit below computed from it is at least the one
                // computed from the exact minimum; a pose whose lower bound clears it gets the
                // cap there, as it would below (its exact distance is above either limit), and
                // is left out of the sum over the rectangles (∞ here). Every gap is the same,
                // bit for bit, with or without (on a SLAM map's ragged walls: about a third of
                // the poses summed).
                if rel_sq.len() > self.bounds_rects {
                    let field = map.distance_field();
                    let inv = 1.0 / res;
                    let mut near2 = f64::INFINITY;
                    ub.resize(k0, 0.0);
                    // (the lower bounds wait in `sd2`)
                    for (((d, u), &x), &y) in sd2.iter_mut().zip(ub.iter_mut()).zip(xs).zip(ys) {
                        let (lb, c2) = field.cell_bounds(x * inv, y * inv).unwrap_or((0.0, 0.0));
                        near2 = lt_min(near2, c2);
                        *d = lb * res;
                        *u = c2;
                    }
                    let upper = DistanceField::upper_bound(near2) * res;
                    let pre = lt_max(lt_min(upper, far) - r, gp.floor_m) + r + PRUNE_SLACK_M + 1e-9;
                    // by blocks of poses: the poses that can count, summed over the rectangles
                    // within their upper bounds of the block's box (every rectangle that can be
                    // a pose's nearest within the cap; beyond the cap every sum gives the cap)
                    for b in (0..k0).step_by(BOUND_BLOCK) {
                        let e = (b + BOUND_BLOCK).min(k0);
                        let mut bb = [
                            f64::INFINITY,
                            f64::INFINITY,
                            f64::NEG_INFINITY,
                            f64::NEG_INFINITY,
                        ];
                        let mut c2_max = f64::NEG_INFINITY;
                        for k in b..e {
                            if sd2[k] > pre {
                                sd2[k] = f64::INFINITY;
                                continue;
                            }
                            bb = [
                                lt_min(bb[0], xs[k]),
                                lt_min(bb[1], ys[k]),
                                lt_max(bb[2], xs[k]),
                                lt_max(bb[3], ys[k]),
                            ];
                            c2_max = lt_max(c2_max, ub[k]);
                        }
                        if c2_max < 0.0 {
                            continue; // no pose of the block can count
                        }
                        // the largest of the block's upper bounds (one square root: the bound
                        // grows with the centre distance), capped
                        let rho = lt_min(DistanceField::upper_bound(c2_max) * res, far);
                        let reach2 = (rho + 1e-9) * (rho + 1e-9);
                        blk.clear();
                        blk.extend(rel_sq.iter().copied().filter(|sq| {
                            let dx = lt_max(lt_max(sq[0] - bb[2], bb[0] - sq[2] - res), 0.0);
                            let dy = lt_max(lt_max(sq[1] - bb[3], bb[1] - sq[3] - res), 0.0);
                            dx * dx + dy * dy <= reach2
                        }));
                        for k in b..e {
                            if sd2[k] == f64::INFINITY {
                                continue;
                            }
                            let (x, y) = (xs[k], ys[k]);
                            let b = border_at(x, y);
                            sd2[k] = rect_d2(b * b, blk, x, y, res);
                            if sd2[k] == 0.0 {
                                sd2[k] = inside_d2(x, y);
                            }
                        }
                    }
                } else {
                    // rectangle by rectangle over all the poses (a loop the compiler vectorizes;
                    // a minimum does not depend on the order)
                    for ((d, &x), &y) in sd2.iter_mut().zip(xs).zip(ys) {
                        let b = border_at(x, y);
                        *d = b * b;
                    }
                    for sq in rel_sq.iter() {
                        for ((d, &x), &y) in sd2.iter_mut().zip(xs).zip(ys) {
                            *d = lt_min(*d, sq_d2(sq, x, y, res));
                        }
                    }
                    for ((d, &x), &y) in sd2.iter_mut().zip(xs).zip(ys) {
                        if *d == 0.0 {
                            *d = inside_d2(x, y);
                        }
                    }
                }
                // the exact gap where it can count: at or below the larger of the rollout's
                // smallest static gap and the margin floor (the same argument as for the discs,
                // `moving_gap`: a larger gap is never the minimum, a contact or a touch); the
                // cap elsewhere (at least the exact gap, so it changes no verdict)
                let low = sd2[..k0].iter().fold(f64::INFINITY, |a, &d| lt_min(a, d));
                let lim = lt_max(capped(low), gp.floor_m) + r + PRUNE_SLACK_M;
                let lim2 = lim * lim;
                for (g, &d2) in gap.iter_mut().zip(&sd2[..k0]) {
                    *g = if d2 > lim2 { far - r } else { capped(d2) };
                }
                min_of(&gap[..k0])
            };
            // moving obstacles (exact, pruned: see `moving_gap`)
            let step = GapParams {
                robot_step_m: ro.peak_speed_mps[c] * dt * (1.0 + 1e-12) + 1e-12,
                bbox_m: bb,
                ..gp
            };
            // a contact is all that counts of a rollout that will be illegal for it: always
            // without tiers (any contact within Δt), and with tiers once some rollout is free
            // of contact (then no tier is kept)
            let early = self.full_horizon && (!self.tiered || any_free);
            // (tiers read the exact minimum of every rollout until one is free of contact)
            let clip_now = if self.tiered && !any_free {
                f64::INFINITY
            } else {
                clip
            };
            // (the static minimum, known from writing the gaps: no scan that stops, whose
            // compare-and-branch per pose cost more)
            if early && smin < margin {
                *out_c = Score::Illegal("collision");
                continue;
            }
            let stop = GapParams {
                stop_below_m: if early { margin } else { f64::NEG_INFINITY },
                gap_min_m: lt_min(if kk > k0 { lt_min(smin, cap) } else { smin }, clip_now),
                ..step
            };
            let Some(low) = lower_gaps(gap, &path, &self.discs, &group_rel[g], &stop, scratch) else {
                *out_c = Score::Illegal("collision");
                continue;
            };
            // the first contact ends the scan (Fox et al.: can the robot stop before it?)
            let commit_s = if self.full_horizon {
                f64::INFINITY
            } else {
                ro.v_mps[c] / ctx.limits.max_accel_mps2 + dt
            };
            // the running minimum from the cap until it first falls below the margin: that
            // happens at the first pose below both (below the margin when the cap is above it)
            // — the first contact — and the minimum up to it is the rollout's value
            // (the scans for a first pose run only when the minimum `low`, from `lower_gaps`,
            // says there is one)
            let meet = lt_min(margin, cap);
            let first = if low < meet {
                gap.iter().position(|&g| g < meet)
            } else {
                None
            };
            let best = match first {
                None => lt_min(cap, low),
                Some(k) => lt_min(cap, min_of(&gap[..=k])),
            };
            let contact = first.map_or(f64::INFINITY, |k| (k + 1) as f64 * dt);
            let illegal = first.is_some() && contact <= commit_s + 1e-9;
            if tiered {
                // the minimum over the whole horizon: min(best, the rest) = min(cap, low)
                let deep = lt_min(cap, low);
                let hit = if low <= HIT_GAP_M {
                    gap.iter()
                        .position(|&g| g <= HIT_GAP_M)
                        .map_or(f64::INFINITY, |k| (k + 1) as f64 * dt)
                } else {
                    f64::INFINITY
                };
                tiers[c] = (contact, hit, deep);
            }
            any_free |= contact.is_infinite();
            *out_c = if illegal {
                Score::Illegal("collision")
            } else {
                Score::Value(best.min(self.cap_m))
            };
            if let (Mode::Bounded(up), Score::Value(v)) = (&mut mode, *out_c) {
                // exact below the clip or up to a contact (below the margin: below any clip's
                // pruning); else at least the clip and at most the static minimum and every
                // term computed
                up[c] = if low < clip_now || first.is_some() {
                    v
                } else {
                    lt_min(lt_min(cap, smin), scratch.upper_m()).min(self.cap_m)
                };
                let drop = if self.refined { REFINED_CLIP_DROP_M } else { 0.0 };
                clip = lt_min(clip, v - drop);
            }
        }
        if one.is_some() {
            return;
        }
        self.threatened
            .0
            .store(!out.is_empty() && !any_free, Ordering::Relaxed);
        if self.tiered {
            let brake_s = ctx.state.v_mps.max(0.0) / ctx.limits.max_accel_mps2 + dt;
            keep_latest_tier(out, tiers, brake_s, self.tier_tolerance_s, self.cap_m);
            if let (Mode::Bounded(up), false) = (&mut mode, any_free) {
                // the tiers' values (exact: no clip before a free rollout)
                for (u, s) in up.iter_mut().zip(out.iter()) {
                    if let Score::Value(v) = *s {
                        *u = v;
                    }
                }
            }
        }
    }
}

/// Whether blocked rectangle `sq` (`[x_lo, y_lo, x_hi − res, y_hi − res]`, m) comes within `pad`
/// of box `bb` (`[x_min, y_min, x_max, y_max]`) along each axis.
#[inline]
fn square_near(sq: &[f64; 4], bb: &[f64; 4], pad: f64, res: f64) -> bool {
    (sq[2] + res + pad >= bb[0])
        & (sq[0] - pad <= bb[2])
        & (sq[3] + res + pad >= bb[1])
        & (sq[1] - pad <= bb[3])
}

/// Whether a padded disc box `[x_lo, x_hi, y_lo, y_hi]` meets a box `[x_min, y_min, x_max, y_max]`.
#[inline]
fn meets(b: &[f64; 4], bb: &[f64; 4]) -> bool {
    (b[1] >= bb[0]) & (b[0] <= bb[2]) & (b[3] >= bb[1]) & (b[2] <= bb[3])
}

/// `min(d2, squared distance from (x, y) to each rectangle)`; a rectangle
/// `[x_lo, y_lo, x_hi − res, y_hi − res]` (m) gives the minimum over its squares, bit for bit.
#[inline]
fn rect_d2(mut d2: f64, rects: &[[f64; 4]], x: f64, y: f64, res: f64) -> f64 {
    for sq in rects {
        d2 = lt_min(d2, sq_d2(sq, x, y, res));
    }
    d2
}

/// The squared distance from `(x, y)` to rectangle `sq` (`[x_lo, y_lo, x_hi − res, y_hi − res]`, m).
#[inline(always)]
fn sq_d2(sq: &[f64; 4], x: f64, y: f64, res: f64) -> f64 {
    // (`lt_max` for `f64::max`: the same value up to the sign of a zero, squared away)
    let dx = lt_max(lt_max(sq[0] - x, 0.0), x - sq[2] - res);
    let dy = lt_max(lt_max(sq[1] - y, 0.0), y - sq[3] - res);
    dx * dx + dy * dy
}

/// Appends to `out` every rectangle of `rects` (cell ranges, sorted by `j0`) that meets the cell
/// window `[i0, j0, i1, j1]`, as `[x_lo, y_lo, x_hi − res, y_hi − res]` (m).
fn in_window(rects: &[[u32; 4]], w: [u32; 4], res: f64, out: &mut Vec<[f64; 4]>) {
    for q in rects {
        if q[1] > w[3] {
            break; // sorted by j0
        }
        if q[3] >= w[1] && q[2] >= w[0] && q[0] <= w[2] {
            out.push([
                q[0] as f64 * res,
                q[1] as f64 * res,
                q[2] as f64 * res,
                q[3] as f64 * res,
            ]);
        }
    }
}

/// `a.max(b)` for non-NaN operands, as one `maxsd`/`maxpd`.
#[inline(always)]
fn lt_max(a: f64, b: f64) -> f64 {
    if a > b { a } else { b }
}
