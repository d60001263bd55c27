//! Shared parts of the `fuzz_<target>` harnesses: the seed corpus, a seeded structure-aware
//! mutator, the number of cases and the time bound.
//!
//! Each harness is a proptest property over three kinds of input: a corpus file mutated by a
//! seeded chain of byte- and token-level edits (flips, deletions, duplications, splices with
//! another corpus file, and the target's own "interesting" tokens: huge and negative numbers,
//! `NaN`, `1e-300`, key names), an input built from the target's grammar with random values,
//! and plain random bytes. The property: the reader returns `Ok` or a typed `Err` — no panic —
//! within [`TIME_BOUND`].
//!
//! `MANOA_FUZZ_CASES` sets the number of cases (default 256, a few seconds per target).
#![allow(dead_code)]

use manoa_core::rng_from_seed;
use proptest::prelude::*;
use proptest::test_runner::Config;
use rand::RngExt;
use std::path::PathBuf;
use std::time::{Duration, Instant};

/// The longest one input may take (parse, and whatever the harness builds from it): a hang
/// detector with room for a loaded machine (the slowest case seen in 10⁶ took 2 s, a 10⁵-cell
/// generated map while a release build ran beside it).
pub const TIME_BOUND: Duration = Duration::from_secs(5);

/// The number of cases: `MANOA_FUZZ_CASES`, default 256.
pub fn cases() -> u32 {
    std::env::var("MANOA_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256)
}

/// The proptest configuration of a harness: [`cases`] cases, no persistence of failures in
/// the source tree, few shrink steps (inputs are already small).
pub fn config() -> Config {
    Config {
        cases: cases(),
        failure_persistence: None,
        max_shrink_iters: 256,
        ..Config::default()
    }
}

/// The seed corpus of `target`: every file in `fuzz-corpus/<target>/`, sorted by name.
pub fn corpus(target: &str) -> Vec<Vec<u8>> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz-corpus")
        .join(target);
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    paths.sort();
    let files: Vec<Vec<u8>> = paths.iter().map(|p| std::fs::read(p).unwrap()).collect();
    assert!(!files.is_empty(), "empty corpus {}", dir.display());
    files
}

/// Tokens every text format gets spliced in: numbers at and beyond every limit, signs,
/// non-numbers, separators.
pub const COMMON_TOKENS: &[&str] = &[
    "0",
    "1",
    "-1",
    "2",
    "255",
    "256",
    "65535",
    "65536",
    "4096",
    "32768",
    "32769",
    "100000",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "99999999999999999999999",
    "1e-300",
    "1e300",
    "1e308",
    "-0",
    "0.0",
    "NaN",
    "nan",
    "inf",
    "-inf",
    "1e-5",
    "0.5",
    " ",
    "\t",
    "\n",
    "\r\n",
    "",
    "#",
    ":",
    ",",
    "[",
    "]",
    "{",
    "}",
    "\"",
    "'",
    "\u{0}",
    "\u{feff}",
    "é",
    "\u{2028}",
];

/// A seeded mutation of `base`: 1–8 edits, each a byte flip, a deletion, a duplication, a
/// random byte run, a splice with another corpus file, or a token from `tokens` (or
/// [`COMMON_TOKENS`]) put in place of a run or between bytes.
pub fn mutate(base: &[u8], others: &[Vec<u8>], tokens: &[&str], seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let mut v = base.to_vec();
    // Mostly one to three edits (inputs stay near-valid and reach deep), sometimes up to eight.
    let edits = if rng.random_range(0..4) == 0 {
        rng.random_range(1..=8)
    } else {
        rng.random_range(1..=3)
    };
    for _ in 0..edits {
        let len = v.len();
        let at = if len == 0 {
            0
        } else {
            rng.random_range(0..=len)
        };
        let run = if len > at {
            rng.random_range(0..=(len - at).min(16))
        } else {
            0
        };
        match rng.random_range(0..9) {
            0 if len > 0 => {
                let k = rng.random_range(0..len);
                v[k] ^= 1 << rng.random_range(0..8);
            }
            1 => {
                v.drain(at..at + run);
            }
            2 => {
                let dup: Vec<u8> = v[at..at + run].to_vec();
                let times = rng.random_range(1..=4);
                for _ in 0..times {
                    v.splice(at..at, dup.iter().copied());
                }
            }
            3 => {
                let n = rng.random_range(1..=8);
                let bytes: Vec<u8> = (0..n).map(|_| rng.random_range(0..=255u8)).collect();
                v.splice(at..at, bytes);
            }
            4 if !others.is_empty() => {
                let o = &others[rng.random_range(0..others.len())];
                let from = rng.random_range(0..=o.len());
                let to = rng.random_range(from..=o.len());
                v.splice(at..at + run, o[from..to].iter().copied());
            }
            5 | 6 => {
                let t = if tokens.is_empty() || rng.random_range(0..2) == 0 {
                    COMMON_TOKENS[rng.random_range(0..COMMON_TOKENS.len())]
                } else {
                    tokens[rng.random_range(0..tokens.len())]
                };
                v.splice(at..at + run, t.bytes());
            }
            7 => {
                // Replace a number in place (the most productive edit for headers and sizes).
                if let Some(k) = (at..len).find(|&k| v[k].is_ascii_digit()) {
                    let end = (k..len).find(|&e| !v[e].is_ascii_digit()).unwrap_or(len);
                    let t = COMMON_TOKENS[rng.random_range(0..17)];
                    v.splice(k..end, t.bytes());
                }
            }
            _ => {
                v.truncate(at);
            }
        }
    }
    v
}

/// The inputs of a harness: a mutated corpus file (half the cases), an input from `grammar`
/// (a quarter), random bytes (a quarter).
pub fn inputs(
    files: Vec<Vec<u8>>,
    tokens: &'static [&'static str],
    grammar: impl Fn(u64) -> Vec<u8> + Clone + 'static,
) -> impl Strategy<Value = Vec<u8>> {
    let files = std::sync::Arc::new(files);
    let f2 = files.clone();
    prop_oneof![
        2 => (any::<prop::sample::Index>(), any::<u64>())
            .prop_map(move |(i, s)| mutate(&files[i.index(files.len())], &files, tokens, s)),
        1 => any::<u64>().prop_map(grammar),
        1 => prop::collection::vec(any::<u8>(), 0..256).prop_map(move |mut b| {
            // Random bytes, sometimes behind a corpus file's first bytes (its magic / header).
            if b.first().is_some_and(|&x| x < 128) {
                let f = &f2[b[0] as usize % f2.len()];
                let keep = (b.len() / 4).min(f.len());
                b.splice(0..0, f[..keep].iter().copied());
            }
            b
        }),
    ]
}

/// Runs `f` on `input` and checks it ended within [`TIME_BOUND`]; a panic inside `f` fails the
/// case (proptest reports it with the input).
pub fn bounded<T>(input: &[u8], f: impl FnOnce() -> T) -> T {
    let t0 = Instant::now();
    let out = f();
    let dt = t0.elapsed();
    assert!(
        dt <= TIME_BOUND,
        "took {dt:?} (> {TIME_BOUND:?}) on {:?}",
        String::from_utf8_lossy(&input[..input.len().min(300)])
    );
    out
}

/// `valid` three times in four, else a [`number`] (often out of range).
pub fn mostly(rng: &mut manoa_core::Rng, valid: impl std::fmt::Display) -> String {
    if rng.random_range(0..4) == 0 {
        number(rng)
    } else {
        valid.to_string()
    }
}

/// A random decimal number for a grammar: small most of the time, sometimes at or beyond a
/// limit.
pub fn number(rng: &mut manoa_core::Rng) -> String {
    match rng.random_range(0..6) {
        0 => COMMON_TOKENS[rng.random_range(0..28)].to_string(),
        1 => format!("{}", rng.random_range(0..100_000u64)),
        2 => format!("{:e}", rng.random_range(-1e6..1e6f64)),
        _ => format!("{}", rng.random_range(0..12u32)),
    }
}

/// Runs a harness: [`cases`] inputs from `strategy` through `case`, which returns whether the
/// reader accepted the input (`Ok(true)`) or refused it with a typed error (`Ok(false)`), or
/// fails the property. Prints one line of counts and times to stderr (`--nocapture` shows it;
/// docs/fuzzing.md records the long runs).
pub fn run(
    target: &str,
    strategy: impl Strategy<Value = Vec<u8>>,
    case: impl Fn(&[u8]) -> Result<bool, TestCaseError>,
) {
    use std::cell::Cell;
    let mut runner = proptest::test_runner::TestRunner::new(config());
    let (accepted, total, slowest) = (Cell::new(0u64), Cell::new(0u64), Cell::new(Duration::ZERO));
    let t0 = Instant::now();
    let result = runner.run(&strategy, |input| {
        let t = Instant::now();
        let ok = bounded(&input, || case(&input))?;
        slowest.set(slowest.get().max(t.elapsed()));
        total.set(total.get() + 1);
        accepted.set(accepted.get() + u64::from(ok));
        Ok(())
    });
    eprintln!(
        "fuzz {target}: {} cases ({} accepted, {} refused with a typed error) in {:.1} s, slowest {:.2} ms",
        total.get(),
        accepted.get(),
        total.get() - accepted.get(),
        t0.elapsed().as_secs_f64(),
        slowest.get().as_secs_f64() * 1e3
    );
    if let Err(e) = result {
        panic!("fuzz {target}: {e}");
    }
}
