//! Size limits on everything a user can ask manoa-core to build or read: map cells and sides,
//! resolution, file sizes, robots, moving obstacles, simulation steps, the local planners' work
//! and the random-map generator's. Every parser and constructor checks its input
//! against these before it allocates or loops, and refuses anything larger with an
//! [`Error::InvalidParameter`] naming the key and the limit — so no input hangs, aborts or
//! exhausts memory.
//!
//! Each limit is derived from memory or time on a laptop-class machine (a few GB of memory,
//! one core), and sits far above anything the benchmarks, the paper's experiments or a real
//! SLAM map need (Nav2's warehouse map is 1.7 M cells).

use crate::error::{Error, Result};

/// Working memory of planning on a map, bytes per cell: the occupancy (1 B, plus its bit-packed
/// copy), the distance field (two `f64`: 16 B, built for clearances, `inflate` and the local
/// planners), the distance transform's row buffer while it is built (8 B) and a planner's
/// per-cell arrays (costs, parents, open/closed stamps: 16–24 B; the metaheuristics' cell graph,
/// loop-erasure index and join A* about the same). 48 B rounds that sum up. Not counted: the
/// clearance spaces a clearance adds, and the map's transpose a mostly vertical `theta` or
/// `optimal` query builds ([`crate::GridMap::transposed`]; `docs/limits.md`).
pub const PLANNING_BYTES_PER_CELL: u64 = 48;

/// Default largest number of cells in a map (`width × height`): 2²⁴ ≈ 16.8 M cells (4096 × 4096),
/// so planning takes at most 2²⁴ × [`PLANNING_BYTES_PER_CELL`] = 0.75 GiB, ten times Nav2's
/// warehouse map (1.7 M cells). The environment variable `MANOA_MAX_CELLS` changes it
/// ([`max_cells`]).
pub const MAX_CELLS: usize = 1 << 24;

/// The most `MANOA_MAX_CELLS` may allow: 2³⁰ cells (48 GiB to plan on; [`MAX_SIDE_CELLS`]²),
/// which keeps every cell index within `u32` arithmetic.
pub const MAX_CELLS_CEILING: usize = 1 << 30;

/// The environment variable that changes [`MAX_CELLS`].
pub const MAX_CELLS_ENV: &str = "MANOA_MAX_CELLS";

/// The cell limit a value of `MANOA_MAX_CELLS` gives: [`MAX_CELLS`] when unset (`None`) or
/// empty, else a whole number in `[1, MAX_CELLS_CEILING]` (`_` separators allowed).
///
/// ```
/// use manoa_core::limits::{max_cells_from, MAX_CELLS};
/// assert_eq!(max_cells_from(None).unwrap(), MAX_CELLS);
/// assert_eq!(max_cells_from(Some("50_000_000")).unwrap(), 50_000_000);
/// let e = max_cells_from(Some("lots")).unwrap_err().to_string();
/// assert!(e.starts_with("MANOA_MAX_CELLS = lots: "), "{e}");
/// assert!(max_cells_from(Some("0")).is_err());
/// ```
pub fn max_cells_from(value: Option<&str>) -> Result<usize> {
    let Some(v) = value.map(str::trim).filter(|v| !v.is_empty()) else {
        return Ok(MAX_CELLS);
    };
    match v.replace('_', "").parse::<usize>() {
        Ok(n) if (1..=MAX_CELLS_CEILING).contains(&n) => Ok(n),
        _ => Err(Error::param(
            MAX_CELLS_ENV,
            v,
            format!(
                "the environment variable must be a whole number of cells in [1, {MAX_CELLS_CEILING}]"
            ),
        )),
    }
}

/// The cell limit in force: [`MAX_CELLS`], or the value of the environment variable
/// `MANOA_MAX_CELLS` (read on every call; see [`max_cells_from`]).
pub fn max_cells() -> Result<usize> {
    max_cells_from(std::env::var(MAX_CELLS_ENV).ok().as_deref())
}

/// Largest map or `.scen` file manoa reads: [`MAX_FILE_BYTES`], or 16 bytes per cell of the
/// cell limit in force when `MANOA_MAX_CELLS` raises it.
pub fn max_file_bytes() -> u64 {
    let cells = max_cells().unwrap_or(MAX_CELLS) as u64;
    MAX_FILE_BYTES.max(cells * 16)
}

/// `bytes` for a message, in B, KiB, MiB or GiB (the largest unit it reaches half of), at most
/// 3 significant digits: `17.9 GiB`, `0.75 GiB`, `192 B`.
fn mem_text(bytes: f64) -> String {
    let units = [("GiB", 30), ("MiB", 20), ("KiB", 10)];
    let (unit, v) = units
        .iter()
        .find(|&&(_, s)| bytes >= 0.5 * (1u64 << s) as f64)
        .map_or(("B", bytes), |&(u, s)| (u, bytes / (1u64 << s) as f64));
    let v: f64 = format!("{v:.2e}").parse().unwrap_or(v);
    format!("{} {unit}", crate::error::fmt_num(v))
}

/// A cell count for a message: `400 M` (`≥ 10⁶`), else the number.
fn count_text(n: u128) -> String {
    if n >= 1_000_000 {
        let m = n as f64 / 1e6;
        format!(
            "{} M",
            crate::error::fmt_num(format!("{m:.2e}").parse().unwrap_or(m))
        )
    } else {
        n.to_string()
    }
}

/// Largest side of a map in cells: 2¹⁵ = 32768 (a long thin map within [`MAX_CELLS`]; keeps
/// every cell index and `side²` well inside `usize`/`u32` arithmetic).
pub const MAX_SIDE_CELLS: usize = 1 << 15;

/// Largest map or `.scen` file manoa reads: 256 MiB. The largest map of [`MAX_CELLS`] cells
/// takes at most about 134 MB in any format it reads (a PNG of 16-bit RGBA pixels stored
/// uncompressed; Moving AI and ASCII text about 17 MB, a `P2` PGM about 100 MB), so a larger
/// file cannot be a map manoa builds, and is refused before it is read into memory.
pub const MAX_FILE_BYTES: u64 = 256 << 20;

/// Smallest resolution, metres per cell: 10⁻⁴ m (0.1 mm).
///
/// Robot radii, clearances and sensing ranges are given in metres and become cell counts by
/// dividing by the resolution; loops over the cells under a disc grow as `(r / resolution)²`.
/// At 0.1 mm a 0.5 m disc spans 10⁴ cells across, so such loops, clamped to the map's
/// [`MAX_CELLS`], stay bounded; below it (e.g. `1e-300`) `metres / resolution` overflows the
/// precision of a cell index and a loop stepping one cell at a time no longer advances.
pub const MIN_RESOLUTION_M: f64 = 1e-4;

/// Largest resolution, metres per cell: 10⁴ m (10 km cells). Above it a map's extent in metres
/// (up to [`MAX_SIDE_CELLS`] × 10 km = 3.3 × 10⁸ m) and the squared distances computed from it
/// lose the precision the geometry's exact tests need.
pub const MAX_RESOLUTION_M: f64 = 1e4;

/// Most robots in one scenario: 256. Every step compares each robot with every other one
/// (collisions, coordination: `O(robots²)`) and runs one local planner per robot.
pub const MAX_ROBOTS: usize = 256;

/// Most moving obstacles in one scenario: 10⁴. Every step moves each of them against the map
/// and every robot senses all of them (`O(robots × obstacles)`: 2.6 M disc tests per step at
/// the limits), and spawning tries up to `1000 + 200 × count` placements.
pub const MAX_OBSTACLES: usize = 10_000;

/// Most steps in one simulation: `max_time_s / dt_s` ≤ 10⁵ (10⁴ s of simulated time at the
/// usual `dt_s` of 0.1 s, 33 times the default `max_time_s` of 300 s). One robot-step (a local
/// planner window of a few hundred sampled velocities, each predicted over the horizon against
/// the map and the sensed obstacles) costs about 0.3 ms, so one robot runs to the limit in about
/// 30 s.
pub const MAX_STEPS: f64 = 1e5;

/// Most robot-steps in one simulation: robots × `max_time_s / dt_s` ≤ 10⁶ (about 5 minutes at
/// 0.3 ms per robot-step; [`MAX_ROBOTS`] robots at the default 3000 steps fit). Its trace
/// holds up to 10⁶ poses (about 100 MB of JSON lines).
pub const MAX_ROBOT_STEPS: f64 = 1e6;

/// Most poses one local-planner step may predict for one robot: 10⁶ (sampled velocities ×
/// (rollout steps + 1), bounded from the window's resolutions and the robot's accelerations).
/// The defaults give at most about 17 000 (a window of about 13 × 43 velocities, each rolled
/// out over 30 steps) and take about 0.3 ms, about 20 ns a pose; at the limit a step takes about
/// 20 ms. (A `v_resolution_mps` of `1e-12` asked for 10¹¹ rollouts per step.)
pub const MAX_WINDOW_POSES: f64 = 1e6;

/// Most poses the local planners may predict in one simulation: 2 × 10¹⁰ (robots × steps ×
/// poses per step, about 7 minutes at 20 ns a pose; [`MAX_ROBOT_STEPS`] at the default window
/// fit).
pub const MAX_SIMULATION_POSES: f64 = 2e10;

/// Checks the local planner's work: the poses one step predicts (an upper bound: every
/// resolution step across the widest window the robot's accelerations and limits allow, plus
/// the end points, each rolled out over `predict_time_s` and checked `extension_s` further
/// against the obstacles) against [`MAX_WINDOW_POSES`] for every robot, and their sum over `steps`
/// steps against [`MAX_SIMULATION_POSES`]. `window` must be valid (finite, > 0).
///
/// ```
/// use manoa_core::limits::check_window_work;
/// use manoa_core::local::{RobotLimits, WindowParams};
/// let w = WindowParams::default();
/// assert!(check_window_work(&w, 2.0, [RobotLimits::default()], 3000.0).is_ok());
/// let fine = WindowParams { v_resolution_mps: 1e-12, ..w };
/// let e = check_window_work(&fine, 0.0, [RobotLimits::default()], 3000.0).unwrap_err();
/// assert!(e.to_string().starts_with("planner.window = "), "{e}");
/// let e = check_window_work(&w, 1e9, [RobotLimits::default()], 3000.0).unwrap_err();
/// assert!(e.to_string().starts_with("planner.gate.extension_s = "), "{e}");
/// ```
pub fn check_window_work(
    window: &crate::local::WindowParams,
    extension_s: f64,
    robots: impl IntoIterator<Item = crate::local::RobotLimits>,
    steps: f64,
) -> Result<()> {
    check_window_work_named(
        window,
        extension_s,
        "planner.gate.extension_s",
        robots,
        steps,
    )
}

/// [`check_window_work`] with the key that gave `extension_s` (named when the extension makes
/// most of the work), e.g. `planner.critics.clearance.extension_s`.
pub fn check_window_work_named(
    window: &crate::local::WindowParams,
    extension_s: f64,
    extension_key: &str,
    robots: impl IntoIterator<Item = crate::local::RobotLimits>,
    steps: f64,
) -> Result<()> {
    let dt = window.dt_s;
    let extension = (extension_s / dt).round().max(0.0);
    let rollout = (window.predict_time_s / dt).round().max(1.0) + 1.0 + extension;
    let key = if extension > rollout / 2.0 {
        extension_key
    } else {
        "planner.window"
    };
    let mut total = 0.0;
    for l in robots {
        let v_span = (2.0 * l.max_accel_mps2 * dt).min(l.max_speed_mps - l.min_speed_mps.min(0.0));
        let w_span = (2.0 * l.max_yaw_accel_rps2 * dt).min(2.0 * l.max_yaw_rate_rps);
        let samples = (v_span.max(0.0) / window.v_resolution_mps + 3.0)
            * (w_span.max(0.0) / window.yaw_rate_resolution_rps + 3.0);
        let poses = samples * rollout;
        if poses.is_nan() || poses > MAX_WINDOW_POSES {
            return Err(Error::param(
                key,
                format!(
                    "{{v_resolution_mps: {}, yaw_rate_resolution_rps: {}, predict_time_s: {}, extension_s: {extension_s}}}",
                    window.v_resolution_mps, window.yaw_rate_resolution_rps, window.predict_time_s
                ),
                format!(
                    "up to {poses:.3e} predicted poses per step, more than the limit of {MAX_WINDOW_POSES:.0e} \
                     (coarser resolutions or a shorter predict_time_s)"
                ),
            ));
        }
        total += poses * steps;
    }
    if total > MAX_SIMULATION_POSES {
        return Err(Error::param(
            "sim.max_time_s",
            format!("{steps:.0} steps"),
            format!(
                "the robots' planners would predict up to {total:.3e} poses, more than the limit of {MAX_SIMULATION_POSES:.0e}"
            ),
        ));
    }
    Ok(())
}

/// Most work one metaheuristic plan may ask for: `fe_budget × side³ ≤ 3 × 10¹⁰`, `side` the
/// longer side (cells) of the grid the optimizer runs on (the map's, or its coarse grid's).
///
/// From time: each evaluation decodes one must-pass cell per lane (up to `side` lanes) and joins
/// consecutive ones by insertion or A* (up to `side²` cells), and the measured cost follows
/// `side³` per FE: MANOA at 2000 FEs, corner to corner on 35 % random block maps, ran at
/// 0.44–0.53 × 10⁹ units a second on 40, 70 and 100-cell maps (0.28, 1.3 and 4.5 s; open SLAM maps
/// are ~10× faster). The limit is ≈ 60 s at that rate. It admits the largest FE budget (200 000)
/// on the paper's 40-cell maps (≈ 28 s) and 2000 FEs on a 100-cell map or a coarse grid of the
/// default `coarse_side`; it refuses the paper's method at full size on Nav2's depot
/// (`coarse_side = 0`: 2000 × 604³ = 4.4 × 10¹¹, measured 92 s to over 5 minutes).
pub const MAX_META_WORK: f64 = 3e10;

/// Checks a metaheuristic plan's work (see [`MAX_META_WORK`]) before anything is allocated.
///
/// ```
/// use manoa_core::limits::check_meta_work;
/// assert!(check_meta_work(2000, 40, 604, 1).is_ok());
/// assert!(check_meta_work(2000, 87, 604, 7).is_ok());
/// let e = check_meta_work(2000, 604, 604, 1).unwrap_err().to_string();
/// assert!(e.starts_with("fe_budget = 2000: "), "{e}");
/// ```
pub fn check_meta_work(fe_budget: u64, side: usize, map_side: usize, k: usize) -> Result<()> {
    let work = fe_budget as f64 * (side as f64).powi(3);
    if work > MAX_META_WORK {
        let grid = if k > 1 {
            format!(
                "a coarse grid of {side} cells a side ({k} × {k} blocks of the map's {map_side})"
            )
        } else {
            format!("a grid of {side} cells a side")
        };
        return Err(Error::param(
            "fe_budget",
            fe_budget,
            format!(
                "on {grid}, fe_budget × side³ = {work:.2e}, more than the limit of {MAX_META_WORK:.0e} \
                 (about a minute of planning): lower fe_budget or coarse_side"
            ),
        ));
    }
    Ok(())
}

/// Most obstacles the random-map generator proposes for one map: 10⁷ (a few seconds at a few
/// hundred nanoseconds per proposal and its connectivity test). Maps up to 200 000 cells never
/// reach it (blocks: `50 × cells` proposals; single cells: at most 4 passes over the cells, up
/// to 2.5 M cells), and a reachable coverage on a larger map is reached well before it (a
/// 4096 × 4096 map at 35 % blocks takes about 2 s); at a coverage that cannot be reached the
/// generator stops there with an error instead of running for many minutes.
pub const MAX_GENERATOR_PROPOSALS: usize = 10_000_000;

/// Most cells the random-map generator examines under its proposed blocks for one map:
/// 2 × 10⁸ (about a second). Blocks of up to 3 × 3 cells on maps up to 200 000 cells never reach
/// it; large blocks (`max_side` in the thousands) near an unreachable coverage would otherwise
/// scan millions of cells per proposal for [`MAX_GENERATOR_PROPOSALS`] proposals.
pub const MAX_GENERATOR_CELL_TESTS: usize = 200_000_000;

/// Checks a map size against [`MAX_SIDE_CELLS`] and the cell limit in force ([`max_cells`]:
/// [`MAX_CELLS`] unless `MANOA_MAX_CELLS` changes it), before anything of that size is allocated;
/// `key` names the input (`width`, `map.width`, …) in the error, which also gives the memory
/// planning would need at [`PLANNING_BYTES_PER_CELL`] bytes per cell.
///
/// ```
/// use manoa_core::limits::check_cells;
/// assert!(check_cells("map", 4096, 4096).is_ok());
/// let e = check_cells("map", 20000, 20000).unwrap_err().to_string();
/// assert!(e.starts_with("map = 20000×20000 cells: 400 M cells need about 17.9 GiB to plan on"), "{e}");
/// assert!(e.contains("more than the limit of 16777216 cells (0.75 GiB; set MANOA_MAX_CELLS"), "{e}");
/// ```
pub fn check_cells(key: &str, width: usize, height: usize) -> Result<()> {
    if width > MAX_SIDE_CELLS || height > MAX_SIDE_CELLS {
        return Err(Error::param(
            key,
            format!("{width}×{height} cells"),
            format!("a side is longer than the limit of {MAX_SIDE_CELLS} cells"),
        ));
    }
    let limit = max_cells()?;
    let cells = width as u128 * height as u128;
    if cells > limit as u128 {
        let b = PLANNING_BYTES_PER_CELL as f64;
        return Err(Error::param(
            key,
            format!("{width}×{height} cells"),
            format!(
                "{} cells need about {} to plan on ({PLANNING_BYTES_PER_CELL} B per cell), \
                 more than the limit of {limit} cells ({}; set {MAX_CELLS_ENV} to change it, \
                 or crop or coarsen the map)",
                count_text(cells),
                mem_text(cells as f64 * b),
                mem_text(limit as f64 * b),
            ),
        ));
    }
    Ok(())
}

/// Checks a resolution (metres per cell): finite and in
/// [[`MIN_RESOLUTION_M`], [`MAX_RESOLUTION_M`]].
///
/// ```
/// use manoa_core::limits::check_resolution;
/// assert!(check_resolution("resolution", 0.05).is_ok());
/// assert!(check_resolution("map.resolution_m", 1e-300).is_err());
/// ```
pub fn check_resolution(key: &str, resolution_m: f64) -> Result<()> {
    if !(resolution_m.is_finite() && resolution_m > 0.0) {
        return Err(Error::param(
            key,
            resolution_m,
            "must be a finite number > 0 (metres per cell)",
        ));
    }
    if !(MIN_RESOLUTION_M..=MAX_RESOLUTION_M).contains(&resolution_m) {
        return Err(Error::param(
            key,
            resolution_m,
            format!(
                "outside the supported range [{MIN_RESOLUTION_M}, {MAX_RESOLUTION_M}] metres per cell"
            ),
        ));
    }
    Ok(())
}

/// Checks a count (robots, obstacles, …) against its limit; `what` names the items in the
/// message.
///
/// ```
/// use manoa_core::limits::{check_count, MAX_ROBOTS};
/// assert!(check_count("robots", 8, MAX_ROBOTS, "robots").is_ok());
/// assert!(check_count("robots", 1000, MAX_ROBOTS, "robots").is_err());
/// ```
pub fn check_count(key: &str, count: usize, limit: usize, what: &str) -> Result<()> {
    if count > limit {
        return Err(Error::param(
            key,
            count,
            format!("more than the limit of {limit} {what}"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_name_the_key_and_the_limit() {
        let e = check_cells("map.width", 1 << 20, 2)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("map.width = 1048576×2 cells"), "{e}");
        assert!(e.contains("32768"), "{e}");
        assert!(check_cells("m", MAX_SIDE_CELLS, MAX_CELLS / MAX_SIDE_CELLS).is_ok());
        assert_eq!(count_text(400_000_000), "400 M");
        assert_eq!(count_text(1_234_567), "1.23 M");
        assert_eq!(mem_text(16_777_216.0 * 48.0), "0.75 GiB");
        assert_eq!(mem_text(400e6 * 48.0), "17.9 GiB");
        assert_eq!(mem_text(4.0 * 48.0), "192 B");
        assert_eq!(mem_text(1.5 * 1048576.0), "1.5 MiB");
        assert!(check_cells("m", MAX_SIDE_CELLS, MAX_CELLS / MAX_SIDE_CELLS + 1).is_err());
        assert!(check_cells("m", usize::MAX, usize::MAX).is_err());
        for r in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-300, 1e-5, 1e5] {
            let e = check_resolution("map.resolution_m", r)
                .unwrap_err()
                .to_string();
            assert!(e.starts_with("map.resolution_m = "), "{e}");
        }
        for r in [MIN_RESOLUTION_M, 0.03, 1.0, MAX_RESOLUTION_M] {
            assert!(check_resolution("r", r).is_ok());
        }
        let e = check_count(
            "obstacles.count",
            1_000_000,
            MAX_OBSTACLES,
            "moving obstacles",
        );
        assert_eq!(
            e.unwrap_err().to_string(),
            "obstacles.count = 1000000: more than the limit of 10000 moving obstacles"
        );
    }
}
