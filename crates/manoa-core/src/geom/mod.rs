//! Exact geometry on grid maps under the no-squeezing rule.
