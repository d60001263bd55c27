//! `floor`, `ceil` and the integrality test without a libm call. The portable x86-64 target has
//! no rounding instruction (SSE4.1's `roundsd`), so `f64::floor` and friends are calls into libm;
//! in the exact segment tests and the visibility search they were a tenth of `optimal`'s time.
//! Exact for every `f64` (the fast path covers `|x| < 2⁵²`, where truncation through `i64` is
//! exact; larger values are integral, and NaN and ±∞ take the library path).

/// 2⁵²: every `f64` of at least this magnitude is an integer.
const EXACT: f64 = 4_503_599_627_370_496.0;

/// `x.floor()`.
///
/// ```
/// use manoa_core::geom::round::floor;
/// for x in [-2.5, -2.0, -0.5, -0.0, 0.0, 0.3, 7.0, 1e300, f64::INFINITY] {
///     assert_eq!(floor(x), x.floor());
/// }
/// assert!(floor(f64::NAN).is_nan());
/// ```
#[inline(always)]
pub fn floor(x: f64) -> f64 {
    if x.abs() < EXACT {
        let t = x as i64 as f64;
        if t > x { t - 1.0 } else { t }
    } else {
        x.floor()
    }
}

/// `x.ceil()`.
///
/// ```
/// use manoa_core::geom::round::ceil;
/// for x in [-2.5, -2.0, -0.5, 0.0, 0.3, 7.0, 1e300] {
///     assert_eq!(ceil(x), x.ceil());
/// }
/// ```
#[inline(always)]
pub fn ceil(x: f64) -> f64 {
    if x.abs() < EXACT {
        let t = x as i64 as f64;
        if t < x { t + 1.0 } else { t }
    } else {
        x.ceil()
    }
}

/// Whether `x` is a (finite) integer: `x == x.round()` for finite `x`.
///
/// ```
/// use manoa_core::geom::round::is_integral;
/// assert!(is_integral(3.0) && is_integral(-0.0) && !is_integral(2.5) && !is_integral(f64::NAN));
/// ```
#[inline(always)]
pub fn is_integral(x: f64) -> bool {
    x.is_finite() && floor(x) == x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equal_to_the_library_on_edge_cases_and_a_sweep() {
        let mut xs = vec![
            EXACT - 0.5,
            EXACT,
            -EXACT + 0.5,
            -EXACT,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            f64::MAX,
            -f64::MAX,
            0.49999999999999994,
            -0.49999999999999994,
        ];
        for k in -4000..4000 {
            xs.push(k as f64 * 0.125 + 1e-12 * (k % 7) as f64);
            xs.push(k as f64 * 0.25);
        }
        for x in xs {
            assert_eq!(floor(x), x.floor(), "{x}");
            assert_eq!(ceil(x), x.ceil(), "{x}");
            assert_eq!(is_integral(x), x == x.round(), "{x}");
        }
    }
}
