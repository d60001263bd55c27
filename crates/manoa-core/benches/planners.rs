//! Criterion benchmarks of `astar`, `theta`, `shortcut` and `optimal` on seeded random-block
//! maps (20/50/100 cells, 35% coverage, corner-to-corner queries), and of `astar` (jump point
//! search) on a warehouse-size map beside the plain A* and the `pathfinding` crate's A* with the
//! same no-corner-cutting moves, `theta` and `optimal` (`warehouse13/…`: Moving AI's warehouse-10-20-10-2-1 with every
//! cell split into 13 × 13, 2093 × 819 = 1.7 M cells; skipped when `../shared/benchmarks` is absent),
//! and `optimal` beside the `polyanya` crate's Polyanya on a navigation mesh made of the same
//! free rectangles (`warehouse13/q…/polyanya-crate`).
//!
//! The maps come from a small local generator (not the project's official one): square blocks
//! of 1–3 cells in seeded random order, skipping any block that would disconnect the start
//! cell from the goal cell (4-connectivity = the no-squeezing connectivity), until the target
//! coverage is reached.

use criterion::{Criterion, criterion_group, criterion_main};
use manoa_core::global::{PlanRequest, planner_by_name};
use manoa_core::{GridMap, rng_from_seed};
use std::hint::black_box;

struct XorShift(u64);
impl XorShift {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}

fn connected(m: &GridMap, s: (usize, usize), g: (usize, usize)) -> bool {
    let (w, h) = (m.width(), m.height());
    let mut seen = vec![false; w * h];
    let mut stack = vec![s];
    seen[s.1 * w + s.0] = true;
    while let Some((i, j)) = stack.pop() {
        if (i, j) == g {
            return true;
        }
        for (di, dj) in [(1i64, 0i64), (-1, 0), (0, 1), (0, -1)] {
            let (a, b) = (i as i64 + di, j as i64 + dj);
            if !m.is_blocked(a, b) && !seen[b as usize * w + a as usize] {
                seen[b as usize * w + a as usize] = true;
                stack.push((a as usize, b as usize));
            }
        }
    }
    false
}

/// A solvable random-block map of `n × n` cells with about `coverage` blocked.
pub fn block_map(n: usize, coverage: f64, seed: u64) -> GridMap {
    let mut m = GridMap::new(n, n, 1.0).unwrap();
    let mut r = XorShift(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let (s, g) = ((0, 0), (n - 1, n - 1));
    let target = (coverage * (n * n) as f64) as usize;
    let mut tries = 0;
    while m.blocked_count() < target && tries < 50 * n * n {
        tries += 1;
        let k = 1 + (r.next() % 3) as usize;
        let (x, y) = ((r.next() as usize) % n, (r.next() as usize) % n);
        let cells: Vec<(usize, usize)> = (y..(y + k).min(n))
            .flat_map(|j| (x..(x + k).min(n)).map(move |i| (i, j)))
            .filter(|&c| c != s && c != g && !m.is_blocked(c.0 as i64, c.1 as i64))
            .collect();
        if cells.is_empty() {
            continue;
        }
        for &(i, j) in &cells {
            m.set_blocked(i, j, true);
        }
        if !connected(&m, s, g) {
            for &(i, j) in &cells {
                m.set_blocked(i, j, false);
            }
        }
    }
    m
}

fn bench(c: &mut Criterion) {
    for n in [20usize, 50, 100] {
        let maps: Vec<GridMap> = (0..5).map(|s| block_map(n, 0.35, s + 1)).collect();
        let req = PlanRequest::new((0.5, 0.5), (n as f64 - 0.5, n as f64 - 0.5), 0.0);
        for name in ["astar", "theta", "shortcut", "optimal"] {
            let p = planner_by_name(name).unwrap();
            let mut rng = rng_from_seed(0);
            c.bench_function(&format!("{name}/{n}x{n}"), |b| {
                b.iter(|| {
                    for m in &maps {
                        black_box(p.plan(m, &req, &mut rng).unwrap());
                    }
                })
            });
        }
    }
}

/// The Python-side measurement setup: `random_map` with 40 % single cells, corner to corner.
fn cell_maps(n: usize) -> Vec<GridMap> {
    use manoa_core::grid::generate::{ObstacleStyle, RandomMapSpec, random_map};
    (0..5)
        .map(|s| {
            random_map(&RandomMapSpec::corners(
                n,
                n,
                0.4,
                ObstacleStyle::Cells,
                s + 1,
            ))
            .unwrap()
        })
        .collect()
}

/// This thread's CPU time (Linux schedstat; wall time elsewhere), robust to a loaded machine.
fn cpu_time_s() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map(|ns| ns * 1e-9)
        .unwrap_or_else(|| {
            use std::sync::OnceLock;
            static T0: OnceLock<std::time::Instant> = OnceLock::new();
            T0.get_or_init(std::time::Instant::now)
                .elapsed()
                .as_secs_f64()
        })
}

/// Per-query times (5 maps per iteration) on 40 %-cell maps.
fn bench_cells(c: &mut Criterion) {
    for (name, n) in [("astar", 100usize), ("astar", 500), ("optimal", 100)] {
        let maps = cell_maps(n);
        let req = PlanRequest::new((0.5, 0.5), (n as f64 - 0.5, n as f64 - 0.5), 0.0);
        let p = planner_by_name(name).unwrap();
        let mut rng = rng_from_seed(0);
        for m in &maps {
            let r = p.plan(m, &req, &mut rng).unwrap();
            // the minimum over repeats is robust to other load on the machine
            let reps = if n >= 500 || name == "optimal" { 5 } else { 50 };
            let (mut best, mut cpu) = (f64::INFINITY, f64::INFINITY);
            for _ in 0..reps {
                let (t, c) = (std::time::Instant::now(), cpu_time_s());
                black_box(p.plan(m, &req, &mut rng).unwrap());
                cpu = cpu.min(cpu_time_s() - c);
                best = best.min(t.elapsed().as_secs_f64());
            }
            eprintln!(
                "{name} {n}: len {:.6} exp {} eval {} min {:.3} ms (cpu {:.3} ms)",
                r.length_m,
                r.expansions,
                r.evaluations,
                best * 1e3,
                cpu * 1e3
            );
        }
        c.bench_function(&format!("{name}/cells{n}x{n}x5"), |b| {
            b.iter(|| {
                for m in &maps {
                    black_box(p.plan(m, &req, &mut rng).unwrap());
                }
            })
        });
    }
}

/// Moving AI's warehouse map with every cell split into `k × k` (None when it is absent).
fn warehouse(k: usize) -> Option<GridMap> {
    let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/benchmarks/movingai/warehouse-10-20-10-2-1.map");
    let small = manoa_core::grid::io::load(&p).ok()?;
    GridMap::from_fn(small.width() * k, small.height() * k, 0.03, |i, j| {
        small.is_blocked((i / k) as i64, (j / k) as i64)
    })
    .ok()
}

/// The `pathfinding` crate's A* on the same 8-connected, no-corner-cutting grid (integer costs:
/// 1000 per straight step, 1414 per diagonal step, so its optimum may differ from the exact
/// octile one by the rounding).
fn pathfinding_astar(m: &GridMap, s: (i64, i64), g: (i64, i64)) -> Option<u64> {
    let free = |i: i64, j: i64| !m.is_blocked(i, j);
    pathfinding::directed::astar::astar(
        &s,
        |&(i, j)| {
            let mut out = Vec::with_capacity(8);
            for (di, dj) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
                if free(i + di, j + dj) {
                    out.push(((i + di, j + dj), 1000u64));
                }
            }
            for (di, dj) in [(1, 1), (-1, 1), (-1, -1), (1, -1)] {
                if free(i + di, j + dj) && free(i + di, j) && free(i, j + dj) {
                    out.push(((i + di, j + dj), 1414u64));
                }
            }
            out
        },
        |&(i, j)| {
            let (dx, dy) = ((i - g.0).unsigned_abs(), (j - g.1).unsigned_abs());
            1000 * dx.max(dy) + 414 * dx.min(dy)
        },
        |&p| p == g,
    )
    .map(|(_, c)| c)
}

/// The `polyanya` crate's navigation mesh of `m`'s free space, made of manoa's own rectangle
/// mesh (grid units, the map's lower-left corner at the origin): one polygon per free rectangle,
/// its vertices counter-clockwise with the ends of every piece shared with a neighbour, so that
/// rectangles meeting along a horizontal line with T-junctions share whole edges. Each vertex
/// lists its polygons counter-clockwise with `u32::MAX` (the crate's "outside") in every gap
/// between two of them that do not share an edge there: a wall, or the blocked pair of a
/// diagonal pinch, whose two rectangles touch only at the vertex and are not neighbours.
fn polyanya_mesh(m: &GridMap, rm: &manoa_core::grid::mesh::RectMesh) -> polyanya::Mesh {
    let w1 = m.width() + 1;
    let mut id = vec![u32::MAX; w1 * (m.height() + 1)];
    let mut coords: Vec<(u32, u32)> = Vec::new();
    // per vertex: the polygons around it as (first side, last side, polygon), the sides as
    // counter-clockwise quarter turns from +x (0 = +x, 1 = +y, 2 = -x, 3 = -y)
    let mut around: Vec<Vec<(u8, u8, u32)>> = Vec::new();
    let mut polygons = Vec::with_capacity(rm.rects.len());
    let mut ring: Vec<(u32, u32)> = Vec::new();
    for (r, rect) in rm.rects.iter().enumerate() {
        let (top, bottom) = (rm.top(r as u32), rm.bottom(r as u32));
        ring.clear();
        ring.push((rect.x0, rect.y0));
        for p in bottom {
            ring.extend([(p.x0, rect.y0), (p.x1, rect.y0)]);
        }
        ring.extend([(rect.x1, rect.y0), (rect.x1, rect.y1)]);
        for p in top.iter().rev() {
            ring.extend([(p.x1, rect.y1), (p.x0, rect.y1)]);
        }
        ring.push((rect.x0, rect.y1));
        ring.dedup();
        let n = ring.len();
        let mut verts = Vec::with_capacity(n);
        for k in 0..n {
            let (v, prev, next) = (ring[k], ring[(k + n - 1) % n], ring[(k + 1) % n]);
            let side = |a: (u32, u32)| match (a.0.cmp(&v.0), a.1.cmp(&v.1)) {
                (std::cmp::Ordering::Greater, _) => 0u8,
                (_, std::cmp::Ordering::Greater) => 1,
                (std::cmp::Ordering::Less, _) => 2,
                _ => 3,
            };
            let key = v.1 as usize * w1 + v.0 as usize;
            if id[key] == u32::MAX {
                id[key] = coords.len() as u32;
                coords.push(v);
                around.push(Vec::new());
            }
            // the polygon's interior at v runs counter-clockwise from the side towards the
            // next vertex to the side towards the previous one
            around[id[key] as usize].push((side(next), side(prev), r as u32));
            verts.push(id[key]);
        }
        // a rectangle with one neighbour is a dead end (the crate prunes it unless it is the goal's)
        polygons.push(polyanya::Polygon::new(verts, top.len() + bottom.len() == 1));
    }
    let vertices = coords
        .iter()
        .zip(&mut around)
        .map(|(&(x, y), sectors)| {
            sectors.sort_unstable();
            let n = sectors.len();
            let turns: u32 = sectors.iter().map(|s| (s.1 + 4 - s.0) as u32 % 4).sum();
            assert!(turns <= 4, "overlapping polygons at ({x}, {y})");
            let mut list = Vec::with_capacity(2 * n);
            for k in 0..n {
                list.push(sectors[k].2);
                if sectors[k].1 != sectors[(k + 1) % n].0 {
                    list.push(u32::MAX);
                }
            }
            polyanya::Vertex::new([x as f32, y as f32].into(), list)
        })
        .collect();
    polyanya::Mesh::new(vertices, polygons).expect("a valid polyanya mesh")
}

/// Long queries (35–45 m) on the warehouse-size map: manoa `astar` (JPS), the plain A* and the
/// `pathfinding` crate's A*, `theta`, and `optimal` beside the `polyanya` crate (its length
/// checked against `optimal`'s, printed once per query), each query timed separately.
fn bench_large(c: &mut Criterion) {
    let Some(m) = warehouse(13) else {
        eprintln!("skipped warehouse13: ../shared/benchmarks/movingai is absent");
        return;
    };
    // free cells far apart, in the same region (the plain A* says so)
    let plain = manoa_core::global::PlainAStar;
    let jps = manoa_core::global::AStar;
    // the exact any-angle optimum (clearance 0; the map's rectangle mesh is built on the first
    // call and cached on the map, so criterion's warm-up absorbs it)
    let optimal = manoa_core::global::Optimal::default();
    // Lazy Theta* over the same mesh's vertices (the registry's default `theta`)
    let theta = manoa_core::global::ThetaStar::default();
    use manoa_core::global::GlobalPlanner;
    let mut r = XorShift(12345);
    let mut queries = Vec::new();
    let mut rng = rng_from_seed(0);
    while queries.len() < 3 {
        let cell = |r: &mut XorShift| {
            (
                (r.next() as usize % m.width()) as i64,
                (r.next() as usize % m.height()) as i64,
            )
        };
        let (a, b) = (cell(&mut r), cell(&mut r));
        let d_m = ((a.0 - b.0) as f64).hypot((a.1 - b.1) as f64) * 0.03;
        if m.is_blocked(a.0, a.1) || m.is_blocked(b.0, b.1) || !(35.0..=45.0).contains(&d_m) {
            continue;
        }
        let w = |c: (i64, i64)| ((c.0 as f64 + 0.5) * 0.03, (c.1 as f64 + 0.5) * 0.03);
        let req = PlanRequest::new(w(a), w(b), 0.0);
        let p = plain.plan(&m, &req, &mut rng).unwrap();
        if p.status != manoa_core::global::PlanStatus::Ok {
            continue;
        }
        let j = jps.plan(&m, &req, &mut rng).unwrap();
        assert!((j.length_m - p.length_m).abs() < 1e-9, "jps vs plain");
        eprintln!(
            "warehouse13 q{}: {:.2} m, plain A* {} expansions, jps {} jump points",
            queries.len(),
            p.length_m,
            p.expansions,
            j.expansions
        );
        queries.push((a, b, req));
    }
    // the `polyanya` crate's mesh from the same free rectangles; each build timed on its own
    // (best of 3; manoa's is built once per map and cached on it)
    let best_of_3 = |f: &mut dyn FnMut()| {
        (0..3)
            .map(|_| {
                let t = std::time::Instant::now();
                f();
                t.elapsed().as_secs_f64() * 1e3
            })
            .fold(f64::INFINITY, f64::min)
    };
    let rects = manoa_core::grid::mesh::RectMesh::new(&m);
    let t_rects = best_of_3(&mut || {
        black_box(manoa_core::grid::mesh::RectMesh::new(&m));
    });
    let t_pmesh = best_of_3(&mut || {
        black_box(polyanya_mesh(&m, &rects));
    });
    let pmesh = polyanya_mesh(&m, &rects);
    let layer = &pmesh.layers[0];
    eprintln!(
        "warehouse13 mesh: manoa RectMesh::new {} rectangles {t_rects:.2} ms; polyanya crate \
         mesh from them ({} vertices, {} polygons, incl. Mesh::new's baking) {t_pmesh:.2} ms more",
        rects.rects.len(),
        layer.vertices.len(),
        layer.polygons.len()
    );
    let res = m.resolution_m();
    let coords =
        |c: (i64, i64)| polyanya::Coords::on_mesh([c.0 as f32 + 0.5, c.1 as f32 + 0.5].into());
    for (k, (a, b, req)) in queries.iter().enumerate() {
        let (from, to) = (coords(*a), coords(*b));
        let o = optimal.plan(&m, req, &mut rng).unwrap();
        let p = pmesh.path(from, to).expect("the crate finds a path");
        // its length again in f64 from its (integer-vertex) turning points
        let mut at = (a.0 as f64 + 0.5, a.1 as f64 + 0.5);
        let mut len = 0.0;
        for q in &p.path {
            let q = (q.x as f64, q.y as f64);
            len += (q.0 - at.0).hypot(q.1 - at.1);
            at = q;
        }
        let rel = (len * res - o.length_m) / o.length_m;
        eprintln!(
            "warehouse13 q{k}: optimal {:.6} m ({} points), polyanya crate {:.6} m ({} points; \
             its f32 length {:.6} m), relative difference {rel:.1e}{}",
            o.length_m,
            o.path.points.len(),
            len * res,
            p.path.len() + 1,
            p.length as f64 * res,
            if rel.abs() > 1e-6 {
                " -- THE LENGTHS DIFFER"
            } else {
                ""
            }
        );
    }
    for (k, (a, b, req)) in queries.iter().enumerate() {
        c.bench_function(&format!("warehouse13/q{k}/astar-jps"), |bch| {
            bch.iter(|| black_box(jps.plan(&m, req, &mut rng).unwrap()))
        });
        c.bench_function(&format!("warehouse13/q{k}/astar-plain"), |bch| {
            bch.iter(|| black_box(plain.plan(&m, req, &mut rng).unwrap()))
        });
        c.bench_function(&format!("warehouse13/q{k}/theta"), |bch| {
            bch.iter(|| black_box(theta.plan(&m, req, &mut rng).unwrap()))
        });
        c.bench_function(&format!("warehouse13/q{k}/optimal"), |bch| {
            bch.iter(|| black_box(optimal.plan(&m, req, &mut rng).unwrap()))
        });
        c.bench_function(&format!("warehouse13/q{k}/pathfinding-crate"), |bch| {
            bch.iter(|| black_box(pathfinding_astar(&m, *a, *b)))
        });
        let (from, to) = (coords(*a), coords(*b));
        c.bench_function(&format!("warehouse13/q{k}/polyanya-crate"), |bch| {
            bch.iter(|| black_box(pmesh.path(from, to)))
        });
    }
    // two other queries (35–45 m) whose ends keep 0.15 m (5 cells) from the shelves, at that
    // clearance: `astar` on the map's cached clearance space, `theta` on its dual, `optimal`'s
    // tangent graph
    let mut clear_queries = Vec::new();
    while clear_queries.len() < 2 {
        let cell = |r: &mut XorShift| {
            (
                (r.next() as usize % m.width()) as i64,
                (r.next() as usize % m.height()) as i64,
            )
        };
        let (a, b) = (cell(&mut r), cell(&mut r));
        let d_m = ((a.0 - b.0) as f64).hypot((a.1 - b.1) as f64) * 0.03;
        let w = |c: (i64, i64)| ((c.0 as f64 + 0.5) * 0.03, (c.1 as f64 + 0.5) * 0.03);
        let req = PlanRequest::new(w(a), w(b), 0.15);
        if !(35.0..=45.0).contains(&d_m)
            || !matches!(jps.plan(&m, &req, &mut rng), Ok(p) if p.status == manoa_core::global::PlanStatus::Ok)
        {
            continue; // an end in a shelf or closer than the clearance to one, or no path
        }
        clear_queries.push(req);
    }
    for (k, req) in clear_queries.iter().enumerate() {
        for (name, p) in [
            ("astar", &jps as &dyn GlobalPlanner),
            ("theta", &theta),
            ("optimal", &optimal),
        ] {
            let plan = p.plan(&m, req, &mut rng).unwrap();
            eprintln!(
                "warehouse13 clearance-0.15/q{k}: {name} {:.3} m",
                plan.length_m
            );
            c.bench_function(&format!("warehouse13/clearance-0.15/q{k}/{name}"), |bch| {
                bch.iter(|| black_box(p.plan(&m, req, &mut rng).unwrap()))
            });
        }
    }
    // a fresh map per iteration (no cached distance field): the transform is timed too
    let fresh = || {
        GridMap::from_fn(m.width(), m.height(), 0.03, |i, j| {
            m.is_blocked(i as i64, j as i64)
        })
        .unwrap()
    };
    c.bench_function("warehouse13/inflate-0.35m", |bch| {
        bch.iter_batched(
            fresh,
            |f| black_box(f.inflate(0.35).unwrap()),
            criterion::BatchSize::LargeInput,
        )
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench, bench_cells, bench_large
}
criterion_main!(benches);
