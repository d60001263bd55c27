//! Fuzzing of the scenario reader (the JSON the Python layer makes from a scenario YAML; see
//! `fuzz_common` and docs/fuzzing.md): `Scenario::from_json` and, for a small generated map,
//! `generated_map` and `validate_on_map` return `Ok` or a typed error within the bound, and
//! never panic. (Generated maps above 10⁵ cells are only parsed here: building one near the
//! limits takes seconds, bounded by `limits::MAX_GENERATOR_PROPOSALS`; tests/test_limits.py
//! times those.)

mod fuzz_common;

use fuzz_common::{corpus, inputs, mostly};
use manoa_core::sim::scenario::{MapSpec, Scenario};
use manoa_core::{Error, rng_from_seed};
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &[
    "\"map\"",
    "\"robots\"",
    "\"obstacles\"",
    "\"planner\"",
    "\"sim\"",
    "\"width\"",
    "\"height\"",
    "\"coverage\"",
    "\"seed\"",
    "\"resolution_m\"",
    "\"count\"",
    "\"radius_m\"",
    "\"speed_mps\"",
    "\"start\"",
    "\"goal\"",
    "\"guide\"",
    "\"dt_s\"",
    "\"max_time_s\"",
    "\"global_planner\"",
    "\"coordination\"",
    "\"name\"",
    "\"idwa\"",
    "\"dwa\"",
    "\"astar\"",
    "\"weights\"",
    "\"window\"",
    "null",
    "true",
    "false",
    "[]",
    "{}",
    "[1, 2, 3]",
];

/// A scenario with every number drawn at random (small, or at and beyond the limits).
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let (w, h) = (rng.random_range(3..30), rng.random_range(3..30));
    let mut robots = Vec::new();
    for _ in 0..rng.random_range(1..4) {
        let v = [
            mostly(&mut rng, 1.5),
            mostly(&mut rng, 1.5),
            mostly(&mut rng, w as f64 - 1.5),
            mostly(&mut rng, h as f64 - 1.5),
            mostly(&mut rng, 0.3),
        ];
        robots.push(format!(
            r#"{{"start": [{}, {}, 0], "goal": [{}, {}], "radius_m": {}}}"#,
            v[0], v[1], v[2], v[3], v[4]
        ));
    }
    let map = if rng.random_range(0..4) != 0 {
        format!(
            r#"{{"width": {}, "height": {}, "coverage": 0.{}, "seed": 1, "resolution_m": {}}}"#,
            mostly(&mut rng, w),
            mostly(&mut rng, h),
            rng.random_range(0..5),
            mostly(&mut rng, 1.0)
        )
    } else {
        "\"a.map\"".to_string()
    };
    format!(
        r#"{{"map": {map}, "robots": [{}], "obstacles": {{"count": {}, "radius_m": {}, "speed_mps": [{}, {}], "seed": 3}},
        "planner": {{"name": "{}"}}, "sim": {{"dt_s": {}, "max_time_s": {}}}}}"#,
        robots.join(", "),
        mostly(&mut rng, 2),
        mostly(&mut rng, 0.3),
        mostly(&mut rng, 0.2),
        mostly(&mut rng, 0.4),
        ["dwa", "idwa", "x"][rng.random_range(0..3)],
        mostly(&mut rng, 0.1),
        mostly(&mut rng, 60)
    )
    .into_bytes()
}

#[test]
fn scenario_never_panics() {
    fuzz_common::run(
        "scenario",
        inputs(corpus("scenario"), TOKENS, grammar),
        |input| {
            let text = String::from_utf8_lossy(input);
            let r = (|| {
                let s = Scenario::from_json(&text)?;
                if let MapSpec::Generated(g) = &s.map
                    && g.width.saturating_mul(g.height) <= 100_000
                {
                    let m = s.generated_map()?.expect("a generated map");
                    s.validate_on_map(&m)?;
                }
                Ok::<_, Error>(())
            })();
            match r {
                Ok(()) => Ok(true),
                // every error is typed; all but serde's parse messages render as one line
                Err(e) => {
                    prop_assert!(
                        !e.to_string().contains('\n') || matches!(e, Error::Parse { .. }),
                        "{}",
                        e
                    );
                    Ok(false)
                }
            }
        },
    );
}
