//! Times `astar`, `theta` and `optimal` on the Nav2-size maps of `bench/bench_realmaps.py`
//! (warehouse×13, depot×3; skipped when `../shared/benchmarks` is absent), in Rust alone:
//! `cargo run --release -p manoa-core --example realmap_timing -- [queries] [clearance_m] [planners]`.
//! A planner may carry boolean options, `theta:jump=false`. Each query is timed 3 times per planner (median); the first `optimal` call on each map is
//! printed separately (it builds the map's cached corner data), and before it each planner's first
//! call on a freshly loaded map (everything it caches on the map built inside the call). With `MAP=FILE[,FILE…]` in the
//! environment, those maps are timed instead, as loaded (queries in their map frame, at least
//! 35 m apart or a third of the map's diagonal on smaller maps). With `QUERIES=x0,y0,x1,y1;…`
//! (map frame, metres), those queries come first (then random ones up to `queries`).
use manoa_core::global::{
    AStar, GlobalPlanner, OptionValue, PlanRequest, PlanStatus, PlannerOptions,
    planner_with_options,
};
use manoa_core::{GridMap, rng_from_seed};
use std::time::Instant;

fn shared(rel: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/benchmarks")
        .join(rel)
}

fn upscale(small: &GridMap, k: usize) -> GridMap {
    GridMap::from_fn(small.width() * k, small.height() * k, 0.03, |i, j| {
        small.is_blocked((i / k) as i64, (j / k) as i64)
    })
    .expect("map")
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let nq: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(10);
    let clearance: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(0.0);
    let names: Vec<String> = args
        .get(3)
        .map(|s| s.split(',').map(str::to_string).collect())
        .unwrap_or_else(|| vec!["astar".into(), "theta".into(), "optimal".into()]);
    let builtin = [
        (
            "warehouse×13".to_string(),
            shared("movingai/warehouse-10-20-10-2-1.map"),
            13,
        ),
        ("depot×3".to_string(), shared("ros/depot.yaml"), 3),
    ];
    let maps: Vec<(String, std::path::PathBuf, usize)> = match std::env::var("MAP") {
        Ok(list) => list
            .split(',')
            .map(|f| (f.to_string(), std::path::PathBuf::from(f), 1))
            .collect(),
        Err(_) => builtin.into_iter().collect(),
    };
    for (label, path, k) in maps {
        let Ok(small) = manoa_core::grid::io::load(&path) else {
            println!(
                "skipped {label}: {} is absent or unreadable",
                path.display()
            );
            continue;
        };
        let m = if k == 1 { small } else { upscale(&small, k) };
        let res = m.resolution_m();
        let diag_m = (m.width() as f64).hypot(m.height() as f64) * res;
        let min_m = 35.0f64.min(diag_m / 3.0);
        let mut state = 12345u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut rng = rng_from_seed(0);
        let mut qs = Vec::new();
        let mut tries = 0u64;
        if let Ok(list) = std::env::var("QUERIES") {
            for q in list.split(';').filter(|q| !q.trim().is_empty()) {
                let v: Vec<f64> = q
                    .split(',')
                    .map(|x| x.trim().parse().expect("QUERIES: x0,y0,x1,y1;…"))
                    .collect();
                assert_eq!(v.len(), 4, "QUERIES: x0,y0,x1,y1;… in the map frame (m)");
                let (a, b) = (m.map_to_local(v[0], v[1]), m.map_to_local(v[2], v[3]));
                qs.push(PlanRequest::new(a, b, clearance));
            }
        }
        while qs.len() < nq {
            tries += 1;
            if tries > 5_000_000 {
                // a small map whose free cells are never that far apart
                println!(
                    "only {} queries found on {label} in {tries} draws",
                    qs.len()
                );
                break;
            }
            let a = (
                (next() as usize % m.width()) as i64,
                (next() as usize % m.height()) as i64,
            );
            let b = (
                (next() as usize % m.width()) as i64,
                (next() as usize % m.height()) as i64,
            );
            let d_m = ((a.0 - b.0) as f64).hypot((a.1 - b.1) as f64) * res;
            if m.is_blocked(a.0, a.1) || m.is_blocked(b.0, b.1) || d_m < min_m {
                continue;
            }
            // (the planners work in the map's lower-left frame)
            let w = |c: (i64, i64)| ((c.0 as f64 + 0.5) * res, (c.1 as f64 + 0.5) * res);
            let req = PlanRequest::new(w(a), w(b), clearance);
            let (sa, sb) = (w(a), w(b));
            if m.clearance_m(sa.0, sa.1) < clearance || m.clearance_m(sb.0, sb.1) < clearance {
                continue;
            }
            // reachable without clearance (JPS): a cheap pre-filter of the query
            match AStar.plan(&m, &PlanRequest::new(sa, sb, 0.0), &mut rng) {
                Ok(p) if p.status == PlanStatus::Ok => qs.push(req),
                _ => {}
            }
        }
        println!(
            "== {label}: {} × {}, {} queries, clearance {clearance} m",
            m.width(),
            m.height(),
            nq
        );
        let free = (0..m.height() as i64)
            .map(|j| (0..m.width() as i64).filter(|&i| m.is_free(i, j)).count())
            .sum::<usize>();
        let (rows, cols) = (
            m.rect_mesh().rects.len(),
            m.transposed().rect_mesh().rects.len(),
        );
        println!(
            "mesh: {rows} rectangles on rows ({:.1} free cells each), {cols} on columns ({:.1})",
            free as f64 / rows.max(1) as f64,
            free as f64 / cols.max(1) as f64
        );
        let planners: Vec<_> = names
            .iter()
            .map(|n| planner_spec(n).expect("planner"))
            .collect();
        // each planner's first call on a freshly loaded map: everything it caches on the map
        // (distance field, clearance space, components, mesh, corners) built inside the call
        let mut firsts = String::from("first call on a fresh map (q0):");
        for (n, p) in names.iter().zip(&planners) {
            let small = manoa_core::grid::io::load(&path).expect("loaded above");
            let fresh = if k == 1 { small } else { upscale(&small, k) };
            let t = Instant::now();
            let _ = p.plan(&fresh, &qs[0], &mut rng).unwrap();
            firsts += &format!(" {n} {:.2} ms", t.elapsed().as_secs_f64() * 1e3);
        }
        println!("{firsts}");
        let t = Instant::now();
        let first = planners.last().unwrap().plan(&m, &qs[0], &mut rng).unwrap();
        println!(
            "first {} call (q0) on this map: {:.2} ms",
            names.last().unwrap(),
            t.elapsed().as_secs_f64() * 1e3
        );
        let _ = first;
        let repeat: usize = std::env::var("REPEAT")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(3);
        let mut sums = vec![Vec::new(); planners.len()];
        for (qi, req) in qs.iter().enumerate() {
            let mut line = format!("q{qi}:");
            let mut base = f64::NAN;
            for (pi, p) in planners.iter().enumerate() {
                let mut ts = Vec::new();
                let mut plan = None;
                for _ in 0..repeat {
                    let t = Instant::now();
                    plan = Some(p.plan(&m, req, &mut rng).unwrap());
                    ts.push(t.elapsed().as_secs_f64() * 1e3);
                }
                ts.sort_by(f64::total_cmp);
                let r = plan.unwrap();
                if pi == 0 {
                    base = ts[ts.len() / 2];
                }
                let med = ts[ts.len() / 2];
                sums[pi].push(med / base);
                line += &format!(
                    " {} {:.3} ms {:.3} m{} ({:.2}×, exp {} gen {})",
                    names[pi],
                    med,
                    r.length_m,
                    if r.exact { " exact" } else { "" },
                    med / base,
                    r.expansions,
                    r.evaluations
                );
            }
            println!("{line}");
        }
        for (pi, s) in sums.iter_mut().enumerate() {
            s.sort_by(f64::total_cmp);
            println!(
                "{}: median ratio to {} {:.2}×, max {:.2}×",
                names[pi],
                names[0],
                s[s.len() / 2],
                s[s.len() - 1]
            );
        }
    }
}

/// A planner from `name` or `name:option=bool[:option=bool…]` (e.g. `theta:jump=false`).
fn planner_spec(spec: &str) -> manoa_core::Result<Box<dyn GlobalPlanner + Send + Sync>> {
    let mut parts = spec.split(':');
    let name = parts.next().unwrap_or_default();
    let mut opts = PlannerOptions::new();
    for kv in parts {
        let (k, v) = kv.split_once('=').expect("option=value");
        opts.set(k, OptionValue::Bool(v == "true"));
    }
    planner_with_options(name, &opts)
}
