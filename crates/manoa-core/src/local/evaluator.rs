//! The evaluator: critics + weights, normalization of each column over the admissible
//! candidates, weighted sum (Eqs. 22 and 47), argmax.
//!
//! **σ and normalization** (Eq. 22's σ is not defined by the paper): each critic's column is
//! min–max scaled to `[0, 1]` over the admissible candidates ([`Normalization::MinMax`], the
//! default); a column without spread (all equal, or a single admissible candidate) becomes
//! all 0 — it carries no preference. σ is the identity on the weighted sum of normalized
//! terms. Ties go to the lowest candidate index (the sampling order, `v` outer, `ω` inner),
//! so decisions are deterministic.

use super::context::LocalContext;
use super::critics::{Critic, Score};
use serde::{Deserialize, Serialize};

/// How a critic's column is normalized over the admissible candidates.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Normalization {
    /// `(x − min)/(max − min)`; 0 for every candidate when `max = min`.
    #[default]
    MinMax,
    /// `x / Σ x` (the common DWA implementation; meaningful for non-negative terms); 0 when
    /// the sum is 0.
    SumToOne,
    /// Raw values (Nav2 DWB's plain weighted sum).
    None,
}

/// One admissible candidate's row in an [`Evaluation`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CandidateRow {
    /// Linear speed, m/s.
    pub v_mps: f64,
    /// Yaw rate, rad/s.
    pub omega_rps: f64,
    /// Raw term of each critic (same order as [`Evaluation::critics`]).
    pub raw: Vec<f64>,
    /// Normalized term of each critic.
    pub normalized: Vec<f64>,
    /// Weighted sum `G(v, ω)`.
    pub total: f64,
}

/// The per-cycle record (Nav2 DWB's `LocalPlanEvaluation`): why a command won.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Evaluation {
    /// Critic names, in evaluation order.
    pub critics: Vec<&'static str>,
    /// Their weights.
    pub weights: Vec<f64>,
    /// Every admissible candidate.
    pub rows: Vec<CandidateRow>,
    /// Index of the winner in `rows`, if any candidate was admissible.
    pub winner: Option<usize>,
}

/// The result of one control cycle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Decision {
    /// Commanded linear speed, m/s.
    pub v_mps: f64,
    /// Commanded yaw rate, rad/s.
    pub omega_rps: f64,
    /// Whether no candidate was admissible and the robot brakes at maximum deceleration.
    pub braking: bool,
    /// Whether no candidate of the window was free of contact over the horizon (before any
    /// escape targets, [`crate::local::GateOptions::escape`]).
    pub threatened: bool,
    /// Number of sampled candidates.
    pub candidates: usize,
    /// Number of admissible candidates.
    pub admissible: usize,
    /// Rejections tallied by `(critic, reason)`: `(name, reason, count)`, sorted.
    pub rejections: Vec<(&'static str, &'static str, usize)>,
    /// The full table, when requested.
    pub evaluation: Option<Evaluation>,
}

/// Critics with their weights (weight 0 disables a critic unless it is a gate).
pub struct Evaluator {
    critics: Vec<(Box<dyn Critic>, f64)>,
    /// The normalization of every column.
    pub normalization: Normalization,
    /// Scratch of [`Evaluator::evaluate_scaled`], reused between calls: the critics' columns
    /// (grown only: each critic writes every entry of its column), the normalized columns (the
    /// same), the admissible candidates, the critics that run and the candidates' totals.
    table: Vec<Score>,
    norm: Vec<f64>,
    admissible: Vec<usize>,
    active: Vec<usize>,
    totals: Vec<f64>,
    scales: Vec<Scale>,
    /// The critics' upper bounds ([`Critic::score_bounds`]), laid out as `table`; per admissible
    /// row whether its total is a bound; the rows made exact, in order.
    upper: Vec<f64>,
    loose_cols: Vec<bool>,
    uncertain: Vec<bool>,
    pending: Vec<usize>,
}

/// How one column of the last [`Evaluator::evaluate`] was normalized: `(x − offset) / divisor`,
/// or `None` when the column carried no preference (every value became 0).
pub type Scale = Option<(f64, f64)>;

impl std::fmt::Debug for Evaluator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Evaluator")
            .field(
                "critics",
                &self
                    .critics
                    .iter()
                    .map(|(c, w)| (c.name(), *w))
                    .collect::<Vec<_>>(),
            )
            .field("normalization", &self.normalization)
            .finish()
    }
}

/// The winner of [`Evaluator::evaluate`]: candidate index (if any admissible) and record.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Index of the best admissible candidate.
    pub best: Option<usize>,
    /// Number of admissible candidates.
    pub admissible: usize,
    /// Rejection tally `(critic, reason, count)`.
    pub rejections: Vec<(&'static str, &'static str, usize)>,
    /// The table, when requested.
    pub evaluation: Option<Evaluation>,
    /// Whether a gate critic found no candidate free of contact ([`super::critics::Critic::threatened`]).
    pub threatened: bool,
}

impl Evaluator {
    /// An evaluator without critics.
    pub fn new(normalization: Normalization) -> Self {
        Evaluator {
            critics: Vec::new(),
            normalization,
            table: Vec::new(),
            norm: Vec::new(),
            admissible: Vec::new(),
            active: Vec::new(),
            totals: Vec::new(),
            scales: Vec::new(),
            upper: Vec::new(),
            loose_cols: Vec::new(),
            uncertain: Vec::new(),
            pending: Vec::new(),
        }
    }

    /// Adds a critic with its weight (builder style).
    pub fn with(mut self, critic: Box<dyn Critic>, weight: f64) -> Self {
        self.critics.push((critic, weight));
        self
    }

    /// `(name, weight)` of every critic.
    pub fn weights(&self) -> Vec<(&'static str, f64)> {
        self.critics.iter().map(|(c, w)| (c.name(), *w)).collect()
    }

    /// Whether a gate critic asks the planner to escape when threatened ([`Critic::escapes`]).
    pub fn escapes(&self) -> bool {
        self.critics.iter().any(|(c, _)| c.is_gate() && c.escapes())
    }

    /// The poses of the shared obstacle prediction the critics read (the most any reads,
    /// [`Critic::predicted_poses`]).
    pub fn predicted_poses(&self, rollout_poses: usize, dt_s: f64) -> usize {
        (self.critics.iter())
            .map(|(c, _)| c.predicted_poses(rollout_poses, dt_s))
            .max()
            .unwrap_or(0)
    }

    /// Sets the weight of the critic called `name`; returns false if there is none.
    pub fn set_weight(&mut self, name: &str, weight: f64) -> bool {
        for (c, w) in &mut self.critics {
            if c.name() == name {
                *w = weight;
                return true;
            }
        }
        false
    }

    /// Replaces the critic of the same name (keeping its place) with `critic` and `weight`,
    /// or appends it.
    pub fn replace(&mut self, critic: Box<dyn Critic>, weight: f64) {
        match self
            .critics
            .iter()
            .position(|(c, _)| c.name() == critic.name())
        {
            Some(k) => self.critics[k] = (critic, weight),
            None => self.critics.push((critic, weight)),
        }
    }

    /// Mutable access to the critic called `name` (to change its parameters).
    pub fn critic_mut(&mut self, name: &str) -> Option<&mut Box<dyn Critic>> {
        self.critics
            .iter_mut()
            .find(|(c, _)| c.name() == name)
            .map(|(c, _)| c)
    }

    /// The column scales of the last [`Evaluator::evaluate`] (one per critic that ran: weight
    /// ≠ 0 or a gate, in evaluation order).
    pub fn scales(&self) -> &[Scale] {
        &self.scales
    }

    /// Scores all candidates of `ctx`, drops illegal ones, normalizes, sums, picks the max.
    pub fn evaluate(&mut self, ctx: &LocalContext<'_>, record: bool) -> Outcome {
        self.evaluate_scaled(ctx, record, None)
    }

    /// [`Evaluator::evaluate`], normalizing each column with the given scales (those of an
    /// earlier evaluation of the same cycle, [`Evaluator::scales`]) instead of this candidate
    /// set's own, after [`Critic::prepare_refined`]: the second stage of
    /// [`crate::local::Refine`]. `None`: the set's own, as `evaluate`.
    pub fn evaluate_scaled(
        &mut self,
        ctx: &LocalContext<'_>,
        record: bool,
        fixed: Option<&[Scale]>,
    ) -> Outcome {
        let n = ctx.rollouts.len();
        let mut active = std::mem::take(&mut self.active);
        active.clear();
        active.extend(
            (0..self.critics.len())
                .filter(|&k| self.critics[k].1 != 0.0 || self.critics[k].0.is_gate()),
        );
        let m = active.len();
        // (no fill: every critic writes each entry of its column, `Critic::score`)
        if self.table.len() < m * n {
            self.table.resize(m * n, Score::Value(0.0));
        }
        // bounds where a critic gives them (`Critic::score_bounds`), made exact where they can
        // change the winner or a scale; not for the record, nor where a column's scale reads
        // more than its extremes
        let bounded = !record && (fixed.is_some() || self.normalization == Normalization::MinMax);
        if bounded && self.upper.len() < m * n {
            self.upper.resize(m * n, 0.0);
        }
        self.loose_cols.clear();
        for (a, &k) in active.iter().enumerate() {
            let critic = &mut self.critics[k].0;
            if fixed.is_some() {
                critic.prepare_refined(ctx);
            } else {
                critic.prepare(ctx);
            }
            let col = &mut self.table[a * n..(a + 1) * n];
            let loose = if bounded {
                critic.score_bounds(ctx, col, &mut self.upper[a * n..(a + 1) * n])
            } else {
                critic.score(ctx, col);
                false
            };
            self.loose_cols.push(loose);
        }
        // admissibility and the rejection tally (first illegal critic per candidate)
        self.admissible.clear();
        let mut rejections: Vec<(&'static str, &'static str, usize)> = Vec::new();
        for c in 0..n {
            let mut bad = None;
            for (a, &k) in active.iter().enumerate() {
                if let Score::Illegal(reason) = self.table[a * n + c] {
                    bad = Some((self.critics[k].0.name(), reason));
                    break;
                }
            }
            match bad {
                None => self.admissible.push(c),
                Some((name, reason)) => {
                    match rejections
                        .iter_mut()
                        .find(|(n2, r2, _)| *n2 == name && *r2 == reason)
                    {
                        Some(e) => e.2 += 1,
                        None => rejections.push((name, reason, 1)),
                    }
                }
            }
        }
        rejections.sort();
        let na = self.admissible.len();
        // normalized columns over the admissible candidates (no fill: each column is written
        // in full below, its raw values first)
        if self.norm.len() < m * na {
            self.norm.resize(m * na, 0.0);
        }
        if fixed.is_none() {
            self.scales.clear();
        }
        self.uncertain.clear();
        self.uncertain.resize(na, false);
        for (a, &k) in active.iter().enumerate() {
            let floor = self.critics[k].0.min_span();
            if !(self.loose_cols[a] && self.loose_column(a, n)) {
                self.normalize_exact(a, n, floor, fixed);
                continue;
            }
            let scale = match fixed {
                Some(sc) => Some(sc[a]),
                None => self.scale_from_bounds(a, n, floor),
            };
            let Some(scale) = scale else {
                // the bounds do not settle the scale: the column exact, as without them
                self.exact_column(ctx, a, k, n);
                self.normalize_exact(a, n, floor, fixed);
                continue;
            };
            if fixed.is_none() {
                self.scales.push(scale);
            }
            // the upper bounds' normalized values (exact where the bounds meet): a total from
            // them is at least the exact total (rounding is monotone, the weights ≥ 0)
            for (r, &c) in self.admissible.iter().enumerate() {
                let lo = self.table[a * n + c].value().unwrap_or(0.0);
                let (nl, nu) = (
                    normalized(scale, lo),
                    normalized(scale, self.upper[a * n + c]),
                );
                self.norm[a * na + r] = nu;
                self.uncertain[r] |= nl.to_bits() != nu.to_bits();
            }
        }
        // every candidate's weighted sum, column by column: the same additions in the same
        // order as a sum per candidate (from -0.0, as `Iterator::sum`), bit for bit, but the
        // candidates side by side instead of one chain of dependent additions each
        let totals = &mut self.totals;
        totals.clear();
        totals.resize(na, -0.0);
        for (a, &k) in active.iter().enumerate() {
            let w = self.critics[k].1;
            for (t, &x) in totals.iter_mut().zip(&self.norm[a * na..(a + 1) * na]) {
                *t += w * x;
            }
        }
        // the best exact total: the lowest row among equals (the first strictly greater)
        let mut best: Option<(usize, f64)> = None;
        for (r, &g) in self.totals.iter().enumerate() {
            if !self.uncertain[r] && best.is_none_or(|(_, b)| g > b) {
                best = Some((r, g));
            }
        }
        // then the rows whose total is a bound, each made exact while its bound can beat the
        // best (one below it, or equal in a later row, cannot win), the largest bound first
        let mut pending = std::mem::take(&mut self.pending);
        pending.clear();
        pending.extend((0..na).filter(|&r| self.uncertain[r]));
        // (`pending` keeps the rows not yet made exact, ascending; most are never needed, so
        // the largest is found by a scan rather than a sort)
        while let Some(i) = largest(&self.totals, &pending) {
            let r = pending[i];
            if let Some((b, g)) = best {
                let t = self.totals[r];
                if !(t > g || (t == g && r < b)) {
                    break;
                }
            }
            pending.swap_remove(i);
            let t = self.exact_row(ctx, &active, r, n, fixed);
            if best.is_none_or(|(b, g)| t > g || (t == g && r < b)) {
                best = Some((r, t));
            }
        }
        self.pending = pending;
        let totals = &self.totals;
        let evaluation = record.then(|| Evaluation {
            critics: active.iter().map(|&k| self.critics[k].0.name()).collect(),
            weights: active.iter().map(|&k| self.critics[k].1).collect(),
            rows: (0..na)
                .map(|r| {
                    let c = self.admissible[r];
                    CandidateRow {
                        v_mps: ctx.rollouts.v_mps[c],
                        omega_rps: ctx.rollouts.omega_rps[c],
                        raw: (0..m)
                            .map(|a| self.table[a * n + c].value().unwrap_or(f64::NAN))
                            .collect(),
                        normalized: (0..m).map(|a| self.norm[a * na + r]).collect(),
                        total: totals[r],
                    }
                })
                .collect(),
            winner: best.map(|(r, _)| r),
        });
        let threatened = active
            .iter()
            .any(|&k| self.critics[k].0.is_gate() && self.critics[k].0.threatened());
        self.active = active;
        Outcome {
            best: best.map(|(r, _)| self.admissible[r]),
            admissible: na,
            rejections,
            evaluation,
            threatened,
        }
    }
    /// Whether column `a` (of `n` candidates) holds an admissible entry that is a bound, not
    /// exact ([`Critic::score_bounds`]).
    fn loose_column(&self, a: usize, n: usize) -> bool {
        (self.admissible.iter()).any(|&c| self.loose(a, a * n + c))
    }

    /// Whether entry `i` of the table, in column `a`, is a bound (its value and upper bound
    /// differ, in a column of bounds).
    fn loose(&self, a: usize, i: usize) -> bool {
        self.loose_cols[a]
            && matches!(self.table[i], Score::Value(v) if v.to_bits() != self.upper[i].to_bits())
    }

    /// Column `a`'s min–max scale, as [`Evaluator::normalize_exact`] would find it from the
    /// exact values, when the bounds settle it: its smallest value is the smallest lower bound
    /// (when the admissible candidates are the critic's own), and the span and the spread come
    /// out the same from the largest lower and the largest upper bound. `None` otherwise.
    fn scale_from_bounds(&self, a: usize, n: usize, floor: f64) -> Option<Scale> {
        let col = &self.table[a * n..(a + 1) * n];
        let own = col.iter().filter(|s| s.value().is_some()).count();
        if own != self.admissible.len() {
            return None;
        }
        let (mut lo, mut h0, mut h1) = (f64::INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
        for &c in &self.admissible {
            let x = col[c].value().unwrap_or(0.0);
            lo = lo.min(x);
            h0 = h0.max(x);
            h1 = h1.max(self.upper[a * n + c]);
        }
        // (the exact largest lies in [h0, h1]; span and spread are monotone in it there when
        // it keeps its sign)
        let span = |h: f64| (h - lo).max(floor);
        let spread = |h: f64| span(h) > 1e-12 * (1.0 + h.abs());
        let settled = span(h0).to_bits() == span(h1).to_bits()
            && spread(h0) == spread(h1)
            && !(h0 < 0.0 && h1 > 0.0);
        settled.then(|| spread(h0).then_some((lo, span(h0))))
    }

    /// Makes every admissible entry of column `a` (critic `k`) exact ([`Critic::rescore`]).
    fn exact_column(&mut self, ctx: &LocalContext<'_>, a: usize, k: usize, n: usize) {
        for i in 0..self.admissible.len() {
            let c = self.admissible[i];
            if self.loose(a, a * n + c) {
                let col = &mut self.table[a * n..(a + 1) * n];
                self.critics[k].0.rescore(ctx, c, col);
                self.upper[a * n + c] = col[c].value().unwrap_or(f64::NAN);
            }
        }
    }

    /// Admissible row `r`'s exact total: its bounds made exact ([`Critic::rescore`]) and
    /// normalized with their columns' scales, then summed as the columns are.
    fn exact_row(
        &mut self,
        ctx: &LocalContext<'_>,
        active: &[usize],
        r: usize,
        n: usize,
        fixed: Option<&[Scale]>,
    ) -> f64 {
        let (na, c) = (self.admissible.len(), self.admissible[r]);
        let mut t = -0.0;
        for (a, &k) in active.iter().enumerate() {
            if self.loose(a, a * n + c) {
                let col = &mut self.table[a * n..(a + 1) * n];
                self.critics[k].0.rescore(ctx, c, col);
                let x = col[c].value().unwrap_or(0.0);
                self.upper[a * n + c] = x;
                let scale = fixed.map_or(self.scales[a], |sc| sc[a]);
                self.norm[a * na + r] = normalized(scale, x);
            }
            t += self.critics[k].1 * self.norm[a * na + r];
        }
        self.totals[r] = t;
        t
    }

    /// Column `a`'s normalized values over the admissible candidates from its exact values (the
    /// given scales, or the column's own, pushed onto `scales`).
    fn normalize_exact(&mut self, a: usize, n: usize, floor: f64, fixed: Option<&[Scale]>) {
        let na = self.admissible.len();
        let col = &self.table[a * n..(a + 1) * n];
        let out = &mut self.norm[a * na..(a + 1) * na];
        // the raw values first, normalized in place (one pass over the scores, not two)
        for (o, &c) in out.iter_mut().zip(&self.admissible) {
            *o = col[c].value().unwrap_or(0.0);
        }
        if let Some(sc) = fixed {
            for o in out.iter_mut() {
                *o = sc[a].map_or(0.0, |(off, div)| (*o - off) / div);
            }
            return;
        }
        match self.normalization {
            Normalization::MinMax => {
                let (lo, hi) = out
                    .iter()
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &x| {
                        (l.min(x), h.max(x))
                    });
                let span = (hi - lo).max(floor);
                let spread = span > 1e-12 * (1.0 + hi.abs());
                for o in out.iter_mut() {
                    *o = if spread { (*o - lo) / span } else { 0.0 };
                }
                self.scales.push(spread.then_some((lo, span)));
            }
            Normalization::SumToOne => {
                let s: f64 = out.iter().sum();
                for o in out.iter_mut() {
                    *o = if s.abs() > 1e-300 { *o / s } else { 0.0 };
                }
                self.scales.push((s.abs() > 1e-300).then_some((0.0, s)));
            }
            Normalization::None => {
                self.scales.push(Some((0.0, 1.0)));
            }
        }
    }
}

/// The position in `rows` of the row with the largest total (the lowest row among equals), if
/// any.
fn largest(totals: &[f64], rows: &[usize]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, &r) in rows.iter().enumerate() {
        let better = best.is_none_or(|j| {
            let (t, u) = (totals[r], totals[rows[j]]);
            t > u || (t == u && r < rows[j])
        });
        if better {
            best = Some(i);
        }
    }
    best
}

/// `x` normalized with `scale`: `(x − offset) / divisor`, 0 without one.
#[inline]
fn normalized(scale: Scale, x: f64) -> f64 {
    scale.map_or(0.0, |(off, div)| (x - off) / div)
}
