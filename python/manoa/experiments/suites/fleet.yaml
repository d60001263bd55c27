# Suite `fleet`: the standard multi-robot scenes of the field — circle swaps of 4 to 64 robots, a doorway,
# corridors with bays, a four-way crossing, the Moving AI warehouse — each without and with moving obstacles, for
# four arms. `manoa experiment fleet` runs this file (its report is the package's, `fleet.py`; `--scenes a,b`
# runs a subset). The scenes are `manoa.experiments.fleet_scenes` (a test keeps this file's maps, robots and
# time limits equal to them); the maps are in `maps/`, the warehouse's in the Moving AI benchmark folder
# (`movingai:`; its rows say `skipped` where that folder is absent).
# Robots r = 0.3 m (the warehouse's keep a safety distance of 0.1 m: its 1 m aisles leave 0.2 m beside a robot);
# moving obstacles r = 0.25 m at 0.2–0.4 m/s, 1.5 m from every start and goal, 20 or, where the free space is
# small, one per 4 m² of it (`free_area_per_obstacle_m2`). The time limit: the longest start–goal distance at
# 0.1 m/s plus 60 s, at most 600 s.
# Arms, on Theta* guides (their lengths give the priorities): coordinated — ours, IDWA+ with prioritized planning
# in space–time (`coordination: {}`); reactive — IDWA+ with the paper's priority coordination; uncoordinated —
# IDWA+ alone; orca — ORCA (RVO2 via the optional `pyrvo`, `planner: {name: orca}`) towards the next node of the
# same guide, in the same world (its rows say `skipped` without pyrvo). The trial seed comes from the master seed,
# the scene, the obstacle setting and the trial — not the arm — so every arm meets the same moving obstacles.
name: fleet
description: "standard fleet scenes (circle swaps, doorway, corridors with bays, crossing, warehouse) with and
  without moving obstacles: coordinated, uncoordinated and ORCA"
runs: 5
scenario:
  map: maps/open-12m.yaml
  robots:
    - {start: [10.0, 6.0, 3.141593], goal: [2.0, 6.0], radius_m: 0.3}
  obstacles: {count: 0, radius_m: 0.25, speed_mps: [0.2, 0.4], seed: 0, min_spawn_distance_m: 1.5,
              free_area_per_obstacle_m2: 4}
  planner: {name: idwa-plus}
  global_planner: {name: theta}
  sim: {max_time_s: 140}
vary:
  scene:
    circle-4:
      map: maps/open-12m.yaml
      sim.max_time_s: 140
      robots:
        - {start: [10.0, 6.0, 3.141593], goal: [2.0, 6.0], radius_m: 0.3}
        - {start: [6.0, 10.0, -1.570796], goal: [6.0, 2.0], radius_m: 0.3}
        - {start: [2.0, 6.0, -0.0], goal: [10.0, 6.0], radius_m: 0.3}
        - {start: [6.0, 2.0, 1.570796], goal: [6.0, 10.0], radius_m: 0.3}
    circle-8:
      map: maps/open-12m.yaml
      sim.max_time_s: 140
      robots:
        - {start: [10.0, 6.0, 3.141593], goal: [2.0, 6.0], radius_m: 0.3}
        - {start: [8.828427, 8.828427, -2.356194], goal: [3.171573, 3.171573], radius_m: 0.3}
        - {start: [6.0, 10.0, -1.570796], goal: [6.0, 2.0], radius_m: 0.3}
        - {start: [3.171573, 8.828427, -0.785398], goal: [8.828427, 3.171573], radius_m: 0.3}
        - {start: [2.0, 6.0, -0.0], goal: [10.0, 6.0], radius_m: 0.3}
        - {start: [3.171573, 3.171573, 0.785398], goal: [8.828427, 8.828427], radius_m: 0.3}
        - {start: [6.0, 2.0, 1.570796], goal: [6.0, 10.0], radius_m: 0.3}
        - {start: [8.828427, 3.171573, 2.356194], goal: [3.171573, 8.828427], radius_m: 0.3}
    circle-16:
      map: maps/open-12m.yaml
      sim.max_time_s: 140
      robots:
        - {start: [10.0, 6.0, 3.141593], goal: [2.0, 6.0], radius_m: 0.3}
        - {start: [9.695518, 7.530734, -2.748894], goal: [2.304482, 4.469266], radius_m: 0.3}
        - {start: [8.828427, 8.828427, -2.356194], goal: [3.171573, 3.171573], radius_m: 0.3}
        - {start: [7.530734, 9.695518, -1.963495], goal: [4.469266, 2.304482], radius_m: 0.3}
        - {start: [6.0, 10.0, -1.570796], goal: [6.0, 2.0], radius_m: 0.3}
        - {start: [4.469266, 9.695518, -1.178097], goal: [7.530734, 2.304482], radius_m: 0.3}
        - {start: [3.171573, 8.828427, -0.785398], goal: [8.828427, 3.171573], radius_m: 0.3}
        - {start: [2.304482, 7.530734, -0.392699], goal: [9.695518, 4.469266], radius_m: 0.3}
        - {start: [2.0, 6.0, -0.0], goal: [10.0, 6.0], radius_m: 0.3}
        - {start: [2.304482, 4.469266, 0.392699], goal: [9.695518, 7.530734], radius_m: 0.3}
        - {start: [3.171573, 3.171573, 0.785398], goal: [8.828427, 8.828427], radius_m: 0.3}
        - {start: [4.469266, 2.304482, 1.178097], goal: [7.530734, 9.695518], radius_m: 0.3}
        - {start: [6.0, 2.0, 1.570796], goal: [6.0, 10.0], radius_m: 0.3}
        - {start: [7.530734, 2.304482, 1.963495], goal: [4.469266, 9.695518], radius_m: 0.3}
        - {start: [8.828427, 3.171573, 2.356194], goal: [3.171573, 8.828427], radius_m: 0.3}
        - {start: [9.695518, 4.469266, 2.748894], goal: [2.304482, 7.530734], radius_m: 0.3}
    circle-32:
      map: maps/open-13.5m.yaml
      sim.max_time_s: 152
      robots:
        - {start: [11.333662, 6.75, 3.141593], goal: [2.166338, 6.75], radius_m: 0.3}
        - {start: [11.245589, 7.644228, -2.945243], goal: [2.254411, 5.855772], radius_m: 0.3}
        - {start: [10.984752, 8.504092, -2.748894], goal: [2.515248, 4.995908], radius_m: 0.3}
        - {start: [10.561176, 9.296546, -2.552544], goal: [2.938824, 4.203454], radius_m: 0.3}
        - {start: [9.991139, 9.991139, -2.356194], goal: [3.508861, 3.508861], radius_m: 0.3}
        - {start: [9.296546, 10.561176, -2.159845], goal: [4.203454, 2.938824], radius_m: 0.3}
        - {start: [8.504092, 10.984752, -1.963495], goal: [4.995908, 2.515248], radius_m: 0.3}
        - {start: [7.644228, 11.245589, -1.767146], goal: [5.855772, 2.254411], radius_m: 0.3}
        - {start: [6.75, 11.333662, -1.570796], goal: [6.75, 2.166338], radius_m: 0.3}
        - {start: [5.855772, 11.245589, -1.374447], goal: [7.644228, 2.254411], radius_m: 0.3}
        - {start: [4.995908, 10.984752, -1.178097], goal: [8.504092, 2.515248], radius_m: 0.3}
        - {start: [4.203454, 10.561176, -0.981748], goal: [9.296546, 2.938824], radius_m: 0.3}
        - {start: [3.508861, 9.991139, -0.785398], goal: [9.991139, 3.508861], radius_m: 0.3}
        - {start: [2.938824, 9.296546, -0.589049], goal: [10.561176, 4.203454], radius_m: 0.3}
        - {start: [2.515248, 8.504092, -0.392699], goal: [10.984752, 4.995908], radius_m: 0.3}
        - {start: [2.254411, 7.644228, -0.19635], goal: [11.245589, 5.855772], radius_m: 0.3}
        - {start: [2.166338, 6.75, -0.0], goal: [11.333662, 6.75], radius_m: 0.3}
        - {start: [2.254411, 5.855772, 0.19635], goal: [11.245589, 7.644228], radius_m: 0.3}
        - {start: [2.515248, 4.995908, 0.392699], goal: [10.984752, 8.504092], radius_m: 0.3}
        - {start: [2.938824, 4.203454, 0.589049], goal: [10.561176, 9.296546], radius_m: 0.3}
        - {start: [3.508861, 3.508861, 0.785398], goal: [9.991139, 9.991139], radius_m: 0.3}
        - {start: [4.203454, 2.938824, 0.981748], goal: [9.296546, 10.561176], radius_m: 0.3}
        - {start: [4.995908, 2.515248, 1.178097], goal: [8.504092, 10.984752], radius_m: 0.3}
        - {start: [5.855772, 2.254411, 1.374447], goal: [7.644228, 11.245589], radius_m: 0.3}
        - {start: [6.75, 2.166338, 1.570796], goal: [6.75, 11.333662], radius_m: 0.3}
        - {start: [7.644228, 2.254411, 1.767146], goal: [5.855772, 11.245589], radius_m: 0.3}
        - {start: [8.504092, 2.515248, 1.963495], goal: [4.995908, 10.984752], radius_m: 0.3}
        - {start: [9.296546, 2.938824, 2.159845], goal: [4.203454, 10.561176], radius_m: 0.3}
        - {start: [9.991139, 3.508861, 2.356194], goal: [3.508861, 9.991139], radius_m: 0.3}
        - {start: [10.561176, 4.203454, 2.552544], goal: [2.938824, 9.296546], radius_m: 0.3}
        - {start: [10.984752, 4.995908, 2.748894], goal: [2.515248, 8.504092], radius_m: 0.3}
        - {start: [11.245589, 5.855772, 2.945243], goal: [2.254411, 7.644228], radius_m: 0.3}
    circle-64:
      map: maps/open-22.5m.yaml
      sim.max_time_s: 243
      robots:
        - {start: [20.417325, 11.25, 3.141593], goal: [2.082675, 11.25], radius_m: 0.3}
        - {start: [20.373182, 12.148555, -3.043418], goal: [2.126818, 10.351445], radius_m: 0.3}
        - {start: [20.241177, 13.038456, -2.945243], goal: [2.258823, 9.461544], radius_m: 0.3}
        - {start: [20.022583, 13.911134, -2.847068], goal: [2.477417, 8.588866], radius_m: 0.3}
        - {start: [19.719504, 14.758183, -2.748894], goal: [2.780496, 7.741817], radius_m: 0.3}
        - {start: [19.334859, 15.571447, -2.650719], goal: [3.165141, 6.928553], radius_m: 0.3}
        - {start: [18.872352, 16.343093, -2.552544], goal: [3.627648, 6.156907], radius_m: 0.3}
        - {start: [18.336438, 17.065689, -2.454369], goal: [4.163562, 5.434311], radius_m: 0.3}
        - {start: [17.732277, 17.732277, -2.356194], goal: [4.767723, 4.767723], radius_m: 0.3}
        - {start: [17.065689, 18.336438, -2.25802], goal: [5.434311, 4.163562], radius_m: 0.3}
        - {start: [16.343093, 18.872352, -2.159845], goal: [6.156907, 3.627648], radius_m: 0.3}
        - {start: [15.571447, 19.334859, -2.06167], goal: [6.928553, 3.165141], radius_m: 0.3}
        - {start: [14.758183, 19.719504, -1.963495], goal: [7.741817, 2.780496], radius_m: 0.3}
        - {start: [13.911134, 20.022583, -1.865321], goal: [8.588866, 2.477417], radius_m: 0.3}
        - {start: [13.038456, 20.241177, -1.767146], goal: [9.461544, 2.258823], radius_m: 0.3}
        - {start: [12.148555, 20.373182, -1.668971], goal: [10.351445, 2.126818], radius_m: 0.3}
        - {start: [11.25, 20.417325, -1.570796], goal: [11.25, 2.082675], radius_m: 0.3}
        - {start: [10.351445, 20.373182, -1.472622], goal: [12.148555, 2.126818], radius_m: 0.3}
        - {start: [9.461544, 20.241177, -1.374447], goal: [13.038456, 2.258823], radius_m: 0.3}
        - {start: [8.588866, 20.022583, -1.276272], goal: [13.911134, 2.477417], radius_m: 0.3}
        - {start: [7.741817, 19.719504, -1.178097], goal: [14.758183, 2.780496], radius_m: 0.3}
        - {start: [6.928553, 19.334859, -1.079922], goal: [15.571447, 3.165141], radius_m: 0.3}
        - {start: [6.156907, 18.872352, -0.981748], goal: [16.343093, 3.627648], radius_m: 0.3}
        - {start: [5.434311, 18.336438, -0.883573], goal: [17.065689, 4.163562], radius_m: 0.3}
        - {start: [4.767723, 17.732277, -0.785398], goal: [17.732277, 4.767723], radius_m: 0.3}
        - {start: [4.163562, 17.065689, -0.687223], goal: [18.336438, 5.434311], radius_m: 0.3}
        - {start: [3.627648, 16.343093, -0.589049], goal: [18.872352, 6.156907], radius_m: 0.3}
        - {start: [3.165141, 15.571447, -0.490874], goal: [19.334859, 6.928553], radius_m: 0.3}
        - {start: [2.780496, 14.758183, -0.392699], goal: [19.719504, 7.741817], radius_m: 0.3}
        - {start: [2.477417, 13.911134, -0.294524], goal: [20.022583, 8.588866], radius_m: 0.3}
        - {start: [2.258823, 13.038456, -0.19635], goal: [20.241177, 9.461544], radius_m: 0.3}
        - {start: [2.126818, 12.148555, -0.098175], goal: [20.373182, 10.351445], radius_m: 0.3}
        - {start: [2.082675, 11.25, -0.0], goal: [20.417325, 11.25], radius_m: 0.3}
        - {start: [2.126818, 10.351445, 0.098175], goal: [20.373182, 12.148555], radius_m: 0.3}
        - {start: [2.258823, 9.461544, 0.19635], goal: [20.241177, 13.038456], radius_m: 0.3}
        - {start: [2.477417, 8.588866, 0.294524], goal: [20.022583, 13.911134], radius_m: 0.3}
        - {start: [2.780496, 7.741817, 0.392699], goal: [19.719504, 14.758183], radius_m: 0.3}
        - {start: [3.165141, 6.928553, 0.490874], goal: [19.334859, 15.571447], radius_m: 0.3}
        - {start: [3.627648, 6.156907, 0.589049], goal: [18.872352, 16.343093], radius_m: 0.3}
        - {start: [4.163562, 5.434311, 0.687223], goal: [18.336438, 17.065689], radius_m: 0.3}
        - {start: [4.767723, 4.767723, 0.785398], goal: [17.732277, 17.732277], radius_m: 0.3}
        - {start: [5.434311, 4.163562, 0.883573], goal: [17.065689, 18.336438], radius_m: 0.3}
        - {start: [6.156907, 3.627648, 0.981748], goal: [16.343093, 18.872352], radius_m: 0.3}
        - {start: [6.928553, 3.165141, 1.079922], goal: [15.571447, 19.334859], radius_m: 0.3}
        - {start: [7.741817, 2.780496, 1.178097], goal: [14.758183, 19.719504], radius_m: 0.3}
        - {start: [8.588866, 2.477417, 1.276272], goal: [13.911134, 20.022583], radius_m: 0.3}
        - {start: [9.461544, 2.258823, 1.374447], goal: [13.038456, 20.241177], radius_m: 0.3}
        - {start: [10.351445, 2.126818, 1.472622], goal: [12.148555, 20.373182], radius_m: 0.3}
        - {start: [11.25, 2.082675, 1.570796], goal: [11.25, 20.417325], radius_m: 0.3}
        - {start: [12.148555, 2.126818, 1.668971], goal: [10.351445, 20.373182], radius_m: 0.3}
        - {start: [13.038456, 2.258823, 1.767146], goal: [9.461544, 20.241177], radius_m: 0.3}
        - {start: [13.911134, 2.477417, 1.865321], goal: [8.588866, 20.022583], radius_m: 0.3}
        - {start: [14.758183, 2.780496, 1.963495], goal: [7.741817, 19.719504], radius_m: 0.3}
        - {start: [15.571447, 3.165141, 2.06167], goal: [6.928553, 19.334859], radius_m: 0.3}
        - {start: [16.343093, 3.627648, 2.159845], goal: [6.156907, 18.872352], radius_m: 0.3}
        - {start: [17.065689, 4.163562, 2.25802], goal: [5.434311, 18.336438], radius_m: 0.3}
        - {start: [17.732277, 4.767723, 2.356194], goal: [4.767723, 17.732277], radius_m: 0.3}
        - {start: [18.336438, 5.434311, 2.454369], goal: [4.163562, 17.065689], radius_m: 0.3}
        - {start: [18.872352, 6.156907, 2.552544], goal: [3.627648, 16.343093], radius_m: 0.3}
        - {start: [19.334859, 6.928553, 2.650719], goal: [3.165141, 15.571447], radius_m: 0.3}
        - {start: [19.719504, 7.741817, 2.748894], goal: [2.780496, 14.758183], radius_m: 0.3}
        - {start: [20.022583, 8.588866, 2.847068], goal: [2.477417, 13.911134], radius_m: 0.3}
        - {start: [20.241177, 9.461544, 2.945243], goal: [2.258823, 13.038456], radius_m: 0.3}
        - {start: [20.373182, 10.351445, 3.043418], goal: [2.126818, 12.148555], radius_m: 0.3}
    doorway:
      map: maps/doorway.yaml
      sim.max_time_s: 140
      robots:
        - {start: [2.0, 2.5, 0.0], goal: [10.0, 2.5], radius_m: 0.3}
        - {start: [2.0, 3.5, 0.0], goal: [10.0, 3.5], radius_m: 0.3}
        - {start: [2.0, 4.5, 0.0], goal: [10.0, 4.5], radius_m: 0.3}
        - {start: [2.0, 5.5, 0.0], goal: [10.0, 5.5], radius_m: 0.3}
        - {start: [10.0, 2.5, 3.141593], goal: [2.0, 2.5], radius_m: 0.3}
        - {start: [10.0, 3.5, 3.141593], goal: [2.0, 3.5], radius_m: 0.3}
        - {start: [10.0, 4.5, 3.141593], goal: [2.0, 4.5], radius_m: 0.3}
        - {start: [10.0, 5.5, 3.141593], goal: [2.0, 5.5], radius_m: 0.3}
    corridor-bay:
      map: maps/corridor-bay.yaml
      sim.max_time_s: 160
      robots:
        - {start: [1.0, 1.7, 0.0], goal: [11.0, 1.7], radius_m: 0.3}
        - {start: [11.0, 1.7, 3.141593], goal: [1.0, 1.7], radius_m: 0.3}
    corridor-2bays:
      map: maps/corridor-2bays.yaml
      sim.max_time_s: 205
      robots:
        - {start: [1.0, 1.7, 0.0], goal: [15.5, 1.7], radius_m: 0.3}
        - {start: [2.5, 1.7, 0.0], goal: [17.0, 1.7], radius_m: 0.3}
        - {start: [17.0, 1.7, 3.141593], goal: [2.5, 1.7], radius_m: 0.3}
        - {start: [15.5, 1.7, 3.141593], goal: [1.0, 1.7], radius_m: 0.3}
    crossing:
      map: maps/crossing.yaml
      sim.max_time_s: 200
      robots:
        - {start: [8.0, 1.0, 1.570796], goal: [8.0, 15.0], radius_m: 0.3}
        - {start: [15.0, 8.0, 3.141593], goal: [1.0, 8.0], radius_m: 0.3}
        - {start: [8.0, 15.0, -1.570796], goal: [8.0, 1.0], radius_m: 0.3}
        - {start: [1.0, 8.0, 0.0], goal: [15.0, 8.0], radius_m: 0.3}
    warehouse-8:
      map: movingai:warehouse-10-20-10-2-1.map
      sim.max_time_s: 600.0
      robots:
        - {start: [69.5, 23.5, 0.380506], goal: [139.5, 51.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [57.5, 55.5, -0.321751], goal: [147.5, 25.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [120.5, 19.5, 3.029166], goal: [58.5, 26.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [150.5, 23.5, 3.01462], goal: [9.5, 41.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [80.5, 8.5, 0.162926], goal: [153.5, 20.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [24.5, 1.5, 0.463648], goal: [140.5, 59.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [106.5, 13.5, -3.026716], goal: [80.5, 10.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [81.5, 52.5, -2.437647], goal: [28.5, 7.5], radius_m: 0.3, safety_distance_m: 0.1}
    warehouse-16:
      map: movingai:warehouse-10-20-10-2-1.map
      sim.max_time_s: 600.0
      robots:
        - {start: [69.5, 23.5, 0.380506], goal: [139.5, 51.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [57.5, 55.5, -0.321751], goal: [147.5, 25.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [120.5, 19.5, 3.029166], goal: [58.5, 26.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [150.5, 23.5, 3.01462], goal: [9.5, 41.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [80.5, 8.5, 0.162926], goal: [153.5, 20.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [24.5, 1.5, 0.463648], goal: [140.5, 59.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [106.5, 13.5, -3.026716], goal: [80.5, 10.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [81.5, 52.5, -2.437647], goal: [28.5, 7.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [13.5, 13.5, 0.270153], goal: [143.5, 49.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [5.5, 1.5, 0.154172], goal: [153.5, 24.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [141.5, 33.5, 2.979104], goal: [80.5, 43.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [94.5, 58.5, -1.852029], goal: [81.5, 13.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [14.5, 44.5, -0.312272], goal: [141.5, 3.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [79.5, 1.5, 1.454655], goal: [86.5, 61.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [16.5, 17.5, 1.523213], goal: [17.5, 38.5], radius_m: 0.3, safety_distance_m: 0.1}
        - {start: [42.5, 37.5, -0.68573], goal: [75.5, 10.5], radius_m: 0.3, safety_distance_m: 0.1}
  obstacles:
    "0": {obstacles.count: 0}
    "20": {obstacles.count: 20}
  arm:
    coordinated: {coordination: {}}
    reactive: {coordination: {mode: reactive}}
    uncoordinated: {coordination: null}
    orca: {planner.name: orca, coordination: null}
seeds:
  from: [scene, obstacles]
  names: labels
  set: [obstacles.seed]
