//! Fuzzing of the trace reader and the independent verifier (see `fuzz_common` and
//! docs/fuzzing.md): `Trace::parse` then `verify` return `Ok` or a typed error within the
//! bound, and never panic.

mod fuzz_common;

use fuzz_common::{corpus, inputs, number};
use manoa_core::rng_from_seed;
use manoa_core::sim::trace::Trace;
use manoa_core::sim::verify::verify;
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &[
    "\"map\"",
    "\"rows\"",
    "\"width\"",
    "\"height\"",
    "\"resolution\"",
    "\"robot_radius_m\"",
    "\"obstacle_radius_m\"",
    "\"robots\"",
    "\"obstacles\"",
    "\"active\"",
    "\"holding\"",
    "\"goals\"",
    "\"goal_tolerance_m\"",
    "[0.5, 0.5, 0, 0, 0]",
    "[true, false]",
    "null",
    "\".@..\"",
    "[]",
    "{}",
];

/// A header with a random map and radii, then steps with random robot and obstacle counts.
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let (w, h) = (rng.random_range(0..6), rng.random_range(0..6));
    let rows: Vec<String> = (0..h)
        .map(|_| {
            (0..w)
                .map(|_| {
                    if rng.random_range(0..3) == 0 {
                        '@'
                    } else {
                        '.'
                    }
                })
                .collect()
        })
        .map(|r: String| format!("\"{r}\""))
        .collect();
    let mut lines = vec![format!(
        r#"{{"map": {{"width": {}, "height": {}, "resolution": {}, "rows": [{}]}}, "robot_radius_m": {}, "obstacle_radius_m": [{}], "dt_s": 0.1, "goals": [[1, 1]], "goal_tolerance_m": {}}}"#,
        if rng.random_range(0..4) == 0 {
            number(&mut rng)
        } else {
            w.to_string()
        },
        h,
        number(&mut rng),
        rows.join(","),
        number(&mut rng),
        number(&mut rng),
        number(&mut rng)
    )];
    for k in 0..rng.random_range(0..5) {
        let robots: Vec<String> = (0..rng.random_range(0..4))
            .map(|_| format!("[{}, {}, 0, 0, 0]", number(&mut rng), number(&mut rng)))
            .collect();
        let obstacles: Vec<String> = (0..rng.random_range(0..3))
            .map(|_| format!("[{}, {}]", number(&mut rng), number(&mut rng)))
            .collect();
        lines.push(format!(
            r#"{{"t": {k}, "robots": [{}], "obstacles": [{}], "active": [true, false]}}"#,
            robots.join(","),
            obstacles.join(",")
        ));
    }
    lines.join("\n").into_bytes()
}

#[test]
fn trace_never_panics() {
    fuzz_common::run("trace", inputs(corpus("trace"), TOKENS, grammar), |input| {
        let text = String::from_utf8_lossy(input);
        match Trace::parse(&text).and_then(|t| verify(&t).map(|v| (t, v))) {
            Ok((t, v)) => {
                prop_assert_eq!(v.steps, t.steps.len());
                for rv in v.robots {
                    prop_assert!(rv.path_length_m >= 0.0 || rv.path_length_m.is_nan());
                }
                Ok(true)
            }
            Err(_) => Ok(false),
        }
    });
}
