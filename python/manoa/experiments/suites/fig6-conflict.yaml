# Suite `fig6-conflict`: Experiment 4 where coordination can show (ours) — robots whose paths really conflict.
# `manoa experiment fig6-conflict` runs this file (its report is the package's, `fig6_conflict.py`).
# The paper's Experiment 4 scene (suite `fig6`) is kept as it is; there every first contact is with a moving
# obstacle and none is between robots, so it cannot show what coordination does. Here (`maps/rooms.yaml`, the
# scene `rooms-N` of `manoa.experiments.fleet_scenes`, which a test keeps equal to this map) a 22 m × 22 m map
# at 0.2 m is split by a 2 m thick cross wall into four rooms joined by 1.2 m passages, 2 m long: two robots of
# r = 0.3 m cannot pass each other in one. 4 robots, one in each room's outer corner, or 8 (a second 3 m along
# its wall) each cross to the diagonally opposite room through two passages that robots use both ways; without
# and among 20 moving obstacles (r = 0.25 m, 0.2–0.4 m/s, 1.5 m from every start and goal; they do not yield).
# Arms, all IDWA+ on Theta* guides: coordinated — prioritized planning in space–time (`coordination: {}`);
# reactive — the paper's priority coordination (`{mode: reactive}`); uncoordinated — none.
# The time limit: the longest start–goal distance at 0.1 m/s plus 60 s. The trial seed comes from the master
# seed, the scene, the obstacle count and the trial, so every arm of a trial meets the same moving obstacles.
name: fig6-conflict
description: "Experiment 4 where coordination can show: four rooms joined by 1.2 m passages, 4 and 8 robots,
  coordinated against reactive and uncoordinated"
runs: 10
scenario:
  map: maps/rooms.yaml
  robots:
    - {start: [2.0, 2.0, 0.785398], goal: [20.0, 20.0], radius_m: 0.3}
  obstacles: {count: 0, radius_m: 0.25, speed_mps: [0.2, 0.4], seed: 0, min_spawn_distance_m: 1.5}
  planner: {name: idwa-plus}
  global_planner: {name: theta}
  sim: {max_time_s: 315}
vary:
  scene:
    rooms-4:
      robots:
        - {start: [2.0, 2.0, 0.785398], goal: [20.0, 20.0], radius_m: 0.3}
        - {start: [20.0, 2.0, 2.356194], goal: [2.0, 20.0], radius_m: 0.3}
        - {start: [20.0, 20.0, -2.356194], goal: [2.0, 2.0], radius_m: 0.3}
        - {start: [2.0, 20.0, -0.785398], goal: [20.0, 2.0], radius_m: 0.3}
    rooms-8:
      robots:
        - {start: [2.0, 2.0, 0.785398], goal: [20.0, 20.0], radius_m: 0.3}
        - {start: [20.0, 2.0, 2.356194], goal: [2.0, 20.0], radius_m: 0.3}
        - {start: [20.0, 20.0, -2.356194], goal: [2.0, 2.0], radius_m: 0.3}
        - {start: [2.0, 20.0, -0.785398], goal: [20.0, 2.0], radius_m: 0.3}
        - {start: [5.0, 2.0, 0.982794], goal: [17.0, 20.0], radius_m: 0.3}
        - {start: [20.0, 5.0, 2.55359], goal: [2.0, 17.0], radius_m: 0.3}
        - {start: [17.0, 20.0, -2.158799], goal: [5.0, 2.0], radius_m: 0.3}
        - {start: [2.0, 17.0, -0.588003], goal: [20.0, 5.0], radius_m: 0.3}
  obstacles: {key: obstacles.count, values: [0, 20]}
  arm:
    coordinated: {coordination: {}}
    reactive: {coordination: {mode: reactive}}
    uncoordinated: {coordination: null}
seeds:
  from: [scene, obstacles]
  names: labels
  set: [obstacles.seed]
