//! Local planning: the unicycle robot, the dynamic window, rollouts and critics (DWA, IDWA).
