//! Fuzzing of the ASCII map reader (see `fuzz_common`; docs/fuzzing.md): no input panics, each
//! returns a map or a typed error within the bound.

mod fuzz_common;

use fuzz_common::{corpus, inputs};
use manoa_core::grid::io::ascii::parse_text;
use manoa_core::{Error, rng_from_seed};
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &[".", "#", "@", "O", "T", "W", "G", "S", "..........", "\n\n"];

/// Rows of map characters, mostly of equal length, with blank lines and carriage returns.
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let w = rng.random_range(0..20);
    let mut s = String::new();
    for _ in 0..rng.random_range(0..20) {
        let n = if rng.random_range(0..8) == 0 {
            rng.random_range(0..20)
        } else {
            w
        };
        for _ in 0..n {
            s.push(['.', '#', '@', 'O', 'T', 'W', 'G', 'S', ' ', 'x'][rng.random_range(0..10)]);
        }
        s.push_str(["\n", "\r\n", "\n\n"][rng.random_range(0..3)]);
    }
    s.into_bytes()
}

#[test]
fn ascii_never_panics() {
    fuzz_common::run("ascii", inputs(corpus("ascii"), TOKENS, grammar), |input| {
        let text = String::from_utf8_lossy(input);
        match parse_text(&text, "fuzz.txt") {
            Ok(m) => {
                prop_assert!(m.width() >= 1 && m.height() >= 1);
                Ok(true)
            }
            Err(Error::Parse { path, .. }) => {
                prop_assert_eq!(path, "fuzz.txt");
                Ok(false)
            }
            Err(e) => Err(TestCaseError::fail(format!("untyped error {e:?}"))),
        }
    });
}
