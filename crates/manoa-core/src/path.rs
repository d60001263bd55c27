//! Paths (polylines in world metres) and their metrics.
