# The paper's IDWA among 20 moving obstacles on a generated open 22 m × 22 m map (discs of 0.3 m at
# 0.2–0.4 m/s; Experiment 2 itself uses 0.35 m at 0.2–0.5 m/s, `manoa experiment table3`).
# Run: manoa simulate examples/scenarios/idwa-20.yaml [--seed N] [--json] [--trace run.jsonl] [--gif run.gif]
map:
  width: 22
  height: 22
  coverage: 0.0        # open map, as in Figure 4
  seed: 1
robots:
  - start: [1.5, 1.5, 0.785398]   # x, y (m), heading (rad)
    goal: [20.5, 20.5]
    max_speed_mps: 0.5
    radius_m: 0.3
obstacles:
  count: 20
  radius_m: 0.3
  speed_mps: [0.2, 0.4]
  seed: 7
planner:
  name: idwa
sim:
  dt_s: 0.1
  max_time_s: 300
