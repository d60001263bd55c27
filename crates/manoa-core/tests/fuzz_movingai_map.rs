//! Fuzzing of the Moving AI `.map` reader (see `fuzz_common` for the scheme; docs/fuzzing.md
//! for the long runs): no input panics, each returns a map or a typed error within the bound.

mod fuzz_common;

use fuzz_common::{corpus, inputs, mostly};
use manoa_core::grid::io::movingai::parse_map;
use manoa_core::{Error, rng_from_seed};
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &[
    "type", "octile", "height", "width", "map", "@", ".", "T", "W", "G",
];

/// A header in any order with random sizes, then random rows of map characters.
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let (w, h) = (rng.random_range(1..12), rng.random_range(1..12));
    let mut s = String::new();
    let mut keys = vec!["type octile".to_string()];
    keys.push(format!("height {}", mostly(&mut rng, h)));
    keys.push(format!("width {}", mostly(&mut rng, w)));
    for _ in 0..rng.random_range(0..3) {
        let k = rng.random_range(0..keys.len());
        keys.swap(0, k);
    }
    for k in keys {
        s.push_str(&k);
        s.push('\n');
    }
    s.push_str("map\n");
    let rows = if rng.random_range(0..4) == 0 {
        rng.random_range(0..12)
    } else {
        h
    };
    for _ in 0..rows {
        let n = if rng.random_range(0..8) == 0 {
            rng.random_range(0..12)
        } else {
            w
        };
        for _ in 0..n {
            s.push(['.', '@', 'T', 'G', 'S', 'W', 'O', '.', '.', 'x'][rng.random_range(0..10)]);
        }
        s.push('\n');
    }
    s.into_bytes()
}

#[test]
fn movingai_map_never_panics() {
    fuzz_common::run(
        "movingai_map",
        inputs(corpus("movingai_map"), TOKENS, grammar),
        |input| {
            let text = String::from_utf8_lossy(input);
            match parse_map(&text, "fuzz.map") {
                Ok(m) => {
                    prop_assert!(m.width() >= 1 && m.height() >= 1);
                    Ok(true)
                }
                Err(Error::Parse { path, .. }) => {
                    prop_assert_eq!(path, "fuzz.map");
                    Ok(false)
                }
                Err(e) => Err(TestCaseError::fail(format!("untyped error {e:?}"))),
            }
        },
    );
}
