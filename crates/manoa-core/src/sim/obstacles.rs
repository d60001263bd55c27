//! Moving obstacles in the simulation (the paper's "dynamic obstacles"): spawning discs at
//! constant speed along a random heading, and what a robot senses of them. Their motion —
//! reflecting off the map border and static obstacles, not avoiding robots — is the
//! primitive [`MovingObstacle`] in [`crate::local::motion`].

pub use crate::local::motion::MovingObstacle;

use crate::grid::GridMap;
use crate::local::context::{ObstacleView, dist};
use crate::{Error, Result, Rng};
use rand::RngExt;

/// How to spawn obstacles.
#[derive(Debug, Clone, PartialEq)]
pub struct SpawnSpec {
    /// Number of obstacles.
    pub count: usize,
    /// Disc radius, m.
    pub radius_m: f64,
    /// Speed range `[lo, hi]`, m/s (uniform; `lo = hi` for one speed).
    pub speed_mps: [f64; 2],
    /// Minimum distance of a spawned centre from every keep-away point (robot starts and
    /// goals), m.
    pub min_spawn_distance_m: f64,
}

/// Spawns `spec.count` obstacles uniformly in free space (the disc clear of blocked squares
/// and the border), at least `min_spawn_distance_m` from every point of `keep_away`, with
/// uniform random headings and speeds. Deterministic for a given `rng` state.
///
/// Errors (`obstacles.count`) if the free space cannot hold them: more than a quarter of the
/// free area covered by discs, or no free position found in `1000 + 200·count` draws.
///
/// ```
/// use manoa_core::{GridMap, rng_from_seed};
/// use manoa_core::sim::obstacles::{spawn_obstacles, SpawnSpec};
/// let map = GridMap::new(20, 20, 1.0).unwrap();
/// let spec = SpawnSpec { count: 5, radius_m: 0.3, speed_mps: [0.2, 0.4], min_spawn_distance_m: 2.0 };
/// let a = spawn_obstacles(&map, &spec, &[[1.0, 1.0]], &mut rng_from_seed(3)).unwrap();
/// let b = spawn_obstacles(&map, &spec, &[[1.0, 1.0]], &mut rng_from_seed(3)).unwrap();
/// assert_eq!(a, b);
/// assert!(spawn_obstacles(&map, &SpawnSpec { count: 10_000, ..spec }, &[], &mut rng_from_seed(3)).is_err());
/// ```
pub fn spawn_obstacles(
    map: &GridMap,
    spec: &SpawnSpec,
    keep_away: &[[f64; 2]],
    rng: &mut Rng,
) -> Result<Vec<MovingObstacle>> {
    let r = spec.radius_m;
    let (w, h) = map.size_m();
    let free_area =
        (map.width() * map.height() - map.blocked_count()) as f64 * map.resolution_m().powi(2);
    let need = spec.count as f64 * std::f64::consts::PI * r * r;
    if need > 0.25 * free_area {
        return Err(Error::param(
            "obstacles.count",
            spec.count,
            format!(
                "{} discs of radius {r} m cover {need:.1} m², more than a quarter of the free area ({free_area:.1} m²)",
                spec.count
            ),
        ));
    }
    let mut out = Vec::with_capacity(spec.count);
    let max_draws = 1000 + 200 * spec.count;
    let mut draws = 0;
    while out.len() < spec.count {
        draws += 1;
        if draws > max_draws || w <= 2.0 * r || h <= 2.0 * r {
            return Err(Error::param(
                "obstacles.count",
                spec.count,
                format!(
                    "only {} obstacles of radius {r} m fit in free space at {} m from the robots' starts and goals",
                    out.len(),
                    spec.min_spawn_distance_m
                ),
            ));
        }
        let x = rng.random_range(r..w - r);
        let y = rng.random_range(r..h - r);
        let heading = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let speed = if spec.speed_mps[1] > spec.speed_mps[0] {
            rng.random_range(spec.speed_mps[0]..spec.speed_mps[1])
        } else {
            spec.speed_mps[0]
        };
        if !MovingObstacle::fits(map, x, y, r)
            || keep_away
                .iter()
                .any(|p| dist(*p, [x, y]) < spec.min_spawn_distance_m)
        {
            continue;
        }
        out.push(MovingObstacle {
            x_m: x,
            y_m: y,
            vx_mps: speed * heading.cos(),
            vy_mps: speed * heading.sin(),
            radius_m: r,
        });
    }
    Ok(out)
}

/// The obstacles a robot at `from` senses: those whose disc comes within `range_m` of it
/// (centre distance − radius ≤ range), positions and velocities exact.
pub fn sense(
    obstacles: &[MovingObstacle],
    from: [f64; 2],
    range_m: f64,
    out: &mut Vec<ObstacleView>,
) {
    for o in obstacles {
        if dist(from, [o.x_m, o.y_m]) - o.radius_m <= range_m {
            out.push(o.view());
        }
    }
}
