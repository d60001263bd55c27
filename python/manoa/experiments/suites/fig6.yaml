# Suite `fig6`: the paper's Experiment 4 (Figure 6) — several robots, each following its own global path, among
# 20 moving obstacles. `manoa experiment fig6` runs this file (its report is the package's).
# Stacks: the paper's MANOA-IDWA with priority coordination (reactive: a lower-priority robot holds before a
# conflict zone) against NOA-DWA, and ours, MANOA+-IDWA+, with and without it.
# The scene (chosen; see docs/paper-notes.md): Experiment 3's kind of map — 22 m × 22 m, cells of 2 m, 30 %
# seeded blocks of at most 2 × 2 cells (generator seed 6) — with the cells around eight endpoints kept free;
# robots swap to the opposite side: 4 robots along the two diagonals, 8 add the two axes, so every path meets
# others near the centre. 20 moving obstacles as in Experiments 2 and 3, 3 m from every start and goal; every
# stack of a trial meets the same ones. Global paths keep 0.5 m from the blocks; each robot's global planner
# seed is derived from the trial seed and its index; a robot starts at rest heading along its global path.
name: fig6
description: "MANOA-IDWA with priority coordination against NOA-DWA, and MANOA+-IDWA+ (ours) with and without it:
  4 and 8 robots among 20 moving obstacles (paper Figure 6)"
runs: 20
scenario:
  map: {width: 11, height: 11, coverage: 0.3, seed: 6, resolution_m: 2.0, max_block_cells: 2,
        keep_free: [[0.5, 0.5, 3.5, 3.5], [18.5, 18.5, 21.5, 21.5], [18.5, 0.5, 21.5, 3.5], [0.5, 18.5, 3.5, 21.5],
                    [8.5, 0.5, 13.5, 3.5], [8.5, 18.5, 13.5, 21.5], [0.5, 8.5, 3.5, 13.5],
                    [18.5, 8.5, 21.5, 13.5]]}
  robots:
    - {start: [1.0, 1.0], goal: [21.0, 21.0]}
  obstacles: {count: 20, radius_m: 0.35, speed_mps: [0.2, 0.5], min_spawn_distance_m: 3.0, seed: 0}
  global_planner: {name: manoa, clearance_m: 0.5}
  planner: {name: idwa}
vary:
  stack:
    MANOA-IDWA: {global_planner.name: manoa, planner.name: idwa, coordination: {mode: reactive}}
    NOA-DWA: {global_planner.name: noa, planner.name: dwa}
    MANOA+-IDWA+: {global_planner.name: manoa-plus, planner.name: idwa-plus, coordination: {mode: reactive}}
    MANOA+-IDWA+-uncoordinated: {global_planner.name: manoa-plus, planner.name: idwa-plus}
    MANOA+-IDWA+refine: {global_planner.name: manoa-plus, planner.name: idwa-plus, planner.window.refine: true,
                         coordination: {mode: reactive}}
  robots:
    "4":
      robots:
        - {start: [1.0, 1.0], goal: [21.0, 21.0]}
        - {start: [21.0, 21.0], goal: [1.0, 1.0]}
        - {start: [21.0, 1.0], goal: [1.0, 21.0]}
        - {start: [1.0, 21.0], goal: [21.0, 1.0]}
    "8":
      robots:
        - {start: [1.0, 1.0], goal: [21.0, 21.0]}
        - {start: [21.0, 21.0], goal: [1.0, 1.0]}
        - {start: [21.0, 1.0], goal: [1.0, 21.0]}
        - {start: [1.0, 21.0], goal: [21.0, 1.0]}
        - {start: [11.0, 1.0], goal: [11.0, 21.0]}
        - {start: [11.0, 21.0], goal: [11.0, 1.0]}
        - {start: [1.0, 11.0], goal: [21.0, 11.0]}
        - {start: [21.0, 11.0], goal: [1.0, 11.0]}
seeds:
  from: [robots]
  names: labels
  set: [{obstacles.seed: [fig6, obstacles]}, {"robots[*].global_seed": [fig6, global, "*"]}]
