//! Fuzzing of the Moving AI `.scen` reader (see `fuzz_common`; docs/fuzzing.md): no input
//! panics, each returns rows or a typed error within the bound.

mod fuzz_common;

use fuzz_common::{corpus, inputs, number};
use manoa_core::grid::io::movingai::parse_scen;
use manoa_core::{Error, rng_from_seed};
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &["version", "version 1", "a.map", "\t", "1.41421356"];

/// `version 1` and rows of nine fields, each a random number (or a map name).
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let mut s = String::from("version 1\n");
    for _ in 0..rng.random_range(0..6) {
        let n = if rng.random_range(0..4) == 0 {
            rng.random_range(0..12)
        } else {
            9
        };
        let fields: Vec<String> = (0..n)
            .map(|k| {
                if k == 1 {
                    "m.map".to_string()
                } else {
                    number(&mut rng)
                }
            })
            .collect();
        s.push_str(&fields.join(if rng.random_range(0..3) == 0 {
            " "
        } else {
            "\t"
        }));
        s.push('\n');
    }
    s.into_bytes()
}

#[test]
fn movingai_scen_never_panics() {
    fuzz_common::run(
        "movingai_scen",
        inputs(corpus("movingai_scen"), TOKENS, grammar),
        |input| {
            let text = String::from_utf8_lossy(input);
            match parse_scen(&text, "fuzz.scen") {
                Ok(rows) => {
                    for r in &rows {
                        prop_assert!(r.start_x < r.width && r.goal_y < r.height);
                        prop_assert!(r.optimal_length.is_finite());
                    }
                    Ok(!rows.is_empty())
                }
                Err(Error::Parse { path, .. }) => {
                    prop_assert_eq!(path, "fuzz.scen");
                    Ok(false)
                }
                Err(e) => Err(TestCaseError::fail(format!("untyped error {e:?}"))),
            }
        },
    );
}
