//! Initial populations: the [`Initializer`] trait, [`UniformInit`] (paper Eq. 19) and
//! [`ExplicitInit`] (positions given by the caller).

use crate::error::OptimError;
use crate::problem::Bounds;
use crate::random::Random;

/// Produces initial positions. Public so other crates (the path planner's grid insertion)
/// provide their own.
///
/// It may return fewer than `n` positions (for example when a constructive heuristic fails
/// for some agents): [`crate::minimize()`] fills the rest with [`UniformInit`] draws. Returning
/// more than `n` is allowed; the extra positions are ignored. Positions must have
/// `bounds.dim()` finite coordinates; they are repaired by the problem before evaluation.
pub trait Initializer {
    /// Up to `n` positions inside `bounds`.
    fn positions(
        &self,
        bounds: &Bounds,
        n: usize,
        rng: &mut dyn Random,
    ) -> Result<Vec<Vec<f64>>, OptimError>;
}

/// Uniform initialization, paper Eq. 19: `X_ij = (U_j − L_j)·RM + L_j`, RM ~ U(0, 1), drawn
/// agent by agent, dimension by dimension.
///
/// ```
/// use manoa_optim::{Bounds, Initializer, UniformInit, rng_from_seed};
/// let b = Bounds::uniform(2, -1.0, 1.0).unwrap();
/// let xs = UniformInit.positions(&b, 3, &mut rng_from_seed(0)).unwrap();
/// assert_eq!(xs.len(), 3);
/// assert!(xs.iter().all(|x| b.contains(x)));
/// ```
#[derive(Debug, Clone, Copy, Default)]
pub struct UniformInit;

impl UniformInit {
    /// One uniform position (Eq. 19).
    pub fn draw(bounds: &Bounds, rng: &mut dyn Random) -> Vec<f64> {
        (0..bounds.dim())
            .map(|j| bounds.low()[j] + rng.uniform() * bounds.width(j))
            .collect()
    }
}

impl Initializer for UniformInit {
    fn positions(
        &self,
        bounds: &Bounds,
        n: usize,
        rng: &mut dyn Random,
    ) -> Result<Vec<Vec<f64>>, OptimError> {
        Ok((0..n).map(|_| Self::draw(bounds, rng)).collect())
    }
}

/// Initial positions passed explicitly (for example from Python, or a warm start). Fewer
/// than the population size are completed uniformly by [`crate::minimize()`].
///
/// ```
/// use manoa_optim::{Bounds, ExplicitInit, Initializer, rng_from_seed};
/// let b = Bounds::uniform(1, 0.0, 1.0).unwrap();
/// let init = ExplicitInit(vec![vec![0.5]]);
/// assert_eq!(init.positions(&b, 4, &mut rng_from_seed(0)).unwrap(), vec![vec![0.5]]);
/// ```
#[derive(Debug, Clone, Default)]
pub struct ExplicitInit(pub Vec<Vec<f64>>);

impl Initializer for ExplicitInit {
    fn positions(
        &self,
        _bounds: &Bounds,
        n: usize,
        _rng: &mut dyn Random,
    ) -> Result<Vec<Vec<f64>>, OptimError> {
        Ok(self.0.iter().take(n).cloned().collect())
    }
}
