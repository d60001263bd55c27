//! The contract every registered algorithm honours: determinism, exact FE budget, NaN never
//! wins, clean errors.

use std::collections::BTreeMap;

use manoa_optim::{
    Bounds, EvalError, Evaluation, ExplicitInit, OptimError, Problem, StopReason, Termination,
    UniformInit, functions, minimize, registry,
};

fn params(pairs: &[(&str, f64)]) -> BTreeMap<String, f64> {
    pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
}

#[test]
fn same_seed_gives_identical_run_and_different_seeds_differ() {
    let f = functions::by_name("shifted_rotated_rastrigin", 5, 11).unwrap();
    for name in registry::ALGORITHMS {
        let run = |seed| {
            let mut o = registry::optimizer(name, &params(&[("pop_size", 10.0)])).unwrap();
            minimize(
                &f,
                &mut *o,
                &UniformInit,
                &Termination::evaluations(777),
                seed,
            )
            .unwrap()
        };
        let (a, b, c) = (run(3), run(3), run(4));
        assert_eq!(a, b, "{name}");
        assert_ne!(a.best_x, c.best_x, "{name}");
        assert_eq!(a.seed, Some(3));
        assert!(!a.algorithm.is_empty());
    }
}

#[test]
fn budget_is_respected_exactly() {
    let f = functions::by_name("shifted_sphere", 3, 1).unwrap();
    for name in registry::ALGORITHMS {
        for pop in [1.0, 2.0, 3.0, 7.0, 13.0] {
            if pop < 2.0 && *name == "so" {
                continue;
            }
            for budget in [1u64, 2, 5, 13, 101, 257] {
                let mut o = registry::optimizer(name, &params(&[("pop_size", pop)])).unwrap();
                let t = Termination::evaluations(budget);
                let run = minimize(&f, &mut *o, &UniformInit, &t, 5).unwrap();
                assert_eq!(run.nfev, budget, "{name} pop {pop} budget {budget}");
                assert_eq!(run.stop, StopReason::Budget);
                let last = run.history.improvements.last().unwrap();
                assert!(last.fes <= budget && last.cost == run.best.cost);
                assert!(run.history.passes.iter().all(|p| p.fes <= budget));
            }
        }
    }
}

#[test]
fn max_iterations_and_target_stop_early() {
    let f = functions::by_name("shifted_sphere", 3, 1).unwrap();
    for name in registry::ALGORITHMS {
        let mut o = registry::optimizer(name, &params(&[("pop_size", 6.0)])).unwrap();
        let t = Termination::evaluations(100_000).with_max_iterations(4);
        let run = minimize(&f, &mut *o, &UniformInit, &t, 5).unwrap();
        assert_eq!(run.stop, StopReason::MaxIterations, "{name}");
        assert_eq!(run.iterations, 4);
        assert_eq!(run.history.passes.len(), 5);

        let t = Termination::evaluations(100_000).with_target_cost(1e4);
        let run = minimize(&f, &mut *o, &UniformInit, &t, 5).unwrap();
        assert_eq!(run.stop, StopReason::Target, "{name}");
        assert!(run.best.cost <= 1e4);
        assert_eq!(run.history.improvements.last().unwrap().fes, run.nfev);
    }
}

/// Sphere that returns NaN on half of the space.
struct HalfNan(Bounds);
impl Problem for HalfNan {
    fn bounds(&self) -> &Bounds {
        &self.0
    }
    fn evaluate(&self, x: &[f64]) -> Evaluation {
        if x[0] < 0.0 {
            Evaluation::feasible(f64::NAN)
        } else {
            Evaluation::feasible(x.iter().map(|v| v * v).sum())
        }
    }
}

#[test]
fn nan_costs_never_win() {
    let p = HalfNan(Bounds::uniform(3, -10.0, 10.0).unwrap());
    for name in registry::ALGORITHMS {
        let mut o = registry::optimizer(name, &params(&[("pop_size", 8.0)])).unwrap();
        let run = minimize(&p, &mut *o, &UniformInit, &Termination::evaluations(500), 2).unwrap();
        assert!(run.best.cost.is_finite(), "{name}");
        assert!(run.best_x[0] >= 0.0);
        assert!(run.history.improvements.iter().all(|r| !r.cost.is_nan()));
    }
}

struct Failing(Bounds);
impl Problem for Failing {
    fn bounds(&self) -> &Bounds {
        &self.0
    }
    fn evaluate(&self, _: &[f64]) -> Evaluation {
        unreachable!()
    }
    fn try_evaluate(&self, x: &[f64]) -> Result<Evaluation, EvalError> {
        if x[0] > 5.0 {
            Err(EvalError::new("callable raised"))
        } else {
            Ok(Evaluation::feasible(x[0]))
        }
    }
}

#[test]
fn evaluation_errors_abort_cleanly() {
    let p = Failing(Bounds::uniform(2, -10.0, 10.0).unwrap());
    for name in registry::ALGORITHMS {
        let mut o = registry::optimizer(name, &params(&[("pop_size", 5.0)])).unwrap();
        let e = minimize(
            &p,
            &mut *o,
            &UniformInit,
            &Termination::evaluations(10_000),
            1,
        );
        assert!(
            matches!(e, Err(OptimError::Evaluation { .. })),
            "{name}: {e:?}"
        );
    }
}

#[test]
fn invalid_inputs_are_typed_errors() {
    assert!(matches!(
        Bounds::new(vec![], vec![]),
        Err(OptimError::EmptyBounds)
    ));
    assert!(matches!(
        Bounds::new(vec![0.0, f64::NAN], vec![1.0, 1.0]),
        Err(OptimError::NonFiniteBound { dim: 1, .. })
    ));
    assert!(matches!(
        Bounds::new(vec![0.0, 2.0], vec![1.0, 1.0]),
        Err(OptimError::EmptyInterval { dim: 1, .. })
    ));
    assert!(matches!(
        Bounds::new(vec![0.0], vec![1.0, 1.0]),
        Err(OptimError::BoundsLengthMismatch { .. })
    ));
    for name in registry::ALGORITHMS {
        let e = registry::optimizer(name, &params(&[("no_such", 1.0)]))
            .err()
            .unwrap();
        assert!(e.to_string().contains("no_such"), "{e}");
        let e = registry::optimizer(name, &params(&[("pop_size", 0.5)]))
            .err()
            .unwrap();
        assert!(matches!(e, OptimError::InvalidParameter { .. }), "{name}");
    }
    assert!(registry::optimizer("nope", &BTreeMap::new()).is_err());
    let f = functions::by_name("sphere", 2, 0).unwrap();
    let mut o = registry::optimizer("noa", &BTreeMap::new()).unwrap();
    let bad = ExplicitInit(vec![vec![1.0]]);
    assert!(matches!(
        minimize(&f, &mut *o, &bad, &Termination::evaluations(10), 0),
        Err(OptimError::DimensionMismatch {
            index: 0,
            got: 1,
            expected: 2
        })
    ));
    assert!(minimize(&f, &mut *o, &UniformInit, &Termination::evaluations(0), 0).is_err());
}

#[test]
fn explicit_initial_positions_are_used_and_completed() {
    let f = functions::by_name("sphere", 2, 0).unwrap();
    let mut o = registry::optimizer("noa", &params(&[("pop_size", 4.0)])).unwrap();
    let init = ExplicitInit(vec![vec![0.0, 0.0]]);
    let run = minimize(&f, &mut *o, &init, &Termination::evaluations(4), 0).unwrap();
    assert_eq!(run.best.cost, 0.0);
    assert_eq!(run.history.improvements[0].fes, 1);
    assert_eq!(run.nfev, 4);
}
