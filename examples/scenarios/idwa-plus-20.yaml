# IDWA+ (ours: IDWA + the clearance gate, constant-velocity prediction) among 20 moving obstacles on a
# generated open 22 m × 22 m map; idwa-20.yaml is the same scene with the paper's IDWA.
# Run: manoa simulate examples/scenarios/idwa-plus-20.yaml [--seed N] [--json] [--trace run.jsonl] [--gif run.gif]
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
  name: idwa-plus
sim:
  dt_s: 0.1
  max_time_s: 300
