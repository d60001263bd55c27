//! `GridMap::inflate` (distance transform + a narrow exact band) equals the direct definition
//! (every free centre's exact clearance against the radius) on small maps.

use manoa_core::{GridMap, rng_from_seed};
use rand::RngExt;

#[test]
fn inflate_equals_the_definition() {
    for seed in 0..40u64 {
        let mut rng = rng_from_seed(seed);
        let (w, h) = (3 + (seed as usize * 5) % 30, 2 + (seed as usize * 3) % 25);
        let cov = [0.02, 0.1, 0.3][seed as usize % 3];
        let res = [1.0, 0.05, 0.03][seed as usize % 3];
        let map = GridMap::from_fn(w, h, res, |_, _| rng.random_range(0.0..1.0) < cov).unwrap();
        for r_cells in [
            0.0,
            0.3,
            0.5,
            std::f64::consts::FRAC_1_SQRT_2,
            1.0,
            1.2,
            1.5,
            2.0,
            2.5,
            3.3,
            6.0,
        ] {
            let r = r_cells * res;
            let fast = map.inflate(r).unwrap();
            let slow = map.inflate_reference(r).unwrap();
            assert!(
                fast == slow,
                "seed {seed}, radius {r} m:\n{}\nvs\n{}",
                fast.to_ascii_rows().join("\n"),
                slow.to_ascii_rows().join("\n")
            );
        }
    }
}

#[test]
fn inflate_keeps_the_origin_and_refuses_bad_radii() {
    let mut m = GridMap::from_ascii(&["....", ".#..", "...."]).unwrap();
    m.set_origin_m([-3.0, 2.5]).unwrap();
    assert_eq!(m.inflate(0.4).unwrap().origin_m(), [-3.0, 2.5]);
    assert_eq!(m.inflate(0.0).unwrap(), m);
    assert!(m.inflate(-1.0).unwrap_err().to_string().contains("radius"));
    assert!(m.inflate(f64::NAN).is_err());
}
