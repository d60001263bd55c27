//! The chaotic dynamic inertia weight of MANOA (paper Eqs. 23–25).
//!
//! Eq. 23: `k(t) = |1 − 2·k(t−1)²|`, `k(0) ≠ ½` (a chaotic map on [0, 1]).
//! Eq. 24 (OCR): `v(t) = (w_max − w_min)·(1 − s^{1/4} + |k(t)|·(1 − s² − (1 − s)^{1/4})) + w_min`,
//! `s = t/T`.
//! Eq. 25: `w(t) = 1 + (1 − v(t))` if `rand₁ ≥ ½` and `v(t) ≥ 7·w_max/9`, else `v(t)`.
//!
//! Taken literally ([`InertiaReading::Literal`]) Eq. 24 goes negative in the second half of
//! the run and reaches the `v ≥ 7·w_max/9` branch only in the first ~0.24 % of it, which
//! contradicts the prose ("early iterations weight the previous position more … later,
//! chaotic factors may sometimes increase it"). [`InertiaReading::ConvexMix`] (the default)
//! reads the first term as `(1 − s)^{1/4}`: then Eq. 24 is the chaotic convex combination
//! `v = w_min + (w_max − w_min)·[(1 − |k|)·(1 − s)^{1/4} + |k|·(1 − s²)]` of two decreasing
//! curves, so `v ∈ [w_min, w_max]` always, starts at `w_max`, ends at `w_min`, and Eq. 25's
//! boost `w = 2 − v ∈ [2 − w_max, 2 − 7·w_max/9] = [1.1, 1.3]` is reachable while `v ≥ 0.7` (up to about the
//! first 47–63 % of the run, depending on k). Either reading's `w` is finally clamped into
//! `[lower, upper]`.
//!
//! The weight multiplies the `X_i^t` base term of the NOA updates that start from `X_i^t`
//! (Eq. 3 case 1, Eqs. 6–7 for RP1/RP2, Eqs. 13/15); see `algorithms::noa`.

use crate::error::OptimError;
use crate::random::Random;

/// How Eq. 24 is read; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InertiaReading {
    /// Eq. 24 exactly as printed: `1 − s^{1/4} + |k|·(1 − s² − (1 − s)^{1/4})`.
    Literal,
    /// First term read as `(1 − s)^{1/4}`: a chaotic convex mix of `(1 − s)^{1/4}` and
    /// `1 − s²`.
    ConvexMix,
}

/// Parameters of the chaotic inertia weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InertiaWeight {
    /// Reading of Eq. 24.
    pub reading: InertiaReading,
    /// `w_max` (paper: 0.9).
    pub w_max: f64,
    /// `w_min` (paper: 0).
    pub w_min: f64,
    /// `k(0)`, in (0, 1) and not ½ or 1/√2 (which fall onto fixed points of Eq. 23).
    pub k0: f64,
    /// Lower clamp of `w` (a sanity bound, 0 by default).
    pub lower: f64,
    /// Upper clamp of `w` (a sanity bound, 2 by default).
    pub upper: f64,
}

impl Default for InertiaWeight {
    fn default() -> Self {
        Self::paper()
    }
}

impl InertiaWeight {
    /// The paper's constants (w_max = 0.9, w_min = 0) with the [`InertiaReading::ConvexMix`]
    /// reading, k(0) = 0.3, w clamped to [0, 2].
    pub fn paper() -> Self {
        Self {
            reading: InertiaReading::ConvexMix,
            w_max: 0.9,
            w_min: 0.0,
            k0: 0.3,
            lower: 0.0,
            upper: 2.0,
        }
    }

    /// Checks the parameters, naming the first bad one.
    pub fn validate(&self) -> Result<(), OptimError> {
        let bad = |name: &str, value: f64, expected: &str| {
            Err(OptimError::InvalidParameter {
                name: name.into(),
                value,
                expected: expected.into(),
            })
        };
        if !(self.w_max.is_finite() && self.w_max > 0.0 && self.w_max <= 2.0) {
            return bad("w_max", self.w_max, "0 < w_max <= 2");
        }
        if !(self.w_min.is_finite() && self.w_min >= 0.0 && self.w_min < self.w_max) {
            return bad("w_min", self.w_min, "0 <= w_min < w_max");
        }
        let fixed = [0.5, std::f64::consts::FRAC_1_SQRT_2];
        if !(self.k0 > 0.0 && self.k0 < 1.0) || fixed.iter().any(|f| (self.k0 - f).abs() < 1e-9) {
            return bad("k0", self.k0, "0 < k0 < 1, k0 != 1/2, k0 != 1/sqrt(2)");
        }
        if !(self.lower.is_finite() && self.upper.is_finite() && self.lower < self.upper) {
            return bad("w_lower", self.lower, "finite, below w_upper");
        }
        Ok(())
    }

    /// Eq. 23: the next chaotic value. Restarts from `k0` if the orbit lands on a fixed point
    /// (0, ½ or 1) in floating point.
    pub fn next_k(&self, k: f64) -> f64 {
        let next = (1.0 - 2.0 * k * k).abs(); // Eq. 23
        if next < 1e-12 || (next - 0.5).abs() < 1e-12 || (1.0 - next) < 1e-12 {
            self.k0
        } else {
            next
        }
    }

    /// Eq. 24 under the configured reading, at `s = t/T` with chaotic value `k`.
    pub fn v(&self, s: f64, k: f64) -> f64 {
        let k = k.abs();
        let mix = match self.reading {
            // Eq. 24 as printed.
            InertiaReading::Literal => {
                1.0 - s.powf(0.25) + k * (1.0 - s * s - (1.0 - s).powf(0.25))
            }
            // Eq. 24 with (1 − s)^{1/4} as first term.
            InertiaReading::ConvexMix => {
                (1.0 - s).powf(0.25) + k * (1.0 - s * s - (1.0 - s).powf(0.25))
            }
        };
        (self.w_max - self.w_min) * mix + self.w_min
    }

    /// Eq. 25 (then the clamp): `w` from `v` and one uniform `rand₁`.
    pub fn w_from_v(&self, v: f64, rand1: f64) -> f64 {
        let w = if rand1 >= 0.5 && v >= 7.0 * self.w_max / 9.0 {
            1.0 + (1.0 - v) // Eq. 25, first case
        } else {
            v // Eq. 25, otherwise
        };
        w.clamp(self.lower, self.upper)
    }

    /// One update per pass: advances `k` (Eq. 23), draws `rand₁` (one uniform) and returns
    /// `w(t)` at `s = t/T` (Eqs. 24–25).
    ///
    /// ```
    /// use manoa_optim::strategies::inertia::InertiaWeight;
    /// use manoa_optim::Scripted;
    /// let iw = InertiaWeight::paper();
    /// let mut k = iw.k0;
    /// // s = 0: v = w_max whatever k; rand₁ = 0.9 >= 1/2 takes the boost 2 − v.
    /// let w = iw.next_w(&mut k, 0.0, &mut Scripted::new().uniforms(&[0.9]));
    /// assert!((w - 1.1).abs() < 1e-12);
    /// ```
    pub fn next_w(&self, k: &mut f64, s: f64, rng: &mut dyn Random) -> f64 {
        *k = self.next_k(*k);
        let rand1 = rng.uniform();
        self.w_from_v(self.v(s, *k), rand1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inertia_weight_matches_eq24_at_t0_and_tmax() {
        for reading in [InertiaReading::Literal, InertiaReading::ConvexMix] {
            let iw = InertiaWeight {
                reading,
                ..InertiaWeight::paper()
            };
            for k in [0.1, 0.7, 0.99] {
                assert!((iw.v(0.0, k) - 0.9).abs() < 1e-12);
                assert!(iw.v(1.0, k).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn literal_reading_goes_negative_and_is_clamped() {
        let iw = InertiaWeight {
            reading: InertiaReading::Literal,
            ..InertiaWeight::paper()
        };
        assert!(iw.v(0.7, 1.0) < 0.0);
        assert_eq!(iw.w_from_v(iw.v(0.7, 1.0), 0.0), 0.0);
    }

    #[test]
    fn convex_mix_stays_in_range_and_boosts_early() {
        let iw = InertiaWeight::paper();
        let mut k = iw.k0;
        for i in 0..=1000 {
            let s = f64::from(i) / 1000.0;
            k = iw.next_k(k);
            let v = iw.v(s, k);
            assert!((-1e-12..=0.9 + 1e-12).contains(&v), "v = {v} at s = {s}");
            let w = iw.w_from_v(v, 0.9);
            assert!((0.0..=1.3 + 1e-12).contains(&w));
        }
        // Boost reachable at s = 0.4 whatever k.
        assert!(iw.w_from_v(iw.v(0.4, 1.0), 0.9) > 1.0);
        assert!(iw.w_from_v(iw.v(0.4, 0.0), 0.9) > 1.0);
    }

    #[test]
    fn chaotic_map_is_eq23_and_avoids_fixed_points() {
        let iw = InertiaWeight::paper();
        assert!((iw.next_k(0.3) - 0.82).abs() < 1e-12);
        assert_eq!(iw.next_k(0.0), iw.k0);
        assert!(iw.validate().is_ok());
        assert!(InertiaWeight { k0: 0.5, ..iw }.validate().is_err());
    }
}
