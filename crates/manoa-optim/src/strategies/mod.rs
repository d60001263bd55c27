//! Building blocks shared by algorithms: Lévy steps and the chaotic inertia weight.

pub mod inertia;
pub mod levy;
