//! Simulation: moving obstacles, robots, the fixed-dt episode loop, metrics and traces.
