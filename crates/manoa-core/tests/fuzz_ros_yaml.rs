//! Fuzzing of the ROS `map_server` YAML reader (see `fuzz_common` and docs/fuzzing.md):
//! `ros::load`, with the image it names read from the image corpus, returns a map or a typed
//! error within the bound, and never panics.

mod fuzz_common;

use fuzz_common::{corpus, inputs, number};
use manoa_core::grid::io::ros::load;
use manoa_core::{Error, rng_from_seed};
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &[
    "image",
    "resolution",
    "origin",
    "negate",
    "occupied_thresh",
    "free_thresh",
    "mode",
    "trinary",
    "scale",
    "raw",
    "small-p5.pgm",
    "grey.png",
    ": ",
    " # ",
    "[1, 2, 3]",
    "[",
];

/// Every key in random order with random values (numbers at and beyond the limits).
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    let mut lines = vec![
        format!(
            "image: {}",
            ["small-p5.pgm", "grey.png", "rgb.png", "\"\"", "x"][rng.random_range(0..5)]
        ),
        format!("resolution: {}", number(&mut rng)),
        format!(
            "origin: [{}, {}, {}]",
            number(&mut rng),
            number(&mut rng),
            number(&mut rng)
        ),
        format!("negate: {}", number(&mut rng)),
        format!("occupied_thresh: 0.{}", rng.random_range(0..100)),
        format!("free_thresh: {}", number(&mut rng)),
    ];
    for _ in 0..rng.random_range(0..4) {
        let (a, b) = (
            rng.random_range(0..lines.len()),
            rng.random_range(0..lines.len()),
        );
        lines.swap(a, b);
    }
    lines.truncate(rng.random_range(1..=lines.len()));
    lines.join("\n").into_bytes()
}

#[test]
fn ros_yaml_never_panics() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz-corpus/image");
    fuzz_common::run(
        "ros_yaml",
        inputs(corpus("ros_yaml"), TOKENS, grammar),
        |input| {
            let text = String::from_utf8_lossy(input);
            let r = load(&text, "fuzz.yaml", |name| {
                // The image corpus by file name; any other name is a missing file.
                let missing = || Error::Io {
                    path: name.to_string(),
                    message: "no such file".into(),
                };
                if name.contains('/') || name.contains("..") {
                    return Err(missing());
                }
                std::fs::read(dir.join(name))
                    .map(|b| (b, name.to_string()))
                    .map_err(|_| missing())
            });
            match r {
                Ok(m) => {
                    prop_assert!(m.width() >= 1 && m.height() >= 1);
                    Ok(true)
                }
                Err(Error::Parse { .. } | Error::Io { .. }) => Ok(false),
                Err(e) => Err(TestCaseError::fail(format!("untyped error {e:?}"))),
            }
        },
    );
}
