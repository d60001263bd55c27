# Suite `table3`: the paper's Experiment 2 (Table 3, Figure 4) — DWA against IDWA among moving obstacles.
# `manoa experiment table3` runs this file (its report, the paper's Table 3 layout, is the package's).
# The scene (chosen; the paper gives no dimensions, see docs/paper-notes.md): an open 22 m × 22 m map of
# 1 m cells, one robot from (1.5, 1.5) heading π/4 to the opposite corner (20.5, 20.5), the default robot,
# and 20/40/60 moving discs of radius 0.35 m at 0.2–0.5 m/s (calibrated), spawned 3 m from the start and the
# goal. The trial seed comes from the obstacle count and the trial index, not from the planner, so every
# planner of a trial meets the same obstacles.
name: table3
description: DWA, IDWA (the paper's) and IDWA+ (ours) among 20/40/60 moving obstacles (paper Table 3, Figure 4),
  with the controls and the ablation of IDWA+
runs: 20
scenario:
  map: {width: 22, height: 22, coverage: 0.0, seed: 0, resolution_m: 1.0}
  robots:
    - {start: [1.5, 1.5, 0.7853981633974483], goal: [20.5, 20.5]}
  obstacles: {count: 20, radius_m: 0.35, speed_mps: [0.2, 0.5], min_spawn_distance_m: 3.0, seed: 0}
  planner: {name: dwa}
vary:
  planner:
    DWA: {planner.name: dwa}                                         # the paper's DWA: obstacles where they are now
    DWA+pred: {planner.name: dwa, planner.predict: constant_velocity} # the control for IDWA's terms
    IDWA: {planner.name: idwa}                                       # the paper's IDWA
    IDWA+: {planner.name: idwa-plus}                                 # ours
    IDWA+reflect: {planner.name: idwa-plus, planner.predict: reflect} # an oracle: the simulator's reflection rule
    IDWA+refine: {planner.name: idwa-plus, planner.window.refine: true} # an option for speed: coarse-to-fine window
    IDWA+-tiers: {planner.name: idwa-plus, planner.gate.tiered: false}
    IDWA+-extension: {planner.name: idwa-plus, planner.gate.extension_s: 0.0}
    IDWA+-escape: {planner.name: idwa-plus, planner.gate.escape: false}
    IDWA-floor: {planner.name: idwa, planner.gate.span_floor: 0.0}
  obstacles: {key: obstacles.count, values: [20, 40, 60]}
seeds:
  from: [obstacles]
  names: labels
  set: [obstacles.seed]
