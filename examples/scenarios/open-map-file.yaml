# A map file (relative to this YAML file) instead of a generated map.
map: open-12.map
robots:
  - start: [1.5, 1.5, 0.785398]
    goal: [10.5, 10.5]
obstacles: {count: 4, radius_m: 0.3, speed_mps: 0.3, seed: 2}
planner: {name: idwa}
