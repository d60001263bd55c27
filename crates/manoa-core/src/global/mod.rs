//! Global planners on grid maps behind one [`GlobalPlanner`] trait (to be filled).
