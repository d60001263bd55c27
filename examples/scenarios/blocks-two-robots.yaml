# Two robots crossing on a generated map with random 1–3-cell blocks (5 % coverage); 10 moving obstacles.
# A map file may stand instead, relative to this file: see open-map-file.yaml (`map: open-12.map`).
map: {width: 24, height: 16, coverage: 0.05, seed: 5}
robots:
  - start: [1.5, 1.5, 0.0]
    goal: [22.5, 14.5]
  - start: [1.5, 14.5, 0.0]
    goal: [22.5, 1.5]
    radius_m: 0.25
obstacles: {count: 10, radius_m: 0.3, speed_mps: [0.1, 0.3], seed: 3}
planner:
  name: idwa
  weights: {danger_zone: 3.0}
