//! Random maps with a target obstacle coverage that stay solvable.
