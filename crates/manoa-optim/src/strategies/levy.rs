//! Lévy-flight steps by Mantegna's algorithm (used by NOA's `RL`, γ, λ, τ5 and by HHO's
//! rapid dives).
//!
//! `step = u / |v|^(1/β)`, `u ~ N(0, σu²)`, `v ~ N(0, 1)`,
//! `σu = [Γ(1+β)·sin(πβ/2) / (Γ((1+β)/2)·β·2^((β−1)/2))]^(1/β)`.

use crate::random::Random;

/// Mantegna's Lévy-step generator with exponent β and an output scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Levy {
    beta: f64,
    sigma_u: f64,
    scale: f64,
}

impl Levy {
    /// A generator for `0 < beta <= 2` whose steps are multiplied by `scale` (NOA: β = 1.5,
    /// scale 0.05; HHO: β = 1.5, scale 1 as in `HHO.m`, 0.01 in the HHO paper).
    ///
    /// ```
    /// let l = manoa_optim::strategies::levy::Levy::new(1.5, 1.0);
    /// assert!((l.sigma_u() - 0.696_574_5).abs() < 1e-6);
    /// ```
    pub fn new(beta: f64, scale: f64) -> Self {
        let num = gamma(1.0 + beta) * (std::f64::consts::PI * beta / 2.0).sin();
        let den = gamma((1.0 + beta) / 2.0) * beta * 2f64.powf((beta - 1.0) / 2.0);
        Self {
            beta,
            sigma_u: (num / den).powf(1.0 / beta),
            scale,
        }
    }

    /// σu of Mantegna's algorithm.
    pub fn sigma_u(&self) -> f64 {
        self.sigma_u
    }

    /// One scaled step; draws two normals (u first, then v).
    #[inline]
    pub fn step<R: Random + ?Sized>(&self, rng: &mut R) -> f64 {
        let (u, v) = rng.normal_pair();
        let u = u * self.sigma_u;
        let denom = if self.beta == 1.5 {
            cbrt(v * v) // |v|^(2/3), faster than powf
        } else {
            v.abs().powf(1.0 / self.beta)
        };
        self.scale * u / denom
    }

    /// Fills `out` with scaled steps.
    pub fn fill(&self, out: &mut [f64], rng: &mut dyn Random) {
        match rng.as_rng() {
            Some(r) => out.iter_mut().for_each(|o| *o = self.step(r)),
            None => out.iter_mut().for_each(|o| *o = self.step(rng)),
        }
    }

    /// `z[j] = y[j] + S_j·step_j` with `S_j ~ U(0, 1)` (HHO's Eqs. 8 and 13); per coordinate
    /// it draws the uniform first, then the step's two normals.
    pub fn add_weighted(&self, y: &[f64], z: &mut [f64], rng: &mut dyn Random) {
        fn run<R: Random + ?Sized>(l: &Levy, y: &[f64], z: &mut [f64], rng: &mut R) {
            for (z, y) in z.iter_mut().zip(y) {
                let s = rng.uniform();
                *z = y + s * l.step(rng);
            }
        }
        match rng.as_rng() {
            Some(r) => run(self, y, z, r),
            None => run(self, y, z, rng),
        }
    }
}

/// Cube root (FreeBSD/musl `cbrt`: a bit-level first guess, a polynomial to 23 bits, one
/// Newton step; error < 0.667 ulp). `f64::cbrt` resolves to a correctly rounded but several
/// times slower implementation here, and the Lévy step needs one per coordinate.
///
/// ```
/// use manoa_optim::strategies::levy::cbrt;
/// assert_eq!(cbrt(27.0), 3.0);
/// assert_eq!(cbrt(-8.0), -2.0);
/// assert_eq!(cbrt(0.0), 0.0);
/// ```
#[inline]
pub fn cbrt(x: f64) -> f64 {
    const B1: u32 = 715_094_163; // (1023 − 1023/3 − 0.033 062 356 51)·2^20
    const B2: u32 = 696_219_795; // (1023 − 1023/3 − 54/3 − 0.033 062 356 51)·2^20
    const P0: f64 = 1.875_951_824_271_77;
    const P1: f64 = -1.884_979_795_433_771_7;
    const P2: f64 = 1.621_429_720_105_354_5;
    const P3: f64 = -0.758_397_934_778_766;
    const P4: f64 = 0.145_996_192_886_612_45;
    let mut ui = x.to_bits();
    let mut hx = ((ui >> 32) as u32) & 0x7fff_ffff;
    if hx >= 0x7ff0_0000 {
        return x + x; // NaN, ±inf
    }
    if hx < 0x0010_0000 {
        // zero or subnormal
        ui = (x * f64::from_bits(0x4350_0000_0000_0000)).to_bits(); // x·2^54
        hx = ((ui >> 32) as u32) & 0x7fff_ffff;
        if hx == 0 {
            return x;
        }
        hx = hx / 3 + B2;
    } else {
        hx = hx / 3 + B1;
    }
    ui &= 1 << 63;
    ui |= u64::from(hx) << 32;
    let mut t = f64::from_bits(ui);
    // |t/cbrt(x)| − 1 < 1/32 here; the polynomial brings it below 2^−23
    let r = (t * t) * (t / x);
    t *= (P0 + r * (P1 + r * P2)) + ((r * r) * r) * (P3 + r * P4);
    // round t away from zero to 23 bits, then one Newton step to 53 bits
    t = f64::from_bits((t.to_bits().wrapping_add(0x8000_0000)) & 0xffff_ffff_c000_0000);
    let s = t * t;
    let r = x / s;
    let w = t + t;
    let r = (r - t) / (w + r);
    t + t * r
}

/// Γ(x) for `x > 0` by the Lanczos approximation (g = 7, 9 terms; relative error ~1e-15).
pub fn gamma(x: f64) -> f64 {
    const G: f64 = 7.0;
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        return std::f64::consts::PI / ((std::f64::consts::PI * x).sin() * gamma(1.0 - x));
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + G + 0.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    (2.0 * std::f64::consts::PI).sqrt() * t.powf(x + 0.5) * (-t).exp() * a
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::random::Scripted;

    #[test]
    fn gamma_matches_known_values() {
        assert!((gamma(5.0) - 24.0).abs() < 1e-12);
        assert!((gamma(0.5) - std::f64::consts::PI.sqrt()).abs() < 1e-12);
        assert!((gamma(2.5) - 1.329_340_388_179_137).abs() < 1e-12);
    }

    #[test]
    fn cbrt_is_within_one_ulp() {
        let mut x = 1e-310;
        while x < 1e300 {
            let (c, want) = (cbrt(x), x.cbrt());
            assert!((c - want).abs() <= want * 2.3e-16, "{x}: {c} vs {want}");
            assert_eq!(cbrt(-x), -c);
            x *= 1.37;
        }
        assert!(cbrt(f64::NAN).is_nan());
        assert_eq!(cbrt(f64::INFINITY), f64::INFINITY);
    }

    #[test]
    fn step_is_mantegna() {
        let l = Levy::new(1.5, 0.05);
        let mut s = Scripted::new().normals(&[1.0, -0.5]);
        let expected = 0.05 * l.sigma_u() / 0.5f64.powf(1.0 / 1.5);
        assert!((l.step(&mut s) - expected).abs() < 1e-15);
    }
}
