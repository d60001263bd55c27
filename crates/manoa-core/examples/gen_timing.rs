//! Times the random-map generator: `cargo run --release -p manoa-core --example gen_timing`.
use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
use std::time::Instant;

fn main() {
    for &n in &[100usize, 1000] {
        for style in [ObstacleStyle::Cells, ObstacleStyle::Blocks { max_side: 3 }] {
            let t = Instant::now();
            let m = random_map(&RandomMapSpec::corners(n, n, 0.4, style, 1)).expect("map");
            println!(
                "{n}×{n} {style:?}: {:.3} s, coverage {:.4}",
                t.elapsed().as_secs_f64(),
                m.coverage()
            );
        }
    }
}
