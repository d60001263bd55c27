//! HHO, WOABAT, FHO and SO update rules against hand-computed values (D = 2, N = 3, scripted
//! random stream). The agents are (1, 2) cost 5, (3, −1) cost 10, (−2, 0) cost 4 (sphere).

mod common;

use common::{Recorder, agents3, close};
use manoa_optim::algorithms::fho::{Fho, FhoConfig};
use manoa_optim::algorithms::hho::{Hho, HhoConfig};
use manoa_optim::algorithms::so::{So, SoConfig};
use manoa_optim::algorithms::woabat::{WoaBat, WoaBatConfig};
use manoa_optim::strategies::levy::Levy;
use manoa_optim::{Context, Optimizer, Scripted, Stop};

fn assert_points(got: &[Vec<f64>], want: &[[f64; 2]]) {
    assert_eq!(got.len(), want.len(), "{got:?}");
    for (g, w) in got.iter().zip(want) {
        assert!(close(g[0], w[0]) && close(g[1], w[1]), "{g:?} vs {w:?}");
    }
}

#[test]
fn hho_soft_besiege_hard_besiege_and_rapid_dive() {
    let rec = Recorder::new(2);
    let sigma = Levy::new(1.5, 1.0).sigma_u();
    let mut rng = Scripted::new()
        .uniforms(&[
            0.9, 0.7, 0.25, // hawk 0: E = 0.8, r ≥ ½ → soft besiege (Eq. 4), J = 1.5
            0.5, 0.7, // hawk 1: E = 0 → hard besiege (Eq. 6)
            0.25, 0.2, 0.5, 0.5,
            0.5, // hawk 2: E = −0.5, r < ½ → soft rapid dive, J = 1, S = ½
        ])
        .normals(&[1.0, 1.0, -1.0, 1.0]);
    let mut ctx = Context::new(&rec, &mut rng, 6, None); // t/T = ½ → E1 = 1
    let agents = agents3(&mut ctx, &rec);
    let mut hho = Hho::new(HhoConfig {
        pop_size: 3,
        ..HhoConfig::original()
    });
    hho.init(agents, &mut ctx).unwrap();
    assert_eq!(hho.step(&mut ctx), Err(Stop::Budget));
    let z = [-2.0 + 0.5 * sigma, -0.5 * sigma];
    // Y of the dive equals the rabbit (cost 4, not better) → Z (Eq. 8), then the deferred
    // evaluation of hawk 0's soft-besiege move: (X_r − X) − E·|J·X_r − X| = (−6.2, −3.6).
    assert_points(&rec.points(), &[[-2.0, 0.0], z, [-6.2, -3.6]]);
    assert_eq!(hho.population()[1].x, vec![-2.0, 0.0]); // hard besiege with E = 0
    assert!(close(hho.population()[2].x[0], z[0])); // Z accepted (better than 4)
    drop(ctx);
    assert!(rng.is_exhausted());
}

#[test]
fn woabat_spiral_and_bat_moves() {
    let rec = Recorder::new(2);
    let mut rng = Scripted::new().uniforms(&[
        0.5, 0.7, 0.75, // agent 0: A = 0, p ≥ ½ → spiral with l = ½
        0.5, 0.2, 0.25,
        0.3, // agent 1: A = 0, p < ½ → BAT toward X*, f = ½, no local walk
        0.5, 0.7, 0.75, // agent 2: spiral, evaluation refused
    ]);
    let mut ctx = Context::new(&rec, &mut rng, 5, None);
    let agents = agents3(&mut ctx, &rec);
    let mut wb = WoaBat::new(WoaBatConfig {
        pop_size: 3,
        ..WoaBatConfig::original()
    });
    wb.init(agents, &mut ctx).unwrap();
    assert_eq!(wb.step(&mut ctx), Err(Stop::Budget));
    let k = 0.5f64.exp() * std::f64::consts::PI.cos();
    // Spiral: |X* − X|·e^{bl}·cos(2πl) + X* with X* = (−2, 0), X = (1, 2).
    // BAT: v = (X − X*)·f = (2.5, −0.5), X + v = (5.5, −1.5).
    assert_points(&rec.points(), &[[3.0 * k - 2.0, 2.0 * k], [5.5, -1.5]]);
    drop(ctx);
    assert!(rng.is_exhausted());
}

#[test]
fn fho_hawk_and_prey_moves_keep_best_n() {
    let rec = Recorder::new(2);
    let mut rng = Scripted::new()
        .uniforms(&[0.5, 0.25, 0.5, 0.5, 0.5, 0.3, 0.0, 0.0, 0.0, 0.0])
        .indices(&[0, 0, 0, 0]); // HN = 1, FH_near, FH_alt (twice)
    let mut ctx = Context::new(&rec, &mut rng, 8, None);
    let agents = agents3(&mut ctx, &rec);
    let mut fho = Fho::new(FhoConfig { pop_size: 3 });
    fho.init(agents, &mut ctx).unwrap();
    fho.step(&mut ctx).unwrap();
    // Hawk (−2, 0): FH + (r1·GB − r2·FH_near) = (−2.5, 0). Prey (1, 2): with SP_l = (2, ½),
    // (1, 2) + (½·FH − ½·SP_l) = (−1, 1.75); with SP = (⅔, ⅓), (1, 2) + (½·FH − 0.3·SP)
    // = (−0.2, 1.9). Prey (3, −1) with zero coefficients stays (twice).
    assert_points(
        &rec.points(),
        &[
            [-2.5, 0.0],
            [-1.0, 1.75],
            [-0.2, 1.9],
            [3.0, -1.0],
            [3.0, -1.0],
        ],
    );
    let pop: Vec<Vec<f64>> = fho.population().iter().map(|a| a.x.clone()).collect();
    assert_points(&pop, &[[-0.2, 1.9], [-1.0, 1.75], [-2.5, 0.0]]);
    drop(ctx);
    assert!(rng.is_exhausted());
}

#[test]
fn so_hot_exploitation_moves_toward_food() {
    let rec = Recorder::new(2);
    let mut rng = Scripted::new().uniforms(&[
        0.2, 0.5, 0.5, // male 0: flag +1
        0.7, 0.5, 1.0, // male 1: flag −1
        0.2, 0.5, 0.5, // female 0 (the food itself)
    ]);
    let mut ctx = Context::new(&rec, &mut rng, 7, None); // t/T = 3/7: Q ≥ 0.25, Temp > 0.6
    let agents = agents3(&mut ctx, &rec);
    let mut so = So::new(SoConfig {
        pop_size: 3,
        ..SoConfig::original()
    });
    so.init(agents, &mut ctx).unwrap();
    so.step(&mut ctx).unwrap();
    let temp = (-3.0f64 / 7.0).exp(); // Eq. 4
    // Eq. 10: food + C3·flag·Temp·U·(food − X), food = (−2, 0).
    assert_points(
        &rec.points(),
        &[
            [-2.0 - 3.0 * temp, -2.0 * temp],
            [-2.0 + 5.0 * temp, -2.0 * temp],
            [-2.0, 0.0],
        ],
    );
    drop(ctx);
    assert!(rng.is_exhausted());
}
