//! Typed errors of manoa-core. Bad input is an `Err`; search outcomes (no path, collision)
//! are values, never errors. Numbers in messages are written by [`fmt_num`]: at most 6
//! significant digits, so no float noise (`0.12999999999999942`) or 309-digit `1e308`.

/// Every error manoa-core reports. Each variant's message names the file, line, key or value
/// at fault, and each maps to its own Python exception in the bindings.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Error {
    /// A map or scenario file could not be read or parsed (`file:line: message`).
    #[error("{path}{}: {message}", line.map(|l| format!(":{l}")).unwrap_or_default())]
    Parse {
        /// The file (or a description of the input) at fault.
        path: String,
        /// 1-based line number, when known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// An input/output failure (missing file, permission, …).
    #[error("{path}: {message}")]
    Io {
        /// The file at fault.
        path: String,
        /// The operating system's message.
        message: String,
    },
    /// A parameter or option out of range (`name = value: reason`).
    #[error("{name} = {value}: {reason}")]
    InvalidParameter {
        /// The option or key.
        name: String,
        /// The offending value, as given.
        value: String,
        /// Why it is rejected.
        reason: String,
    },
    /// A start, goal or other point that cannot be used (outside the map, inside an obstacle, …).
    #[error("{name} ({}, {}): {reason}", fmt_num(*x), fmt_num(*y))]
    InvalidPoint {
        /// Which point (`start`, `goal`, …).
        name: String,
        /// x in metres.
        x: f64,
        /// y in metres.
        y: f64,
        /// Why it is rejected.
        reason: String,
    },
}

/// `Result` with manoa-core's [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// A parse error at `path:line`.
    pub fn parse(path: impl Into<String>, line: Option<usize>, message: impl Into<String>) -> Self {
        Error::Parse {
            path: path.into(),
            line,
            message: message.into(),
        }
    }

    /// An invalid parameter `name = value` with a reason. A value that reads as a float (it has a
    /// `.`, an exponent, or more digits than any integer type) is written by [`fmt_num`].
    pub fn param(name: impl Into<String>, value: impl ToString, reason: impl Into<String>) -> Self {
        Error::InvalidParameter {
            name: name.into(),
            value: tidy_value(value.to_string()),
            reason: reason.into(),
        }
    }
}

/// `v` for a message: at most 6 significant digits, trailing zeros dropped, plain notation from
/// 1e-5 up to 1e6 and scientific beyond (`1e308`, `2.5e-7`); `inf`, `-inf`, `NaN` as such.
///
/// ```
/// use manoa_core::error::fmt_num;
/// assert_eq!(fmt_num(0.12999999999999942), "0.13");
/// assert_eq!(fmt_num(19.200000000000003), "19.2");
/// assert_eq!(fmt_num(1e308), "1e308");
/// assert_eq!(fmt_num(-2.5e-7), "-2.5e-7");
/// assert_eq!(fmt_num(123456.7), "123457");
/// assert_eq!(fmt_num(20.0), "20");
/// ```
pub fn fmt_num(v: f64) -> String {
    if !v.is_finite() {
        return if v.is_nan() {
            "NaN".into()
        } else if v > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    if v == 0.0 {
        return "0".into();
    }
    // `{:.5e}` rounds to 6 significant digits and gives the exponent after rounding.
    let sci = format!("{v:.5e}");
    let (mantissa, exp) = sci.split_once('e').expect("`{:e}` has an exponent");
    let exp: i32 = exp.parse().expect("`{:e}` has an integer exponent");
    if (-5..6).contains(&exp) {
        let decimals = (5 - exp).max(0) as usize;
        trim_zeros(format!("{v:.decimals$}"))
    } else {
        format!("{}e{exp}", trim_zeros(mantissa.to_string()))
    }
}

fn trim_zeros(s: String) -> String {
    if !s.contains('.') {
        return s;
    }
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

/// A parameter's value as text: floats (with a `.`, an exponent, or more than 20 digits, longer
/// than any integer type) through [`fmt_num`]; anything else as given.
fn tidy_value(s: String) -> String {
    let digits = s.trim_start_matches('-');
    let floaty = s.contains('.')
        || s.contains('e')
        || (digits.len() > 20 && digits.bytes().all(|b| b.is_ascii_digit()));
    match s.parse::<f64>() {
        Ok(v) if floaty || !v.is_finite() => fmt_num(v),
        _ => s,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_have_at_most_six_significant_digits() {
        for (v, want) in [
            (0.12999999999999942, "0.13"),
            (19.200000000000003, "19.2"),
            (1e308, "1e308"),
            (f64::MAX, "1.79769e308"),
            (-1e-300, "-1e-300"),
            (0.00012345678, "0.000123457"),
            (999999.7, "1e6"),
            (999999.4, "999999"),
            (0.1, "0.1"),
            (-3.0, "-3"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(fmt_num(v), want, "{v:e}");
        }
    }

    #[test]
    fn parameter_values_lose_float_noise_but_not_integers_or_words() {
        let msg = |v: &dyn ToString| Error::param("k", v.to_string(), "r").to_string();
        assert_eq!(msg(&0.12999999999999942), "k = 0.13: r");
        assert_eq!(msg(&1e308), "k = 1e308: r");
        assert_eq!(msg(&u64::MAX), "k = 18446744073709551615: r");
        assert_eq!(msg(&20000usize), "k = 20000: r");
        assert_eq!(msg(&"\"abc\""), "k = \"abc\": r");
        assert_eq!(msg(&"eleven"), "k = eleven: r");
        let p = Error::InvalidPoint {
            name: "start".into(),
            x: 0.1 + 0.2,
            y: 1e308,
            reason: "r".into(),
        };
        assert_eq!(p.to_string(), "start (0.3, 1e308): r");
    }
}
