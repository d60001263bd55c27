//! `segment_clear_rects` (the blocked rectangles in buckets) gives the same answers as the cell
//! scan of `segment_clear` on random maps, segments and clearances.

use manoa_core::geom::{segment_clear, segment_clear_rects};
use manoa_core::{GridMap, rng_from_seed};
use rand::RngExt;

#[test]
fn the_rectangle_test_equals_the_cell_scan() {
    let mut rng = rng_from_seed(17);
    let (mut clear, mut blocked) = (0, 0);
    for seed in 0..60u64 {
        let (w, h) = (10 + (seed as usize * 13) % 70, 8 + (seed as usize * 7) % 60);
        let cov = [0.02, 0.08, 0.15, 0.3][seed as usize % 4];
        let mut mrng = rng_from_seed(seed);
        let map = GridMap::from_fn(w, h, 1.0, |_, _| mrng.random_range(0.0..1.0) < cov).unwrap();
        for _ in 0..300 {
            let mut pt = || {
                (
                    rng.random_range(0.0..w as f64),
                    rng.random_range(0.0..h as f64),
                )
            };
            let p = pt();
            // mostly short segments (long ones across a cluttered map are rarely clear)
            let reach = [3.0, 8.0, 20.0, 80.0][rng.random_range(0..4usize)];
            let q = (
                (p.0 + rng.random_range(-reach..reach)).clamp(0.0, w as f64),
                (p.1 + rng.random_range(-reach..reach)).clamp(0.0, h as f64),
            );
            let d = rng.random_range(0.05..2.0);
            let a = segment_clear(&map, p, q, d);
            assert_eq!(
                a,
                segment_clear_rects(&map, p, q, d),
                "seed {seed}: {p:?} → {q:?} at {d}"
            );
            if a { clear += 1 } else { blocked += 1 }
        }
    }
    assert!(
        clear > 1000 && blocked > 1000,
        "{clear} clear, {blocked} blocked"
    );
}
