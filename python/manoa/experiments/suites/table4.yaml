# Suite `table4`: the paper's Experiment 3 (Table 4, Figure 5) — the fusion stacks among moving obstacles.
# `manoa experiment table4` runs this file (its report, the paper's Table 4 layout, is the package's).
# A stack is a global planner whose key nodes guide a local planner: the paper's MANOA-IDWA against NOA-DWA,
# HHO-DWA, WOABAT-DWA, FHO-DWA and SO-DWA (each optimizer's own path followed by plain DWA); ours,
# MANOA+-IDWA+, with the controls MANOA-IDWA+ and MANOA+-IDWA (which separate our global and local
# additions), Theta*-IDWA+ (a near-optimal any-angle path), NOA-IDWA and MANOA-DWA (the global planner's
# share against the local one's among the paper's methods).
# The scene (chosen; see docs/paper-notes.md): one 22 m × 22 m map of 11 × 11 cells of 2 m with seeded blocks
# of at most 2 × 2 cells over 30 % of the cells (generator seed 4: the same map in every trial, as the paper's
# Figure 5 shows one map), the cells around both settings' ends kept free; `near` (1, 1) → (15, 15) and `far`
# (1, 1) → (21, 21); 20 or 40 of Experiment 2's moving discs, spawned 3 m from the start and the goal. Global
# paths keep 0.5 m (the robot's radius and safety distance) from the blocks; the robot starts at rest heading
# along its global path. The trial seed comes from the obstacle count, the setting and the trial index, not
# from the stack, so every stack of a trial meets the same obstacles; the obstacles and the global planner
# draw from seeds derived from it.
name: table4
description: "the fusion stacks among 20/40 moving obstacles (paper Table 4, Figure 5): MANOA-IDWA and the
  paper's five comparison stacks, MANOA+-IDWA+ (ours) and the controls"
runs: 20
scenario:
  map: {width: 11, height: 11, coverage: 0.3, seed: 4, resolution_m: 2.0, max_block_cells: 2,
        keep_free: [[0.5, 0.5, 3.5, 3.5], [12.5, 12.5, 17.5, 17.5], [18.5, 18.5, 21.5, 21.5]]}
  robots:
    - {start: [1.0, 1.0], goal: [15.0, 15.0]}
  obstacles: {count: 20, radius_m: 0.35, speed_mps: [0.2, 0.5], min_spawn_distance_m: 3.0, seed: 0}
  global_planner: {name: manoa, clearance_m: 0.5}
  planner: {name: idwa}
vary:
  stack:
    MANOA-IDWA: {global_planner.name: manoa, planner.name: idwa}
    NOA-DWA: {global_planner.name: noa, planner.name: dwa}
    HHO-DWA: {global_planner.name: hho, planner.name: dwa}
    WOABAT-DWA: {global_planner.name: woabat, planner.name: dwa}
    FHO-DWA: {global_planner.name: fho, planner.name: dwa}
    SO-DWA: {global_planner.name: so, planner.name: dwa}
    MANOA+-IDWA+: {global_planner.name: manoa-plus, planner.name: idwa-plus}
    MANOA-IDWA+: {global_planner.name: manoa, planner.name: idwa-plus}
    MANOA+-IDWA: {global_planner.name: manoa-plus, planner.name: idwa}
    Theta*-IDWA+: {global_planner.name: theta, planner.name: idwa-plus}
    NOA-IDWA: {global_planner.name: noa, planner.name: idwa}
    MANOA-DWA: {global_planner.name: manoa, planner.name: dwa}
    MANOA+-IDWA+refine: {global_planner.name: manoa-plus, planner.name: idwa-plus, planner.window.refine: true}
  obstacles: {key: obstacles.count, values: [20, 40]}
  setting:
    near: {"robots[0].goal": [15.0, 15.0]}
    far: {"robots[0].goal": [21.0, 21.0]}
seeds:
  from: [obstacles, setting]
  names: labels
  set: [{obstacles.seed: [table4, obstacles]}, {"robots[0].global_seed": [table4, global]}]
