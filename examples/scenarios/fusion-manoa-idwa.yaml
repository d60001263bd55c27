# The fusion (MANOA-IDWA, paper Figure 2): MANOA plans on the static map, and IDWA follows the key
# nodes of its path among 15 moving obstacles. Without `global_planner`, a robot follows the straight
# line to its goal (or its own `guide`). Two robots; each plans its own global path.
map: {width: 11, height: 11, coverage: 0.3, seed: 4, resolution_m: 2.0}
robots:
  - start: [1.0, 1.0, 0.785]
    goal: [21.0, 21.0]
  - start: [1.0, 21.0, -0.785]
    goal: [21.0, 1.0]
global_planner:
  name: manoa            # or noa, hho, woabat, fho, so, astar, theta, shortcut, optimal
  seed: 0
  options: {population: 30, fe_budget: 2000}
obstacles: {count: 15, radius_m: 0.35, speed_mps: [0.2, 0.5], seed: 3}
planner: {name: idwa}
