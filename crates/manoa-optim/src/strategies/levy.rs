//! Lévy-flight steps by Mantegna's algorithm (used by NOA's `RL`, γ, λ, τ5 and by HHO's
//! rapid dives).
//!
//! `step = u / |v|^(1/β)`, `u ~ N(0, σu²)`, `v ~ N(0, 1)`,
//! `σu = [Γ(1+β)·sin(πβ/2) / (Γ((1+β)/2)·β·2^((β−1)/2))]^(1/β)`.

use rand::RngExt;

use crate::random::Random;

/// Steps transformed per batch in the bulk paths.
const BATCH: usize = 32;

/// Mantegna's `u / |v|^(2/3)` (β = 1.5, before the `σu` and scale factors) from the two
/// uniforms `a, b ∈ [0, 1)` that [`Random::normal_pair`] turns into `(u, v)` for [`crate::Rng`]:
/// `u1 = 1 − a`, `r = √(−2 ln u1)`, `(u, v) = r·(cos 2πb, sin 2πb)`. Straight-line code
/// (`ln_unit`, `sincos_turns`, `rcbrt`, no library call), within a few ulp of the
/// library-function form; infinite or NaN where `v²` is zero or subnormal (the caller
/// recomputes those).
#[inline(always)]
fn mantegna_15(a: f64, b: f64) -> f64 {
    let r = (-2.0 * ln_unit(1.0 - a)).sqrt();
    let (s, c) = sincos_turns(b);
    let v = r * s;
    let w = v * v;
    let y = rcbrt(w);
    if w >= f64::MIN_POSITIVE {
        r * c * y
    } else {
        f64::NAN
    }
}

/// `ln x` for a normal positive finite `x` (musl's `log`: `x = 2^k·(1 + f)`, `1 + f` in
/// `[√½, √2)`, `ln(1 + f)` from `s = f/(2 + f)` and a degree-14 polynomial; error < 1 ulp),
/// without its branches for zero, subnormal, negative and non-finite inputs.
#[inline(always)]
#[allow(clippy::excessive_precision)] // musl's constants, digit for digit
pub fn ln_unit(x: f64) -> f64 {
    const LN2_HI: f64 = 6.931_471_803_691_238_164_90e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;
    const LG1: f64 = 6.666_666_666_666_735_13e-1;
    const LG2: f64 = 3.999_999_999_940_941_908e-1;
    const LG3: f64 = 2.857_142_874_366_239_149e-1;
    const LG4: f64 = 2.222_219_843_214_978_396e-1;
    const LG5: f64 = 1.818_357_216_161_805_012e-1;
    const LG6: f64 = 1.531_383_769_920_937_332e-1;
    const LG7: f64 = 1.479_819_860_511_658_591e-1;
    // Shift so that the mantissa range [√½, √2) maps onto one exponent.
    let ix = x.to_bits().wrapping_add((0x3ff0_0000 - 0x3fe6_a09e) << 32);
    let k = (ix >> 52) as i64 - 0x3ff;
    let m = f64::from_bits((ix & 0x000f_ffff_ffff_ffff) + (0x3fe6_a09e << 32));
    let f = m - 1.0;
    let hfsq = 0.5 * f * f;
    let s = f / (2.0 + f);
    let z = s * s;
    let w = z * z;
    let t1 = w * (LG2 + w * (LG4 + w * LG6));
    let t2 = z * (LG1 + w * (LG3 + w * (LG5 + w * LG7)));
    let dk = k as f64;
    s * (hfsq + (t2 + t1)) + dk * LN2_LO - hfsq + f + dk * LN2_HI
}

/// `(sin 2πt, cos 2πt)` for `t ∈ [0, 1)` a multiple of 2^−53 (a uniform deviate): the
/// quadrant is taken off exactly in turns, then musl's kernels on `[−π/4, π/4]`.
#[inline(always)]
#[allow(clippy::excessive_precision)] // musl's constants, digit for digit
pub fn sincos_turns(t: f64) -> (f64, f64) {
    const S1: f64 = -1.666_666_666_666_663_243_48e-1;
    const S2: f64 = 8.333_333_333_322_489_461_24e-3;
    const S3: f64 = -1.984_126_982_985_794_931_34e-4;
    const S4: f64 = 2.755_731_370_707_006_767_89e-6;
    const S5: f64 = -2.505_076_025_340_686_341_95e-8;
    const S6: f64 = 1.589_690_995_211_550_102_21e-10;
    const C1: f64 = 4.166_666_666_666_660_190_37e-2;
    const C2: f64 = -1.388_888_888_887_410_957_49e-3;
    const C3: f64 = 2.480_158_728_947_672_941_78e-5;
    const C4: f64 = -2.755_731_435_139_066_330_35e-7;
    const C5: f64 = 2.087_572_321_298_174_827_90e-9;
    const C6: f64 = -1.135_964_755_778_819_482_65e-11;
    let q = (t * 4.0 + 0.5) as u64; // nearest quarter turn, 0..=4
    let x = (t - q as f64 * 0.25) * std::f64::consts::TAU; // exact difference, |x| ≤ π/4
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let sn = x + z * x * (S1 + z * r);
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_hz = 1.0 - hz;
    let cs = one_hz + (((1.0 - one_hz) - hz) + z * r);
    let (s, c) = if q & 1 == 0 { (sn, cs) } else { (cs, -sn) };
    if q & 2 == 0 { (s, c) } else { (-s, -c) }
}

/// `x^(−1/3)` for a normal positive finite `x`: a bit-level first guess (relative error
/// < 3.5 %), then four division-free Newton steps (relative error < 3e−16).
#[inline(always)]
pub fn rcbrt(x: f64) -> f64 {
    let mut y = f64::from_bits(0x553e_f0ff_289d_d794u64.wrapping_sub(x.to_bits() / 3));
    for _ in 0..4 {
        let e = 1.0 - x * (y * y * y);
        y += y * e * (1.0 / 3.0);
    }
    y
}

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
            Some(r) if self.beta == 1.5 => {
                // The same two uniforms per step as `normal_pair`, drawn in bulk, then the
                // transform in a loop free of calls (see `mantegna_15`).
                let mut buf = [0.0f64; 2 * BATCH];
                for chunk in out.chunks_mut(BATCH) {
                    let raw = &mut buf[..2 * chunk.len()];
                    raw.iter_mut().for_each(|v| *v = r.random::<f64>());
                    let k = self.scale * self.sigma_u;
                    for (o, ab) in chunk.iter_mut().zip(raw.chunks_exact(2)) {
                        *o = k * mantegna_15(ab[0], ab[1]);
                    }
                    self.fix_degenerate(chunk, raw, 2, 0);
                }
            }
            Some(r) => out.iter_mut().for_each(|o| *o = self.step(r)),
            None => out.iter_mut().for_each(|o| *o = self.step(rng)),
        }
    }

    /// Recomputes, the slow way, the steps of `out` whose `v²` is zero or subnormal (where
    /// `mantegna_15`'s inverse cube root does not hold); `raw` holds `stride` uniforms per
    /// step, the normals' two at `first`, `first + 1`.
    #[cold]
    fn fix_degenerate_slow(&self, out: &mut [f64], raw: &[f64], stride: usize, first: usize) {
        for (o, w) in out.iter_mut().zip(raw.chunks_exact(stride)) {
            let (u1, u2) = (1.0 - w[first], w[first + 1]);
            let r = (-2.0 * u1.ln()).sqrt();
            let (sn, cs) = (std::f64::consts::TAU * u2).sin_cos();
            let v = r * sn;
            if v * v < f64::MIN_POSITIVE {
                *o = self.scale * (r * cs * self.sigma_u) / cbrt(v * v);
            }
        }
    }

    #[inline]
    fn fix_degenerate(&self, out: &mut [f64], raw: &[f64], stride: usize, first: usize) {
        if out.iter().any(|o| !o.is_finite()) {
            self.fix_degenerate_slow(out, raw, stride, first);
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
            Some(r) if self.beta == 1.5 => {
                let mut buf = [0.0f64; 3 * BATCH];
                let k = self.scale * self.sigma_u;
                for (yc, zc) in y.chunks(BATCH).zip(z.chunks_mut(BATCH)) {
                    let raw = &mut buf[..3 * yc.len()];
                    raw.iter_mut().for_each(|v| *v = r.random::<f64>()); // S, then u1, u2
                    for (zj, w) in zc.iter_mut().zip(raw.chunks_exact(3)) {
                        *zj = k * mantegna_15(w[1], w[2]);
                    }
                    self.fix_degenerate(zc, raw, 3, 1);
                    for ((zj, yj), w) in zc.iter_mut().zip(yc).zip(raw.chunks_exact(3)) {
                        *zj = yj + w[0] * *zj;
                    }
                }
            }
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
    fn fast_kernels_match_std() {
        let mut worst = [0.0f64; 4];
        let mut x = f64::MIN_POSITIVE;
        while x < 1e300 {
            let (l, want) = (ln_unit(x), x.ln());
            assert!(
                (l - want).abs() <= want.abs() * 2.3e-16,
                "ln {x}: {l} vs {want}"
            );
            let (r, want) = (rcbrt(x), 1.0 / x.cbrt());
            worst[0] = worst[0].max(((r - want) / want).abs());
            x *= 1.0137;
        }
        for k in 0..200_000u64 {
            // uniforms near 0, near 1 and spread over [0, 1)
            for a in [
                k as f64 * 2f64.powi(-53),
                1.0 - (k + 1) as f64 * 2f64.powi(-53),
                (k * 0x9E37_79B9 % (1 << 53)) as f64 * 2f64.powi(-53),
            ] {
                let (l, want) = (ln_unit(1.0 - a), (1.0 - a).ln());
                worst[1] = worst[1].max((l - want).abs() / want.abs().max(f64::MIN_POSITIVE));
                let (s, c) = sincos_turns(a);
                let (ws, wc) = (std::f64::consts::TAU * a).sin_cos();
                worst[2] = worst[2].max((s - ws).abs());
                worst[3] = worst[3].max((c - wc).abs());
            }
        }
        assert!(worst[0] < 3e-16, "rcbrt {worst:?}");
        assert!(worst[1] < 2.3e-16, "ln {worst:?}");
        // absolute: std rounds 2πt before reducing, so near zeros of sin/cos it is the
        // std value that is off by ~ulp(2π); both agree to a few ulp of 1.
        assert!(worst[2] < 1e-15 && worst[3] < 1e-15, "sincos {worst:?}");
    }

    /// Mantegna's step from the raw uniforms with std functions (the angle reduced in turns
    /// first, as `sincos_turns` does: the plain `sin(2πb)` is off by ~ulp(2π) absolute,
    /// which the step's `|v|^(−2/3)` magnifies near the zeros of the sine).
    fn reference_step(l: &Levy, a: f64, b: f64) -> f64 {
        let r = (-2.0 * (1.0 - a).ln()).sqrt();
        let q = (b * 4.0).round();
        let (s, c) = ((b - q * 0.25) * std::f64::consts::TAU).sin_cos();
        let (s, c) = match q as u64 & 3 {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        };
        l.scale * (r * c * l.sigma_u) / cbrt((r * s) * (r * s))
    }

    #[test]
    fn bulk_steps_match_the_scalar_form() {
        use crate::rng::rng_from_seed;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * b.abs().max(1.0);
        for scale in [1.0, 0.05] {
            let l = Levy::new(1.5, scale);
            let y: Vec<f64> = (0..77).map(|j| j as f64 - 30.0).collect();
            let mut z = vec![0.0; 77];
            let (mut r1, mut r2) = (rng_from_seed(3), rng_from_seed(3));
            for _ in 0..300 {
                l.add_weighted(&y, &mut z, &mut r1);
                for (z, y) in z.iter().zip(&y) {
                    let (s, a, b) = (r2.random::<f64>(), r2.random::<f64>(), r2.random());
                    let want = y + s * reference_step(&l, a, b);
                    assert!(close(*z, want), "{z} vs {want}");
                }
                l.fill(&mut z, &mut r1);
                for z in &z {
                    let want = reference_step(&l, r2.random(), r2.random());
                    assert!(close(*z, want), "{z} vs {want}");
                }
            }
            // the streams stayed in step
            assert_eq!(Random::uniform(&mut r1), Random::uniform(&mut r2));
        }
        // the degenerate v = 0 (a = 0: r = 0) falls back to the library form: 0/0
        assert!(mantegna_15(0.0, 0.3).is_nan());
    }

    #[test]
    fn step_is_mantegna() {
        let l = Levy::new(1.5, 0.05);
        let mut s = Scripted::new().normals(&[1.0, -0.5]);
        let expected = 0.05 * l.sigma_u() / 0.5f64.powf(1.0 / 1.5);
        assert!((l.step(&mut s) - expected).abs() < 1e-15);
    }
}
