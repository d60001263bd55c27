# A user's suite: three local planners × two crowd sizes × one or two robots, on one blocky map.
# Run: manoa experiment examples/suites/crowds.yaml --runs 3 --out results
# Writes results/crowds/: runs.csv (one row per trial), table.md / table.csv, paths-15-crossing.png,
# scenarios/*.yaml (each combination's scenario), manifest.json
# (and with --trace: traces/*.jsonl and trace-check.md). See the README, "Writing a suite".
name: crowds
description: DWA, IDWA and IDWA+ among 5 and 15 moving obstacles, one robot or two crossing
runs: 3
seed: 0
scenario:                              # the template: a scenario as `manoa simulate` reads it
  map:
    {width: 11, height: 11, coverage: 0.2, seed: 4, resolution_m: 2.0,
     max_block_cells: 2,                # blocks of 1–2 cells (2–4 m)
     keep_free: [[8.0, 8.0, 14.0, 14.0]]}   # the middle stays open (m, [x_min, y_min, x_max, y_max])
  robots:
    - {start: [1.0, 1.0, 0.785398], goal: [21.0, 21.0]}
  obstacles: {count: 5, radius_m: 0.3, speed_mps: [0.2, 0.4], seed: 0}
  planner: {name: idwa}
  sim: {max_time_s: 120}
vary:
  planner:                             # labelled values: label → {key path: value}
    DWA: {planner.name: dwa}
    IDWA: {planner.name: idwa}
    IDWA+: {planner.name: idwa-plus}
  obstacles: {key: obstacles.count, values: [5, 15]}   # one key path and its values
  robots:
    one: {robots: [{start: [1.0, 1.0, 0.785398], goal: [21.0, 21.0]}]}
    crossing:
      robots:
        - {start: [1.0, 1.0, 0.785398], goal: [21.0, 21.0]}
        - {start: [1.0, 21.0, -0.785398], goal: [21.0, 1.0]}
seeds:
  from: [obstacles, robots]            # not the planner: every planner of a trial meets the same obstacles
  set: [obstacles.seed]
figures:                               # optional: the driven paths of one trial, one line per planner
  - {name: paths-15-crossing, compare: planner, at: {obstacles: 15, robots: crossing}, trial: 0}
