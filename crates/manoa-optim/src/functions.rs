//! Benchmark functions, each a [`Problem`] on `[-100, 100]^D` with optimum value 0:
//! sphere, Rastrigin, Ackley, Rosenbrock, Bent Cigar, Schwefel, optionally shifted and
//! rotated in the CEC2017 style (`f(x) = g(M·(x − o))`).
//!
//! **Names** (for [`by_name`]): `[shifted_][rotated_]<base>` with `<base>` one of `sphere`,
//! `rastrigin`, `ackley`, `rosenbrock`, `bent_cigar`, `schwefel`; e.g. `"rastrigin"`,
//! `"shifted_rastrigin"`, `"shifted_rotated_rastrigin"`.
//!
//! - The shift `o` is drawn uniformly in the middle 80 % of each interval (`[-80, 80]`); the
//!   rotation `M` is a random orthogonal matrix, Gram–Schmidt of a matrix of normal
//!   deviates. Both come from seeds derived from the function's seed and its base name, so
//!   `shifted_rastrigin` and `shifted_rotated_rastrigin` with the same seed share `o`.
//! - Inner scalings: Rastrigin has none (opfunu's `F42017` without the official 5.12/100);
//!   Rosenbrock uses CEC2017's `z = 0.02048·M(x − o) + 1`; Schwefel uses CEC2017's
//!   `z = 10·M(x − o) + 420.968 746 227 503 6` with its out-of-range treatment. No CEC bias is
//!   added: the error of a point is its value.

use crate::error::OptimError;
use crate::problem::{Bounds, Evaluation, Problem};
use crate::random::Random;
use crate::rng::{derive_seed, rng_from_seed};
use crate::scratch::Scratch;

/// The base (unshifted, unrotated) functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Base {
    /// `Σ z²`.
    Sphere,
    /// `Σ (z² − 10 cos 2πz + 10)`.
    Rastrigin,
    /// `−20 exp(−0.2 √(Σz²/D)) − exp(Σ cos(2πz)/D) + 20 + e`.
    Ackley,
    /// `Σ 100 (z_{i+1} − z_i²)² + (z_i − 1)²`, with `z = 0.02048·y + 1`.
    Rosenbrock,
    /// `z_1² + 10⁶ Σ_{i≥2} z_i²`.
    BentCigar,
    /// CEC2017 modified Schwefel, `z = 10·y + 420.97…`.
    Schwefel,
}

impl Base {
    /// Every base with its name.
    pub const ALL: [(&'static str, Base); 6] = [
        ("sphere", Base::Sphere),
        ("rastrigin", Base::Rastrigin),
        ("ackley", Base::Ackley),
        ("rosenbrock", Base::Rosenbrock),
        ("bent_cigar", Base::BentCigar),
        ("schwefel", Base::Schwefel),
    ];

    /// The base's name.
    pub fn name(self) -> &'static str {
        Self::ALL
            .iter()
            .find(|(_, b)| *b == self)
            .map(|(n, _)| *n)
            .unwrap_or("")
    }

    /// Value at the transformed point `y = M·(x − o)` (before the base's own scaling).
    pub fn value(self, y: &[f64]) -> f64 {
        let d = y.len() as f64;
        match self {
            Base::Sphere => y.iter().map(|v| v * v).sum(),
            Base::Rastrigin => {
                // four independent accumulators (vectorizes; fixed order, deterministic)
                let mut acc = [0.0f64; 4];
                let c = y.chunks_exact(4);
                let tail: f64 = c
                    .remainder()
                    .iter()
                    .map(|&v| v * v - 10.0 * cos_tau(v) + 10.0)
                    .sum();
                for q in c {
                    for k in 0..4 {
                        acc[k] += q[k] * q[k] - 10.0 * cos_tau(q[k]) + 10.0;
                    }
                }
                (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
            }
            Base::Ackley => {
                let s2 = y.iter().map(|v| v * v).sum::<f64>() / d;
                let sc = y.iter().map(|&v| cos_tau(v)).sum::<f64>() / d;
                let f = -20.0 * (-0.2 * s2.sqrt()).exp() - sc.exp() + 20.0 + std::f64::consts::E;
                f.max(0.0)
            }
            Base::Rosenbrock => y
                .windows(2)
                .map(|w| {
                    let (a, b) = (0.02048 * w[0] + 1.0, 0.02048 * w[1] + 1.0);
                    100.0 * (b - a * a).powi(2) + (a - 1.0).powi(2)
                })
                .sum(),
            Base::BentCigar => y[0] * y[0] + 1e6 * y[1..].iter().map(|v| v * v).sum::<f64>(),
            Base::Schwefel => {
                const OPT: f64 = 420.968_746_227_503_6;
                const PEAK: f64 = 418.982_887_272_433_8;
                let g: f64 = y
                    .iter()
                    .map(|v| {
                        let z = 10.0 * v + OPT;
                        if z.abs() <= 500.0 {
                            z * z.abs().sqrt().sin()
                        } else if z > 500.0 {
                            let m = 500.0 - z % 500.0;
                            m * m.abs().sqrt().sin() - (z - 500.0).powi(2) / (10_000.0 * d)
                        } else {
                            let m = z.abs() % 500.0 - 500.0;
                            m * m.abs().sqrt().sin() - (z + 500.0).powi(2) / (10_000.0 * d)
                        }
                    })
                    .sum();
                (PEAK * d - g).max(0.0)
            }
        }
    }
}

/// A benchmark function: base, bounds `[-100, 100]^D`, optional shift and rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct TestFunction {
    name: String,
    base: Base,
    bounds: Bounds,
    shift: Option<Vec<f64>>,
    /// The rotation `M`, stored transposed with a padded stride: column `j` of `M` at
    /// `j·S..j·S + D`, `S` = [`padded`]`(D)`, rows `D..S` zero.
    rotation_t: Option<Vec<f64>>,
}

impl TestFunction {
    /// A function of dimension `dim >= 1` (Bent Cigar and Rosenbrock need `dim >= 2`), at most
    /// [`crate::limits::MAX_DIM`] ([`crate::limits::MAX_ROTATED_DIM`] when rotated).
    pub fn new(
        base: Base,
        dim: usize,
        shifted: bool,
        rotated: bool,
        seed: u64,
    ) -> Result<Self, OptimError> {
        let min_dim = if matches!(base, Base::BentCigar | Base::Rosenbrock) {
            2
        } else {
            1
        };
        if dim < min_dim {
            return Err(OptimError::InvalidParameter {
                name: "dim".into(),
                value: dim as f64,
                expected: format!("a whole number >= {min_dim} for {}", base.name()),
            });
        }
        crate::limits::check_dim(dim, rotated)?;
        let bounds = Bounds::uniform(dim, -100.0, 100.0)?;
        let shift = shifted.then(|| {
            let mut r = rng_from_seed(derive_seed(seed, &["functions", base.name(), "shift"]));
            (0..dim)
                .map(|j| bounds.low()[j] + bounds.width(j) * (0.1 + 0.8 * r.uniform()))
                .collect()
        });
        let rotation_t = rotated.then(|| {
            let mut r = rng_from_seed(derive_seed(seed, &["functions", base.name(), "rotation"]));
            let m = random_orthogonal(dim, &mut r);
            let stride = padded(dim);
            let mut mt = vec![0.0; dim * stride];
            for i in 0..dim {
                for j in 0..dim {
                    mt[j * stride + i] = m[i * dim + j];
                }
            }
            mt
        });
        let name = format!(
            "{}{}{}",
            if shifted { "shifted_" } else { "" },
            if rotated { "rotated_" } else { "" },
            base.name()
        );
        Ok(Self {
            name,
            base,
            bounds,
            shift,
            rotation_t,
        })
    }

    /// The function's name in the [`by_name`] scheme.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The global minimiser (the shift, or the origin); the value there is 0.
    pub fn optimum(&self) -> Vec<f64> {
        self.shift
            .clone()
            .unwrap_or_else(|| vec![0.0; self.bounds.dim()])
    }

    fn value(&self, x: &[f64]) -> f64 {
        if self.shift.is_none() && self.rotation_t.is_none() {
            return self.base.value(x);
        }
        let d = x.len();
        let mut y_buf = Scratch::zeroed(d);
        let y = y_buf.as_mut();
        match &self.shift {
            Some(o) => y
                .iter_mut()
                .zip(x)
                .zip(o)
                .for_each(|((y, x), o)| *y = x - o),
            None => y.copy_from_slice(x),
        }
        match &self.rotation_t {
            Some(mt) => {
                let mut r_buf = Scratch::zeroed(padded(d));
                let r = r_buf.as_mut();
                rotate(mt, y, r);
                self.base.value(&r[..d])
            }
            None => self.base.value(y),
        }
    }
}

/// The padded stride of the stored rotation: `D` rounded up to a multiple of 8, so that
/// every output block is a whole block of 8 or 16 rows (the padding rows are zero).
fn padded(d: usize) -> usize {
    d.next_multiple_of(8)
}

/// `out = M·y` (`out.len()` = the padded stride `S`) from the padded transpose `mt`. Each
/// output sums `M_ij·y_j` over `j` in order from 0 (deterministic, the same bits whatever the
/// blocking); outputs are formed 16 rows at a time — eight independent two-lane chains, enough
/// to hide the addition latency — then 8.
#[inline]
fn rotate(mt: &[f64], y: &[f64], out: &mut [f64]) {
    let i0 = rotate_block::<16>(mt, y, out, 0);
    let i0 = rotate_block::<8>(mt, y, out, i0);
    debug_assert_eq!(i0, out.len());
}

/// Outputs `i0..` in blocks of `B` while a whole block fits; returns the first row left.
#[inline(always)]
fn rotate_block<const B: usize>(mt: &[f64], y: &[f64], out: &mut [f64], mut i0: usize) -> usize {
    let stride = out.len();
    while i0 + B <= stride {
        let mut acc = [0.0f64; B];
        for (col, &yj) in mt.chunks_exact(stride).zip(y) {
            let c: &[f64; B] = col[i0..i0 + B].try_into().expect("block inside the column");
            for k in 0..B {
                acc[k] += c[k] * yj;
            }
        }
        out[i0..i0 + B].copy_from_slice(&acc);
        i0 += B;
    }
    i0
}

/// `cos(2π·v)`, vectorizable and branch-free: exact reduction `t = v − nearest integer` (so no
/// error from forming `2π·v`), the quarter-wave symmetry `cos(2πt) = −cos(2π(½ − |t|))`, then
/// the Taylor series of `cos` on `[0, π/2]` to degree 20 (truncation < 2e-17); within a few
/// ulp of `(2π·v).cos()` for moderate `|v|`, and more accurate for large `|v|`.
#[inline(always)]
fn cos_tau(v: f64) -> f64 {
    // (−1)^k (2π)^(2k) / (2k)!, k = 0..=10
    const C: [f64; 11] = [
        1.0,
        -19.739_208_802_178_717,
        64.939_394_022_668_3,
        -85.456_817_206_693_73,
        60.244_641_371_876_66,
        -26.426_256_783_374_4,
        7.903_536_371_318_469,
        -1.714_390_711_088_672,
        0.282_005_968_455_791_2,
        -0.036_382_841_142_545_67,
        0.003_779_834_200_680_039,
    ];
    // nearest integer by the 1.5·2^52 trick (`f64::round` is a libm call on baseline x86-64;
    // ties may go either way, cos(±π) is the same); |v| ≥ 2^52 is an integer already
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    let n = if v.abs() < 4.5e15 {
        (v + MAGIC) - MAGIC
    } else {
        v
    };
    let t = (v - n).abs(); // [0, ½]
    let flip = t > 0.25;
    let u = if flip { 0.5 - t } else { t }; // [0, ¼], exact
    let w = u * u;
    let mut p = C[10];
    for &c in C[..10].iter().rev() {
        p = p * w + c;
    }
    if flip { -p } else { p }
}

impl Problem for TestFunction {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        Evaluation::feasible(self.value(x))
    }
}

/// A random orthogonal `dim × dim` matrix (row-major): modified Gram–Schmidt on the rows of
/// a matrix of standard normal deviates (rows that degenerate are redrawn).
pub fn random_orthogonal(dim: usize, rng: &mut dyn Random) -> Vec<f64> {
    let mut m = vec![0.0; dim * dim];
    let mut i = 0;
    while i < dim {
        let (done, row) = m.split_at_mut(i * dim);
        let row = &mut row[..dim];
        row.iter_mut().for_each(|v| *v = rng.normal());
        for k in 0..i {
            let q = &done[k * dim..(k + 1) * dim];
            let p: f64 = row.iter().zip(q).map(|(a, b)| a * b).sum();
            row.iter_mut().zip(q).for_each(|(a, b)| *a -= p * b);
        }
        let norm = row.iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm > 1e-8 {
            row.iter_mut().for_each(|v| *v /= norm);
            i += 1;
        }
    }
    m
}

/// A benchmark function by name (see the module documentation for the scheme).
///
/// ```
/// use manoa_optim::{functions, Problem};
/// let f = functions::by_name("shifted_rotated_rastrigin", 10, 42).unwrap();
/// assert!(f.evaluate(&f.optimum()).cost.abs() < 1e-9);
/// assert!(functions::by_name("rastrigin", 10, 0).unwrap().evaluate(&[0.0; 10]).cost == 0.0);
/// assert!(functions::by_name("griewank", 10, 0).is_err());
/// ```
pub fn by_name(name: &str, dim: usize, seed: u64) -> Result<TestFunction, OptimError> {
    let (shifted, rest) = match name.strip_prefix("shifted_") {
        Some(r) => (true, r),
        None => (false, name),
    };
    let (rotated, rest) = match rest.strip_prefix("rotated_") {
        Some(r) => (true, r),
        None => (false, rest),
    };
    let base = Base::ALL
        .iter()
        .find(|(n, _)| *n == rest)
        .map(|(_, b)| *b)
        .ok_or_else(|| OptimError::UnknownFunction(name.to_string()))?;
    TestFunction::new(base, dim, shifted, rotated, seed)
}

/// Every valid function name.
pub fn names() -> Vec<String> {
    let mut out = Vec::new();
    for prefix in ["", "shifted_", "rotated_", "shifted_rotated_"] {
        for (b, _) in Base::ALL {
            out.push(format!("{prefix}{b}"));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_function_is_zero_at_its_optimum_and_positive_elsewhere() {
        for name in names() {
            let f = by_name(&name, 7, 3).unwrap();
            let o = f.optimum();
            assert!(
                f.evaluate(&o).cost.abs() < 1e-6,
                "{name}: {}",
                f.evaluate(&o).cost
            );
            let mut x = o.clone();
            x[0] += 1.0;
            assert!(f.evaluate(&x).cost > 0.0, "{name}");
            assert!(o.iter().all(|v| (-80.0..=80.0).contains(v)));
        }
    }

    #[test]
    fn cos_tau_matches_the_library_cosine() {
        let mut worst = 0.0f64;
        for k in -200_000..=200_000 {
            let v = k as f64 * 7.3e-4 + 1e-7;
            worst = worst.max((cos_tau(v) - (std::f64::consts::TAU * v).cos()).abs());
        }
        // the library's error in forming 2π·v grows with |v| (here |v| ≤ 146)
        assert!(worst < 1e-13, "{worst}");
        for v in [0.0, 0.25, 0.5, 1.0, -0.75, 1e-300, 2.5, -3.5] {
            assert!((cos_tau(v) - (std::f64::consts::TAU * v).cos()).abs() < 1e-15);
        }
        // beyond 2^52 every double is an integer
        assert_eq!(cos_tau(1e17), 1.0);
        assert_eq!(cos_tau(-1e300), 1.0);
    }

    #[test]
    fn rotation_is_orthogonal() {
        let m = random_orthogonal(5, &mut rng_from_seed(1));
        for i in 0..5 {
            for k in 0..5 {
                let dot: f64 = (0..5).map(|j| m[i * 5 + j] * m[k * 5 + j]).sum();
                let want = if i == k { 1.0 } else { 0.0 };
                assert!((dot - want).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn blocked_rotation_equals_the_sequential_sum_bit_for_bit() {
        for d in [1, 2, 7, 8, 13, 16, 30, 33, 70] {
            let m = random_orthogonal(d, &mut rng_from_seed(d as u64));
            let mut mt = vec![0.0; d * padded(d)];
            for i in 0..d {
                for j in 0..d {
                    mt[j * padded(d) + i] = m[i * d + j];
                }
            }
            let y: Vec<f64> = (0..d).map(|j| (j as f64 * 0.37).sin() * 50.0).collect();
            let mut out = vec![f64::NAN; padded(d)];
            rotate(&mt, &y, &mut out);
            for i in 0..d {
                let mut want = 0.0;
                for j in 0..d {
                    want += m[i * d + j] * y[j];
                }
                assert_eq!(out[i].to_bits(), want.to_bits(), "d = {d}, row {i}");
            }
            assert!(out[d..].iter().all(|&v| v == 0.0));
        }
    }

    #[test]
    fn large_dimensions_use_the_heap_path() {
        let f = by_name("shifted_rotated_sphere", 100, 0).unwrap();
        assert!(f.evaluate(&f.optimum()).cost < 1e-9);
    }
}
