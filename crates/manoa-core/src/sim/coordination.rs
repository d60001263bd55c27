//! Priority coordination of several robots (the paper's section "Multi-robot path planning";
//! our reading of its two departure strategies, `spec/multi-robot.md`).
//!
//! **Priorities** by the length of each robot's global path (its guide): the shorter, the higher
//! (rank 0 is the highest; ties by robot index), fixed for the run.
//!
//! **Sharing.** A robot learns the position and the remaining guide of every running robot
//! within `comm_range_m` of it.
//!
//! **Conflict zone** between a lower-priority robot `L` and a higher-priority robot `H`: the part
//! of `L`'s remaining guide (within `horizon_s` at `L`'s maximum speed) closer than
//! `r_L + r_H + margin_m` to `H`'s remaining guide (within `horizon_s` at `H`'s maximum speed),
//! and symmetrically on `H`'s side. Entry and exit times are arc lengths divided by maximum speeds
//! (the earliest each robot can get there). Only the first zone along `L`'s path counts.
//!
//! **Priority departure** (`L` goes first): `t_out(L) + τ < t_in(H)` — `L` can clear the zone,
//! with the margin `tau_s`, before `H` can reach it.
//! **Secondary departure** (`L` yields): otherwise `H`'s part of the zone becomes a row of still
//! discs in `L`'s obstacle view (`keep_out`, the default), so `L`'s local planner stops before
//! the zone and keeps dodging moving obstacles; or (`keep_out = false`), within its stopping
//! distance plus `hold_buffer_m` of the zone's entry, `L` brakes at its maximum deceleration
//! (the local planner only steers). A hold is counted while `L` is within that distance. `L`
//! departs again once `H` has cleared the zone (the zone disappears from the recomputation). A robot already inside a zone never yields
//! (it must leave it), and a strict priority order cannot form a waiting cycle.

use crate::local::context::{dist, point_segment_m, segment_foot};
use serde::{Deserialize, Serialize};

/// How several robots are coordinated (the scenario key `coordination.mode`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CoordinationMode {
    /// The paper's priority coordination read as this module describes it: priority and
    /// secondary departures decided step by step from the shared states.
    Reactive,
    /// Ours (the cited technique): prioritized planning in space–time before the run
    /// ([`crate::fleet`]); the timed plans are the robots' guides and their order of passage
    /// is kept ([`crate::fleet::execute`]).
    Prioritized,
}

impl CoordinationMode {
    /// `"reactive"` or `"prioritized"`.
    pub fn as_str(self) -> &'static str {
        match self {
            CoordinationMode::Reactive => "reactive",
            CoordinationMode::Prioritized => "prioritized",
        }
    }
}

/// Coordination parameters (chosen; the paper gives none).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CoordinationParams {
    /// `reactive` or `prioritized`; missing: `prioritized` when the scenario has several
    /// robots and a global planner, else `reactive`.
    pub mode: Option<CoordinationMode>,
    /// Prioritized: how long the start of a robot not planned yet is reserved, s (10).
    pub start_reserve_s: f64,
    /// Prioritized: most re-schedulings (16).
    pub max_reschedules: usize,
    /// Prioritized: target step of the planning lattice, m (0.15; see
    /// [`crate::fleet::lattice::step_for`]).
    pub lattice_m: f64,
    /// Prioritized: the planning speed as a fraction of each robot's maximum speed (0.8).
    pub plan_speed_fraction: f64,
    /// Prioritized: the departure delay added per re-scheduling of a symmetric conflict, s (5).
    pub delay_step_s: f64,
    /// Prioritized: random restarts after the re-scheduling (32).
    pub random_restarts: usize,
    /// Prioritized: the extra gap the timed plans keep between two robots' discs, m (0.45,
    /// chosen on training scenes: 0.3 let the local planner's safety distance and its corner
    /// cutting bring robots that hold for each other closer than it admits, near doors; 0.6 left
    /// no room in a 1.2 m bay).
    pub plan_margin_m: f64,
    /// Prioritized, ours: all robots plan again from where they are when one of them is this
    /// far off its timed plan's path, m (0.5; 0: never). Escaping a moving obstacle takes a
    /// robot off its plan, and the order of passage of the old plans then holds robots that no
    /// longer conflict and lets others meet.
    pub replan_deviation_m: f64,
    /// Prioritized, ours: the shortest time between two such re-plannings, s (5).
    pub replan_interval_s: f64,
    /// Robots share their state within this range, m (5.0: the sensing range).
    pub comm_range_m: f64,
    /// Reactive: extra gap between the two discs that defines the conflict zone, m (0.3).
    pub margin_m: f64,
    /// How far ahead the paths are compared, s (10).
    pub horizon_s: f64,
    /// Time margin of a priority departure, s (1.0).
    pub tau_s: f64,
    /// Distance kept before the zone's entry beyond the stopping distance, m (0.5).
    pub hold_buffer_m: f64,
    /// How a secondary departure holds (default `true`, chosen on training seeds): `true` — the
    /// higher-priority robot's part of the zone becomes a row of still discs (its radius) that the
    /// lower-priority robot's local planner keeps out of, so it stops before the zone by itself
    /// and can still dodge moving obstacles; `false` — maximum braking at the hold point (the
    /// local planner only steers).
    pub keep_out: bool,
    /// Prioritized, IDWA+ (ours): when a moving obstacle would meet a robot where it stands
    /// within [`super::world::ESCAPE_LOOKAHEAD_S`], the robot's timed plan gives way — its
    /// speed cap, hold and turn in place are lifted and the local planner commands alone —
    /// instead of only when nothing the capped planner may do keeps clear of contact. The
    /// timed plans know nothing of the moving obstacles: a robot told to wait is otherwise a
    /// standing target. Default `true`, chosen on training seeds and checked on test seeds
    /// (`docs/paper-notes.md`, "Timed plans give way").
    pub plan_gives_way: bool,
    /// Prioritized, ours: how far (path length) a robot may lag behind the waypoint another
    /// waits for in the plans' order of passage, m ([`crate::fleet::execute::LAG_M`], 0.5,
    /// chosen on training seeds; 0.25 before session 8).
    pub plan_lag_m: f64,
}

impl Default for CoordinationParams {
    fn default() -> Self {
        CoordinationParams {
            mode: None,
            start_reserve_s: 10.0,
            max_reschedules: 16,
            lattice_m: 0.15,
            plan_speed_fraction: 0.8,
            delay_step_s: 5.0,
            random_restarts: 32,
            plan_margin_m: 0.45,
            replan_deviation_m: 0.5,
            replan_interval_s: 5.0,
            comm_range_m: 5.0,
            margin_m: 0.3,
            horizon_s: 10.0,
            tau_s: 1.0,
            hold_buffer_m: 0.5,
            keep_out: true,
            plan_gives_way: true,
            plan_lag_m: crate::fleet::execute::LAG_M,
        }
    }
}

impl CoordinationParams {
    /// Checks every field (finite, ≥ 0; `horizon_s` > 0); errors name `coordination.<key>`.
    pub fn validate(&self) -> crate::Result<()> {
        for (k, v) in [
            ("comm_range_m", self.comm_range_m),
            ("margin_m", self.margin_m),
            ("plan_margin_m", self.plan_margin_m),
            ("horizon_s", self.horizon_s),
            ("tau_s", self.tau_s),
            ("hold_buffer_m", self.hold_buffer_m),
            ("start_reserve_s", self.start_reserve_s),
            ("lattice_m", self.lattice_m),
            ("plan_speed_fraction", self.plan_speed_fraction),
            ("delay_step_s", self.delay_step_s),
            ("replan_deviation_m", self.replan_deviation_m),
            ("replan_interval_s", self.replan_interval_s),
            ("plan_lag_m", self.plan_lag_m),
        ] {
            let strict = matches!(k, "horizon_s" | "lattice_m" | "plan_speed_fraction");
            if !(v.is_finite() && v >= 0.0) || (strict && v <= 0.0) {
                return Err(crate::Error::param(
                    format!("coordination.{k}"),
                    v,
                    if strict {
                        "must be > 0"
                    } else {
                        "must be finite and ≥ 0"
                    },
                ));
            }
        }
        if self.lattice_m < 0.01 {
            return Err(crate::Error::param(
                "coordination.lattice_m",
                self.lattice_m,
                "must be ≥ 0.01 m",
            ));
        }
        if self.plan_speed_fraction > 1.0 {
            return Err(crate::Error::param(
                "coordination.plan_speed_fraction",
                self.plan_speed_fraction,
                "must be ≤ 1",
            ));
        }
        for (k, v) in [
            ("max_reschedules", self.max_reschedules),
            ("random_restarts", self.random_restarts),
        ] {
            if v > 1000 {
                return Err(crate::Error::param(
                    format!("coordination.{k}"),
                    v,
                    "must be ≤ 1000",
                ));
            }
        }
        Ok(())
    }
}

/// What one robot shares: where it is, its remaining guide, its limits.
#[derive(Debug, Clone, PartialEq)]
pub struct SharedState {
    /// Position, m.
    pub position: [f64; 2],
    /// Speed, m/s.
    pub speed_mps: f64,
    /// The remaining guide: the current position, then the guide's nodes still ahead.
    pub path: Vec<[f64; 2]>,
    /// Maximum speed, m/s.
    pub max_speed_mps: f64,
    /// Maximum linear deceleration, m/s².
    pub max_accel_mps2: f64,
    /// Disc radius, m.
    pub radius_m: f64,
}

/// Entry and exit times of a conflict zone (s from now; `f64::INFINITY` for an exit beyond the
/// horizon), and the distance along the low robot's path to its entry, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Conflict {
    /// `L` enters, s.
    pub t_in_low: f64,
    /// `L` leaves, s.
    pub t_out_low: f64,
    /// `H` enters, s.
    pub t_in_high: f64,
    /// `H` leaves, s.
    pub t_out_high: f64,
    /// Arc length from `L` to the zone's entry, m.
    pub s_in_low_m: f64,
    /// Points of `H`'s path inside the zone, every 0.3 m.
    pub zone_high: Vec<[f64; 2]>,
}

/// What the lower-priority robot does about one higher-priority robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Departure {
    /// No conflict zone within the horizon (or `L` is already in it).
    Free,
    /// Priority departure: `L` goes first.
    GoFirst,
    /// Secondary departure, not yet near the zone: `L` drives on.
    Approach,
    /// Secondary departure at the hold point: `L` brakes and waits.
    Hold,
}

/// Step of the arc-length sampling of the paths, m.
const DS_M: f64 = 0.1;

/// The points of `path` every `DS_M` of arc length up to `max_len_m` (the first point first).
fn sample(path: &[[f64; 2]], max_len_m: f64) -> Vec<[f64; 2]> {
    let mut out = vec![path[0]];
    let mut s = 0.0;
    let mut next = DS_M;
    for w in path.windows(2) {
        let l = dist(w[0], w[1]);
        while next <= s + l && next <= max_len_m {
            let f = (next - s) / l;
            out.push([
                w[0][0] + f * (w[1][0] - w[0][0]),
                w[0][1] + f * (w[1][1] - w[0][1]),
            ]);
            next += DS_M;
        }
        s += l;
        if s >= max_len_m {
            break;
        }
    }
    out
}

/// Distance from `p` to the polyline `poly` (a point if it has one vertex), m.
pub fn dist_to_polyline(p: [f64; 2], poly: &[[f64; 2]]) -> f64 {
    if poly.len() == 1 {
        return dist(p, poly[0]);
    }
    poly.windows(2)
        .map(|w| point_segment_m(p, w[0], w[1]))
        .fold(f64::INFINITY, f64::min)
}

/// The first run of samples of `a` within `gap` of the polyline `b`: (first index, index after
/// the run or `None` if it lasts to the end).
fn first_zone(a: &[[f64; 2]], b: &Sampled, gap: f64) -> Option<(usize, Option<usize>)> {
    let first = a.iter().position(|p| within(*p, b, gap))?;
    let end = a[first..]
        .iter()
        .position(|p| !within(*p, b, gap))
        .map(|k| first + k);
    Some((first, end))
}

/// Segments per box of [`Sampled::chunks`].
const CHUNK: usize = 8;

/// Whether a point is farther than `gap` (and a slack for rounding) from a box
/// `[x_min, y_min, x_max, y_max]`, so from everything inside it.
#[inline]
fn far_from(p: [f64; 2], q: &[f64; 4], gap: f64) -> bool {
    let pad = gap + 1e-9 * (1.0 + gap);
    p[0] < q[0] - pad || p[0] > q[2] + pad || p[1] < q[1] - pad || p[1] > q[3] + pad
}

/// `dist_to_polyline(p, b.points) < gap`, the same answer: boxes of [`CHUNK`] segments farther
/// than `gap` are skipped, and each segment's squared distance decides unless it lies within a
/// relative 10⁻⁹ of `gap²` (far beyond the rounding of either), where the distance itself does,
/// as before.
fn within(p: [f64; 2], b: &Sampled, gap: f64) -> bool {
    if far_from(p, &b.bbox, gap) {
        return false;
    }
    let g2 = gap * gap;
    let (lo, hi) = (g2 * (1.0 - 1e-9), g2 * (1.0 + 1e-9));
    let near = |q: [f64; 2]| {
        let (dx, dy) = (p[0] - q[0], p[1] - q[1]);
        let d2 = dx * dx + dy * dy;
        d2 < lo || (d2 <= hi && dist(p, q) < gap)
    };
    let poly = &b.points;
    if poly.len() == 1 {
        return near(poly[0]);
    }
    b.chunks.iter().enumerate().any(|(c, q)| {
        let end = ((c + 1) * CHUNK + 1).min(poly.len());
        !far_from(p, q, gap)
            && poly[c * CHUNK..end]
                .windows(2)
                .any(|w| near(segment_foot(p, w[0], w[1])))
    })
}

/// A robot's path within the horizon, sampled every `DS_M` ([`sample`]), with the samples'
/// bounding box `[x_min, y_min, x_max, y_max]`: computed once per robot and step.
struct Sampled {
    points: Vec<[f64; 2]>,
    bbox: [f64; 4],
    /// The box of each run of [`CHUNK`] segments (points `c·CHUNK ..= (c + 1)·CHUNK`).
    chunks: Vec<[f64; 4]>,
}

/// The bounding box `[x_min, y_min, x_max, y_max]` of `points`.
fn bbox_of(points: &[[f64; 2]]) -> [f64; 4] {
    points.iter().fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |q, p| {
            [
                q[0].min(p[0]),
                q[1].min(p[1]),
                q[2].max(p[0]),
                q[3].max(p[1]),
            ]
        },
    )
}

impl Sampled {
    fn of(s: &SharedState, p: &CoordinationParams) -> Self {
        Sampled::new(sample(&s.path, s.max_speed_mps.max(1e-9) * p.horizon_s))
    }

    fn new(points: Vec<[f64; 2]>) -> Self {
        let segments = points.len().saturating_sub(1);
        let chunks = (0..segments.div_ceil(CHUNK))
            .map(|c| bbox_of(&points[c * CHUNK..((c + 1) * CHUNK + 1).min(points.len())]))
            .collect();
        Sampled {
            bbox: bbox_of(&points),
            points,
            chunks,
        }
    }
}

/// The conflict zone of `low` with `high` within the horizon, if any.
pub fn conflict(low: &SharedState, high: &SharedState, p: &CoordinationParams) -> Option<Conflict> {
    conflict_sampled(low, high, &Sampled::of(low, p), &Sampled::of(high, p), p)
}

/// [`conflict`] from the two robots' sampled paths.
fn conflict_sampled(
    low: &SharedState,
    high: &SharedState,
    sa: &Sampled,
    sb: &Sampled,
    p: &CoordinationParams,
) -> Option<Conflict> {
    let gap = low.radius_m + high.radius_m + p.margin_m;
    let vl = low.max_speed_mps.max(1e-9);
    let vh = high.max_speed_mps.max(1e-9);
    // samples' boxes farther apart than the gap (and a slack for rounding): no sample of one is
    // within the gap of the other's path (the answer of `first_zone`, without it)
    let pad = gap + 1e-9 * (1.0 + gap);
    let (ab, bb) = (sa.bbox, sb.bbox);
    if ab[0] > bb[2] + pad || bb[0] > ab[2] + pad || ab[1] > bb[3] + pad || bb[1] > ab[3] + pad {
        return None;
    }
    let (a, b) = (&sa.points, &sb.points);
    let (li, lo) = first_zone(a, sb, gap)?;
    let (hi, ho) = first_zone(b, sa, gap)?;
    let t = |k: usize, v: f64| k as f64 * DS_M / v;
    Some(Conflict {
        t_in_low: t(li, vl),
        t_out_low: lo.map_or(f64::INFINITY, |k| t(k, vl)),
        t_in_high: t(hi, vh),
        t_out_high: ho.map_or(f64::INFINITY, |k| t(k, vh)),
        s_in_low_m: li as f64 * DS_M,
        zone_high: b[hi..ho.unwrap_or(b.len())]
            .iter()
            .step_by(3)
            .copied()
            .collect(),
    })
}

/// The departure of `low` about `high` (see the module docs).
pub fn departure(low: &SharedState, high: &SharedState, p: &CoordinationParams) -> Departure {
    departure_and_zone(low, high, p).0
}

/// [`departure`] and, for a secondary departure, the zone's points on `H`'s path.
pub fn departure_and_zone(
    low: &SharedState,
    high: &SharedState,
    p: &CoordinationParams,
) -> (Departure, Vec<[f64; 2]>) {
    departure_sampled(low, high, &Sampled::of(low, p), &Sampled::of(high, p), p)
}

/// [`departure_and_zone`] from the two robots' sampled paths.
fn departure_sampled(
    low: &SharedState,
    high: &SharedState,
    sa: &Sampled,
    sb: &Sampled,
    p: &CoordinationParams,
) -> (Departure, Vec<[f64; 2]>) {
    let Some(c) = conflict_sampled(low, high, sa, sb, p) else {
        return (Departure::Free, Vec::new());
    };
    if c.s_in_low_m <= 0.0 {
        return (Departure::Free, Vec::new()); // already inside: get out, do not stop there
    }
    if c.t_out_low + p.tau_s < c.t_in_high {
        return (Departure::GoFirst, Vec::new());
    }
    let stop_m = low.speed_mps * low.speed_mps / (2.0 * low.max_accel_mps2.max(1e-9));
    let d = if c.s_in_low_m <= stop_m + p.hold_buffer_m {
        Departure::Hold
    } else {
        Departure::Approach
    };
    (d, c.zone_high)
}

/// Priority ranks from path lengths: the shortest path gets rank 0; ties by index.
///
/// ```
/// use manoa_core::sim::coordination::ranks_by_length;
/// assert_eq!(ranks_by_length(&[5.0, 2.0, 5.0, 1.0]), vec![2, 1, 3, 0]);
/// ```
pub fn ranks_by_length(lengths: &[f64]) -> Vec<usize> {
    let mut order: Vec<usize> = (0..lengths.len()).collect();
    order.sort_by(|&i, &j| lengths[i].total_cmp(&lengths[j]).then(i.cmp(&j)));
    let mut rank = vec![0; lengths.len()];
    for (r, &i) in order.iter().enumerate() {
        rank[i] = r;
    }
    rank
}

/// The coordination state of a run: ranks, who holds now, and the counters.
#[derive(Debug, Clone, PartialEq)]
pub struct Coordination {
    /// Parameters.
    pub params: CoordinationParams,
    /// Priority rank per robot (0 highest).
    pub rank: Vec<usize>,
    /// Whether each robot holds (secondary departure at its hold point) in the current step.
    pub holding: Vec<bool>,
    /// Number of holds per robot (a hold that lasts several steps counts once).
    pub yields: Vec<u32>,
    /// Time spent holding per robot, s.
    pub wait_time_s: Vec<f64>,
    /// Priority departures taken per robot (counted per step and robot pair).
    pub go_first: Vec<u32>,
    /// With `keep_out`, the still discs `(centre, radius)` each robot keeps out of this step.
    pub keep_out: Vec<Vec<([f64; 2], f64)>>,
}

impl Coordination {
    /// A coordination of robots whose global paths have these lengths.
    pub fn new(params: CoordinationParams, path_lengths_m: &[f64]) -> Self {
        let n = path_lengths_m.len();
        Coordination {
            params,
            rank: ranks_by_length(path_lengths_m),
            holding: vec![false; n],
            yields: vec![0; n],
            wait_time_s: vec![0.0; n],
            go_first: vec![0; n],
            keep_out: vec![Vec::new(); n],
        }
    }

    /// Decides who holds this step from the shared states (`None` for a robot that is not
    /// running); updates the counters (`dt_s` of waiting per holding robot).
    pub fn decide(&mut self, shared: &[Option<SharedState>], dt_s: f64) {
        let n = shared.len();
        let mut hold = vec![false; n];
        self.keep_out.iter_mut().for_each(Vec::clear);
        // each robot's sampled path, once, for the pairs it is in
        let mut sampled: Vec<Option<Sampled>> = (0..n).map(|_| None).collect();
        for (l, sl) in shared.iter().enumerate() {
            let Some(sl) = sl else { continue };
            for (h, sh) in shared.iter().enumerate() {
                let Some(sh) = sh else { continue };
                if h == l
                    || self.rank[h] >= self.rank[l]
                    || dist(sl.position, sh.position) > self.params.comm_range_m
                {
                    continue;
                }
                for (k, s) in [(l, sl), (h, sh)] {
                    if sampled[k].is_none() {
                        sampled[k] = Some(Sampled::of(s, &self.params));
                    }
                }
                let (sa, sb) = (sampled[l].as_ref(), sampled[h].as_ref());
                let (d, zone) =
                    departure_sampled(sl, sh, sa.expect("set"), sb.expect("set"), &self.params);
                match d {
                    Departure::Hold => hold[l] = true,
                    Departure::GoFirst => self.go_first[l] += 1,
                    Departure::Free | Departure::Approach => {}
                }
                if self.params.keep_out && matches!(d, Departure::Hold | Departure::Approach) {
                    self.keep_out[l].extend(zone.into_iter().map(|c| (c, sh.radius_m)));
                }
            }
        }
        for (i, &h) in hold.iter().enumerate() {
            if h {
                if !self.holding[i] {
                    self.yields[i] += 1;
                }
                self.wait_time_s[i] += dt_s;
            }
        }
        self.holding = hold;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robot(path: Vec<[f64; 2]>, v: f64) -> SharedState {
        SharedState {
            position: path[0],
            speed_mps: v,
            path,
            max_speed_mps: 0.5,
            max_accel_mps2: 0.5,
            radius_m: 0.3,
        }
    }

    fn long() -> CoordinationParams {
        CoordinationParams {
            horizon_s: 30.0,
            ..Default::default()
        }
    }

    #[test]
    fn crossing_paths_give_a_zone_with_entry_and_exit_times() {
        let low = robot(vec![[0.0, 5.0], [10.0, 5.0]], 0.5);
        let high = robot(vec![[5.0, 0.0], [5.0, 10.0]], 0.5);
        let c = conflict(&low, &high, &long()).unwrap();
        // zone half-width 0.3 + 0.3 + 0.3 = 0.9 m around x = 5 on L's path, y = 5 on H's
        assert!((c.s_in_low_m - 4.2).abs() < 0.11, "{c:?}");
        assert!((c.t_in_low - 8.2).abs() < 0.3 && (c.t_in_high - 8.2).abs() < 0.3);
        assert!((c.t_out_low - 11.8).abs() < 0.3, "{c:?}"); // 5.9 m at 0.5 m/s
        // beyond the default 10 s horizon the exit is unknown: infinite
        let short = conflict(&low, &high, &CoordinationParams::default()).unwrap();
        assert!(short.t_out_low.is_infinite());
        // equal arrival: L cannot go first; far from the zone it approaches, near it holds
        assert_eq!(
            departure(&low, &high, &CoordinationParams::default()),
            Departure::Approach
        );
        // near the zone with H far: L clears it first; with H close too: L holds
        let near = robot(vec![[3.5, 5.0], [10.0, 5.0]], 0.5);
        assert_eq!(departure(&near, &high, &long()), Departure::GoFirst);
        let high_near = robot(vec![[5.0, 3.0], [5.0, 10.0]], 0.5);
        assert_eq!(departure(&near, &high_near, &long()), Departure::Hold);
    }

    #[test]
    fn a_robot_that_can_clear_the_zone_first_goes_first() {
        let low = robot(vec![[4.0, 5.0], [10.0, 5.0]], 0.5); // 1.1 m from the zone
        let high = robot(vec![[5.0, -6.0], [5.0, 10.0]], 0.5); // 10.1 m from it
        assert_eq!(departure(&low, &high, &long()), Departure::GoFirst);
    }

    #[test]
    fn parallel_far_paths_and_a_robot_inside_the_zone_are_free() {
        let low = robot(vec![[0.0, 0.0], [10.0, 0.0]], 0.5);
        let high = robot(vec![[0.0, 3.0], [10.0, 3.0]], 0.5);
        assert_eq!(
            departure(&low, &high, &CoordinationParams::default()),
            Departure::Free
        );
        let inside = robot(vec![[5.0, 5.0], [10.0, 5.0]], 0.5);
        let cross = robot(vec![[5.0, 0.0], [5.0, 10.0]], 0.5);
        assert_eq!(
            departure(&inside, &cross, &CoordinationParams::default()),
            Departure::Free
        );
    }

    #[test]
    fn holds_are_counted_once_and_the_waiting_time_accumulates() {
        let mut c = Coordination::new(CoordinationParams::default(), &[10.0, 5.0]);
        assert_eq!(c.rank, vec![1, 0]); // robot 1 (shorter path) first
        let low = robot(vec![[3.5, 5.0], [10.0, 5.0]], 0.5);
        let high = robot(vec![[5.0, 3.0], [5.0, 10.0]], 0.5);
        let shared = vec![Some(low), Some(high)];
        for _ in 0..3 {
            c.decide(&shared, 0.1);
        }
        assert_eq!(c.holding, vec![true, false]);
        assert_eq!(c.yields, vec![1, 0]);
        assert!((c.wait_time_s[0] - 0.3).abs() < 1e-12);
        c.decide(&[shared[0].clone(), None], 0.1); // the other has arrived
        assert_eq!(c.holding, vec![false, false]);
    }
}
