"""Benchmark: the metaheuristic planners (MANOA, MANOA+ and the comparison optimizers) on large maps,
beside ``astar`` and ``theta`` on the same queries in the same run (issue 12: "the metaheuristic
planners on large maps in bounded time").

    python bench/bench_meta_large.py [--queries 5] [--clearance 0] [--maps depot depot×3]
                                     [--planners manoa manoa-plus noa hho woabat fho so]

Maps (read from ``../shared/benchmarks``, skipped with a note when absent):
- ``depot``: Nav2's depot SLAM map, 604 × 307 cells at 0.05 m (unknown space blocked);
- ``depot×3``: the same with every cell split into 3 × 3 (1812 × 921 = 1.7 M cells at 0.0167 m, the
  size of Nav2's warehouse map).
Maps whose longer side exceeds a planner's ``coarse_side`` (default 100 cells) are planned on a coarse
grid of k × k blocks (``crates/manoa-core/src/global/meta/coarse.rs``); the plan's ``coarse_factor``
is that k and ``fallback`` says the coarse grids had no path (the result is then A*'s path, simplified).
Queries: seeded free cell centres at least ``--min-distance`` metres apart in the largest free region
(``bench_realmaps.queries``). One run per planner and query (seed 0): printed are the time, the length
over ``theta``'s and ``astar``'s, k and whether the fallback was used; then the medians per planner.
"""

from __future__ import annotations

import argparse
import math
import statistics
import time

import numpy as np

import manoa
from bench_realmaps import SHARED, queries, upscale

META = ["manoa", "manoa-plus", "noa", "hho", "woabat", "fho", "so"]


def maps(names):
    depot = SHARED / "ros" / "depot.yaml"
    if not depot.is_file():
        print(f"skipped: {depot} is absent")
        return {}
    make = {
        "depot": lambda: manoa.GridMap.load(str(depot)),
        "depot×3": lambda: upscale(manoa.GridMap.load(str(depot)), 3, 0.05 / 3),
    }
    return {n: make[n] for n in names}


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--queries", type=int, default=5)
    ap.add_argument("--min-distance", type=float, default=15.0, help="metres between start and goal")
    ap.add_argument("--clearance", type=float, default=0.0, help="metres")
    ap.add_argument("--maps", nargs="+", default=["depot", "depot×3"], choices=["depot", "depot×3"])
    ap.add_argument("--planners", nargs="+", default=META)
    args = ap.parse_args()
    for name, make in maps(args.maps).items():
        grid = make()
        print(f"\n== {name}: {grid.width} × {grid.height} = {grid.width * grid.height / 1e6:.2f} M cells at "
              f"{grid.resolution:.4g} m, clearance {args.clearance} m")
        qs = []
        for s, g, _, _ in queries(grid, 10 * args.queries, args.min_distance):
            if len(qs) == args.queries:
                break
            if args.clearance > 0 and min(grid.clearance(*s), grid.clearance(*g)) < args.clearance:
                continue
            qs.append((s, g))
        summary = {p: [] for p in args.planners}
        for qi, (s, g) in enumerate(qs):
            ta, a = timed(lambda: manoa.plan(grid, s, g, planner="astar", clearance=args.clearance))
            tt, th = timed(lambda: manoa.plan(grid, s, g, planner="theta", clearance=args.clearance))
            if not (a.ok and th.ok):
                print(f"q{qi} {s} → {g}: astar {a.status}, theta {th.status}: skipped")
                continue
            print(f"q{qi} ({s[0]:.2f}, {s[1]:.2f}) → ({g[0]:.2f}, {g[1]:.2f}): astar {a.length_m:.2f} m "
                  f"{ta * 1e3:.0f} ms, theta {th.length_m:.2f} m {tt * 1e3:.0f} ms")
            for p in args.planners:
                t, r = timed(lambda: manoa.plan(grid, s, g, planner=p, clearance=args.clearance))
                row = {"s": t, "ok": r.ok, "k": r.extra.get("coarse_factor"), "fb": r.extra.get("fallback")}
                if r.ok:
                    row.update(theta=r.length_m / th.length_m, astar=r.length_m / a.length_m)
                    if not r.extra.get("fallback"):
                        assert np.allclose(r.path[0], s) and np.allclose(r.path[-1], g)
                summary[p].append(row)
                q = f"{row['theta']:.3f}× theta, {row['astar']:.3f}× astar" if r.ok else r.status
                print(f"   {p:>10}: {t:6.2f} s  {q}  k={row['k']} fallback={row['fb']}")
        print(f"-- {name} medians over {len(qs)} queries (max time in brackets):")
        for p, rows in summary.items():
            ok = [r for r in rows if r["ok"]]
            if not rows:
                continue
            med = lambda key: statistics.median(r[key] for r in ok) if ok else math.nan  # noqa: E731
            print(f"   {p:>10}: {statistics.median(r['s'] for r in rows):6.2f} s [{max(r['s'] for r in rows):.2f}]  "
                  f"{med('theta'):.3f}× theta  {med('astar'):.3f}× astar  ok {len(ok)}/{len(rows)}  "
                  f"fallbacks {sum(bool(r['fb']) for r in rows)}")


if __name__ == "__main__":
    main()
