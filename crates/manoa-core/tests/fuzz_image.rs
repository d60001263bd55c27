//! Fuzzing of the image reader, PGM (`P2`/`P5`) and PNG (see `fuzz_common` and
//! docs/fuzzing.md): `image::read` and the map built from the image return `Ok` or a typed
//! error within the bound, and never panic.

mod fuzz_common;

use fuzz_common::{corpus, inputs, number};
use manoa_core::grid::io::image::read;
use manoa_core::grid::io::ros::{RosMapMeta, image_to_map};
use manoa_core::{Error, rng_from_seed};
use proptest::prelude::*;
use rand::RngExt;

const TOKENS: &[&str] = &[
    "P5",
    "P2",
    "\u{89}PNG",
    "IHDR",
    "IDAT",
    "IEND",
    "PLTE",
    "tRNS",
    "# c\n",
];

/// A PGM header with random sizes and maxval, then random data (binary or text); or a PNG
/// built from random header fields around a valid zlib stream.
fn grammar(seed: u64) -> Vec<u8> {
    let mut rng = rng_from_seed(seed);
    if rng.random_range(0..2) == 0 {
        let p5 = rng.random_range(0..2) == 0;
        let mut out = format!(
            "{}\n{} {}\n{}\n",
            if p5 { "P5" } else { "P2" },
            number(&mut rng),
            number(&mut rng),
            number(&mut rng)
        )
        .into_bytes();
        for _ in 0..rng.random_range(0..64) {
            if p5 {
                out.push(rng.random_range(0..=255u8));
            } else {
                out.extend_from_slice(format!("{} ", number(&mut rng)).as_bytes());
            }
        }
        out
    } else {
        png(&mut rng)
    }
}

fn crc32(bytes: &[u8]) -> u32 {
    let mut c = 0xffff_ffffu32;
    for &b in bytes {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xedb8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

fn chunk(out: &mut Vec<u8>, kind: &[u8], data: &[u8]) {
    out.extend_from_slice(&(data.len() as u32).to_be_bytes());
    let mut body = kind.to_vec();
    body.extend_from_slice(data);
    out.extend_from_slice(&body);
    out.extend_from_slice(&crc32(&body).to_be_bytes());
}

/// A PNG with random (often invalid) size, colour type, depth and interlace, and a stored
/// (uncompressed) zlib stream of random scanlines.
fn png(rng: &mut manoa_core::Rng) -> Vec<u8> {
    let w: u32 = [1, 2, 3, 7, 16, 0, 40_000, u32::MAX][rng.random_range(0..8)];
    let h: u32 = [1, 2, 5, 0, 70_000][rng.random_range(0..5)];
    let color: u8 = [0, 2, 3, 4, 6, 1][rng.random_range(0..6)];
    let depth: u8 = [1, 2, 4, 8, 16, 3][rng.random_range(0..6)];
    let mut out = b"\x89PNG\r\n\x1a\n".to_vec();
    let mut ihdr = Vec::new();
    ihdr.extend_from_slice(&w.to_be_bytes());
    ihdr.extend_from_slice(&h.to_be_bytes());
    ihdr.extend_from_slice(&[depth, color, 0, 0, rng.random_range(0..2)]);
    chunk(&mut out, b"IHDR", &ihdr);
    if color == 3 {
        chunk(&mut out, b"PLTE", &[0, 0, 0, 255, 255, 255]);
    }
    let raw: Vec<u8> = (0..rng.random_range(0..200))
        .map(|_| rng.random_range(0..=255u8))
        .collect();
    // zlib header, one stored block, Adler-32
    let mut z = vec![0x78, 0x01, 0x01];
    z.extend_from_slice(&(raw.len() as u16).to_le_bytes());
    z.extend_from_slice(&(!(raw.len() as u16)).to_le_bytes());
    z.extend_from_slice(&raw);
    let (mut a, mut b) = (1u32, 0u32);
    for &x in &raw {
        a = (a + x as u32) % 65521;
        b = (b + a) % 65521;
    }
    z.extend_from_slice(&((b << 16) | a).to_be_bytes());
    chunk(&mut out, b"IDAT", &z);
    chunk(&mut out, b"IEND", &[]);
    out
}

#[test]
fn image_never_panics() {
    fuzz_common::run("image", inputs(corpus("image"), TOKENS, grammar), |input| {
        let r = read(input, "fuzz.img").and_then(|img| {
            assert_eq!(img.pixels.len(), img.width * img.height);
            image_to_map(&img, &RosMapMeta::default())
        });
        match r {
            Ok(m) => {
                prop_assert!(m.width() >= 1 && m.height() >= 1);
                Ok(true)
            }
            Err(Error::Parse { path, .. }) => {
                prop_assert_eq!(path, "fuzz.img");
                Ok(false)
            }
            Err(e) => Err(TestCaseError::fail(format!("untyped error {e:?}"))),
        }
    });
}
