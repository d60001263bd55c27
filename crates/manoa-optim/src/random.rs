//! The random-source trait every algorithm draws through, its implementation for [`Rng`] and
//! a scripted stream for hand-computed tests.

use std::collections::VecDeque;

use rand::RngExt;

use crate::rng::Rng;

/// A source of the three kinds of random numbers the algorithms use.
///
/// Algorithms draw only through this trait, so a test can script every draw.
pub trait Random {
    /// A uniform deviate in `[0, 1)`.
    fn uniform(&mut self) -> f64;
    /// A standard normal deviate.
    fn normal(&mut self) -> f64;
    /// A uniform index in `0..n` (`n >= 1`).
    fn index(&mut self, n: usize) -> usize;

    /// Two independent standard normal deviates; the default draws `normal()` twice (in
    /// order), [`Rng`] returns both halves of one Box–Muller transform.
    fn normal_pair(&mut self) -> (f64, f64) {
        let a = self.normal();
        (a, self.normal())
    }

    /// A fair coin: `uniform() < 0.5`. Replaces the reference codes' `rand < rand`, which has
    /// the same probability 1/2.
    fn coin(&mut self) -> bool {
        self.uniform() < 0.5
    }

    /// A uniform deviate in `[low, high)`.
    fn uniform_in(&mut self, low: f64, high: f64) -> f64 {
        low + self.uniform() * (high - low)
    }

    /// The concrete [`Rng`] behind this source, if it is one (`None` by default).
    ///
    /// Hot loops dispatch on it once per vector and run a copy monomorphized for [`Rng`]
    /// (draws inlined, no virtual call per number); any other source, a [`Scripted`]
    /// stream for instance, runs the same generic code through `dyn Random`. Both copies
    /// make the same draws in the same order.
    fn as_rng(&mut self) -> Option<&mut Rng> {
        None
    }
}

impl Random for Rng {
    #[inline]
    fn uniform(&mut self) -> f64 {
        self.random::<f64>()
    }

    /// Box–Muller from two uniforms (the sine partner is discarded, so no state is kept
    /// outside the generator).
    #[inline]
    fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.random::<f64>(); // (0, 1]
        let u2 = self.random::<f64>();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    #[inline]
    fn normal_pair(&mut self) -> (f64, f64) {
        let u1 = 1.0 - self.random::<f64>();
        let u2 = self.random::<f64>();
        let r = (-2.0 * u1.ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * u2).sin_cos();
        (r * c, r * s)
    }

    #[inline]
    fn index(&mut self, n: usize) -> usize {
        assert!(n >= 1, "index(n) needs n >= 1");
        self.random_range(0..n)
    }

    fn as_rng(&mut self) -> Option<&mut Rng> {
        Some(self)
    }
}

/// A scripted random stream for tests: queues of uniforms, normals and indices, consumed in
/// order. Drawing from an empty queue panics with a message naming the queue (test-only use).
///
/// ```
/// use manoa_optim::{Random, Scripted};
/// let mut s = Scripted::new().uniforms(&[0.25]).normals(&[-1.0]).indices(&[2]);
/// assert_eq!(s.uniform(), 0.25);
/// assert_eq!(s.normal(), -1.0);
/// assert_eq!(s.index(3), 2);
/// assert!(s.is_exhausted());
/// ```
#[derive(Debug, Clone, Default)]
pub struct Scripted {
    uniforms: VecDeque<f64>,
    normals: VecDeque<f64>,
    indices: VecDeque<usize>,
}

impl Scripted {
    /// An empty script.
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends uniforms.
    pub fn uniforms(mut self, u: &[f64]) -> Self {
        self.uniforms.extend(u);
        self
    }

    /// Appends normals.
    pub fn normals(mut self, n: &[f64]) -> Self {
        self.normals.extend(n);
        self
    }

    /// Appends indices.
    pub fn indices(mut self, i: &[usize]) -> Self {
        self.indices.extend(i);
        self
    }

    /// Whether every queue is empty (a test checks that the script was consumed exactly).
    pub fn is_exhausted(&self) -> bool {
        self.uniforms.is_empty() && self.normals.is_empty() && self.indices.is_empty()
    }

    /// Remaining (uniforms, normals, indices).
    pub fn remaining(&self) -> (usize, usize, usize) {
        (self.uniforms.len(), self.normals.len(), self.indices.len())
    }
}

impl Random for Scripted {
    fn uniform(&mut self) -> f64 {
        self.uniforms
            .pop_front()
            .expect("Scripted random stream: no uniform left in the script")
    }

    fn normal(&mut self) -> f64 {
        self.normals
            .pop_front()
            .expect("Scripted random stream: no normal left in the script")
    }

    fn index(&mut self, n: usize) -> usize {
        let i = self
            .indices
            .pop_front()
            .expect("Scripted random stream: no index left in the script");
        assert!(
            i < n,
            "Scripted random stream: index {i} is not below n = {n}"
        );
        i
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::rng_from_seed;

    #[test]
    fn rng_normal_has_unit_moments() {
        let mut r = rng_from_seed(1);
        let n = 20_000;
        let xs: Vec<f64> = (0..n).map(|_| r.normal()).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.03, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "var {var}");
    }

    #[test]
    #[should_panic(expected = "no uniform left")]
    fn scripted_panics_when_exhausted() {
        Scripted::new().uniform();
    }
}
