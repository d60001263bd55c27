//! The evaluator's bound-and-prune ([`Critic::score_bounds`]): a critic that leaves entries as
//! bounds gives the same outcome (winner, ties included, admissible count, rejections) and the
//! same column scales as the same critic exact, with its own scales and with given ones.

use manoa_core::GridMap;
use manoa_core::local::critics::{Critic, Score};
use manoa_core::local::{
    Evaluator, LocalContext, Normalization, Prediction, RobotLimits, RobotState, Rollouts,
};
use manoa_core::{Rng, rng_from_seed};
use rand::{Rng as _, RngExt};

/// A critic of given values (`None`: illegal); with `bounds`, most entries come back as random
/// bounds around their value, the smallest lower bound the column's exact minimum.
struct Table {
    name: &'static str,
    values: Vec<Option<f64>>,
    floor: f64,
    bounds: bool,
    seed: u64,
}

impl Critic for Table {
    fn name(&self) -> &'static str {
        self.name
    }

    fn is_gate(&self) -> bool {
        true
    }

    fn min_span(&self) -> f64 {
        self.floor
    }

    fn score(&self, _: &LocalContext<'_>, out: &mut [Score]) {
        for (o, v) in out.iter_mut().zip(&self.values) {
            *o = v.map_or(Score::Illegal("table"), Score::Value);
        }
    }

    fn score_bounds(&self, ctx: &LocalContext<'_>, out: &mut [Score], upper: &mut [f64]) -> bool {
        if !self.bounds {
            self.score(ctx, out);
            return false;
        }
        let mut rng = rng_from_seed(self.seed);
        let lo = (self.values.iter().flatten()).fold(f64::INFINITY, |a, &v| a.min(v));
        for ((o, u), v) in out.iter_mut().zip(upper.iter_mut()).zip(&self.values) {
            *o = match *v {
                None => Score::Illegal("table"),
                Some(v) if rng.random_bool(0.3) => {
                    *u = v;
                    Score::Value(v)
                }
                Some(v) => {
                    // (either bound may be the value itself: a total equal to the best from
                    // its upper bound, with its lower bound below)
                    let wide = |rng: &mut Rng| {
                        if rng.random_bool(0.3) {
                            0.0
                        } else {
                            rng.random_range(0.0..0.6)
                        }
                    };
                    *u = v + wide(&mut rng);
                    Score::Value((v - wide(&mut rng)).max(lo))
                }
            };
        }
        true
    }

    fn rescore(&self, _: &LocalContext<'_>, c: usize, out: &mut [Score]) {
        out[c] = Score::Value(self.values[c].expect("an admissible entry"));
    }
}

#[test]
fn bounds_give_the_outcome_and_scales_of_exact_values() {
    let map = GridMap::new(20, 20, 1.0).unwrap();
    let state = RobotState::at_rest(5.0, 5.0, 0.0);
    let prediction = Prediction::default();
    let mut rng = rng_from_seed(7);
    let mut bounded_rows = 0;
    for trial in 0..600 {
        let n = rng.random_range(1..40);
        let cmds: Vec<(f64, f64)> = (0..n).map(|k| (0.01 * k as f64, 0.0)).collect();
        let mut rollouts = Rollouts::default();
        rollouts.generate(&state, &cmds, 10, 0.1);
        let ctx = LocalContext {
            map: &map,
            state,
            limits: RobotLimits::default(),
            interim_start_m: [5.0, 5.0],
            interim_goal_m: [10.0, 5.0],
            obstacles: &[],
            prediction: &prediction,
            rollouts: &rollouts,
        };
        // values on a coarse grid (ties in the totals), some illegal; the second critic's too
        // in some trials (then the first column's own admissible rows are not the evaluator's)
        let column = |illegal: f64, rng: &mut Rng| -> Vec<Option<f64>> {
            (0..n)
                .map(|_| {
                    (!rng.random_bool(illegal)).then(|| 0.5 * rng.random_range(0..4) as f64 - 0.5)
                })
                .collect()
        };
        let a = column(0.2, &mut rng);
        let b = column(if trial % 4 == 0 { 0.1 } else { 0.0 }, &mut rng);
        let c = column(0.0, &mut rng);
        let floor = [0.0, 2.0, 10.0][trial % 3];
        let (wa, wb, wc) = (rng.random_range(0.1..3.0), 1.0, rng.random_range(0.0..2.0));
        let seed = rng.next_u64();
        let build = |bounds: bool| {
            let table = |name, values: &Vec<Option<f64>>, floor| Table {
                name,
                values: values.clone(),
                floor,
                bounds,
                seed,
            };
            Evaluator::new(Normalization::MinMax)
                .with(Box::new(table("a", &a, floor)), wa)
                .with(Box::new(table("b", &b, 0.0)), wb)
                .with(Box::new(table("c", &c, 0.0)), wc)
        };
        let (mut exact, mut bounded) = (build(false), build(true));
        let (e, o) = (exact.evaluate(&ctx, false), bounded.evaluate(&ctx, false));
        assert_eq!(o, e, "trial {trial}");
        assert_eq!(bounded.scales(), exact.scales(), "trial {trial}");
        // a later stage: the scales given
        let scales = exact.scales().to_vec();
        let e2 = exact.evaluate_scaled(&ctx, false, Some(&scales));
        let o2 = bounded.evaluate_scaled(&ctx, false, Some(&scales));
        assert_eq!(o2, e2, "trial {trial} (given scales)");
        bounded_rows += a.iter().flatten().count();
    }
    assert!(bounded_rows > 1000);
}

/// The clearance gate's bounds ([`Critic::score_bounds`], IDWA+'s gate) against its exact scores
/// on random crowds: the same verdicts and `threatened`, each value within its bounds, the
/// smallest lower bound the column's minimum, and [`Critic::rescore`] the exact value.
#[test]
fn the_clearance_gates_bounds_hold_its_exact_scores() {
    use manoa_core::local::critics::ClearanceCritic;
    use manoa_core::local::{ObstacleView, PlannerKind, Predict};
    let map = GridMap::new(20, 20, 1.0).unwrap();
    let mut rng = rng_from_seed(3);
    let mut clipped = 0;
    for trial in 0..300 {
        let state = RobotState {
            v_mps: rng.random_range(0.0..0.5),
            ..RobotState::at_rest(10.0, 10.0, rng.random_range(-3.0..3.0))
        };
        let cmds: Vec<(f64, f64)> = (0..rng.random_range(1..60))
            .map(|_| (rng.random_range(0.0..0.5), rng.random_range(-0.6..0.6)))
            .collect();
        let mut rollouts = Rollouts::default();
        rollouts.generate(&state, &cmds, 30, 0.1);
        let obstacles: Vec<ObstacleView> = (0..rng.random_range(0..12))
            .map(|_| ObstacleView {
                x_m: rng.random_range(6.0..14.0),
                y_m: rng.random_range(6.0..14.0),
                vx_mps: rng.random_range(-0.5..0.5),
                vy_mps: rng.random_range(-0.5..0.5),
                radius_m: 0.3,
            })
            .collect();
        let prediction = Prediction::new(&map, &obstacles, Predict::ConstantVelocity, 50, 0.1);
        let ctx = LocalContext {
            map: &map,
            state,
            limits: RobotLimits::default(),
            interim_start_m: [10.0, 10.0],
            interim_goal_m: [15.0, 10.0],
            obstacles: &obstacles,
            prediction: &prediction,
            rollouts: &rollouts,
        };
        let mut gate = ClearanceCritic::with_gate(&PlannerKind::IdwaPlus.gate(), 2.0);
        for refined in [false, true] {
            if refined {
                gate.prepare_refined(&ctx);
            } else {
                gate.prepare(&ctx);
            }
            let n = cmds.len();
            let mut exact = vec![Score::Value(0.0); n];
            gate.score(&ctx, &mut exact);
            let threatened = gate.threatened();
            let (mut out, mut upper) = (vec![Score::Value(0.0); n], vec![0.0; n]);
            assert!(gate.score_bounds(&ctx, &mut out, &mut upper));
            assert_eq!(gate.threatened(), threatened, "trial {trial}");
            let min =
                |s: &[Score]| (s.iter().filter_map(|s| s.value())).fold(f64::INFINITY, f64::min);
            if !refined {
                assert_eq!(min(&out), min(&exact), "trial {trial}");
            }
            for c in 0..n {
                match (out[c], exact[c]) {
                    (Score::Value(lo), Score::Value(x)) => {
                        assert!(lo <= x && x <= upper[c], "trial {trial} rollout {c}");
                        clipped += usize::from(lo != upper[c]);
                        let mut again = out.clone();
                        gate.rescore(&ctx, c, &mut again);
                        assert_eq!(again[c], exact[c], "trial {trial} rollout {c}");
                    }
                    (o, e) => assert_eq!(o, e, "trial {trial} rollout {c}"),
                }
            }
        }
    }
    assert!(clipped > 500, "{clipped}");
}
