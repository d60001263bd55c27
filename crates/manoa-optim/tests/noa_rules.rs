//! NOA update rules against hand-computed values (D = 2, N = 3, scripted random stream).

mod common;

use common::{Recorder, agents3, close};
use manoa_optim::algorithms::noa::{Noa, NoaConfig};
use manoa_optim::strategies::levy::Levy;
use manoa_optim::{Context, Optimizer, Scripted, Stop};

fn noa3() -> Noa {
    Noa::new(NoaConfig {
        pop_size: 3,
        ..NoaConfig::reference()
    })
}

#[test]
fn storage_case3_is_best_times_abs_l() {
    let rec = Recorder::new(2);
    let mut rng = Scripted::new()
        .uniforms(&[
            0.8, 0.3, 0.1, // l = 0.8·(1 − 0.75), α coin, phase coin → foraging
            0.9, 0.5, 0.7, 0.7,
            0.9, // agent 0: P_a1 test → Eq. 3, μ, two coins → case 3, bound coin → clip
            0.5, 0.5, 0.7, 0.7, 0.9, // agent 1: same path, its evaluation is refused
        ])
        .normals(&[1.0, 1.0]) // RL[0][0]
        .indices(&[1, 2, 0, 0]);
    let mut ctx = Context::new(&rec, &mut rng, 4, None);
    let agents = agents3(&mut ctx, &rec);
    let mut noa = noa3();
    noa.init(agents, &mut ctx).unwrap();
    assert_eq!(noa.step(&mut ctx), Err(Stop::Budget));
    // best = (−2, 0); l = 0.2 → candidate (−0.4, 0), accepted (0.16 < 5).
    assert_eq!(rec.points(), vec![vec![-0.4, 0.0]]);
    assert_eq!(noa.population()[0].x, vec![-0.4, 0.0]);
    assert_eq!(ctx.progress().fes_used, 4);
    drop(ctx);
    assert!(rng.is_exhausted(), "left {:?}", rng.remaining());
}

#[test]
fn foraging_eq1_early_branch() {
    let rec = Recorder::new(2);
    let sigma = Levy::new(1.5, 0.05).sigma_u();
    let mut rng = Scripted::new()
        .uniforms(&[
            0.5, 0.3, 0.1, // l, α coin, phase → foraging
            0.1, 0.2, 0.5, 0.5, // P_a1 → Eq. 1; μ coin → U; μ = 0.5; r = 0.5
            0.1, 0.9, 0.9, // dim 0 updated, dim 1 kept, bound → clip
        ])
        .normals(&[1.0, 1.0, 1.0, -1.0]) // RL[0][0], RL[0][1]
        .indices(&[1, 2, 0]); // A, B, C
    let mut ctx = Context::new(&rec, &mut rng, 4, None);
    let agents = agents3(&mut ctx, &rec);
    // make t < T/2: budget 4 has t = 3 ≥ 2, so use a fresh context with a large budget.
    drop(ctx);
    let mut ctx = Context::new(&rec, &mut rng, 1000, None);
    let mut noa = noa3();
    noa.init(agents, &mut ctx).unwrap();
    // Only agent 0 is scripted: its evaluation succeeds, agent 1 then exhausts the script.
    let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| noa.step(&mut ctx)));
    assert!(r.is_err(), "agent 1 must run out of script");
    // m_0 = 2/3, X_A0 − X_B0 = 5, μ·(r²·ub − lb) = 0.5·12.5, RL00 = 0.05·σu.
    let want = 2.0 / 3.0 + 0.05 * sigma * 5.0 + 6.25;
    let pts = rec.points();
    assert_eq!(pts.len(), 1);
    assert!(close(pts[0][0], want), "{} vs {want}", pts[0][0]);
    assert_eq!(pts[0][1], 2.0);
}

#[test]
fn cache_search_evaluates_rp1_and_rp2() {
    let rec = Recorder::new(2);
    let mut rng = Scripted::new()
        .uniforms(&[
            0.5, 0.9, 0.9, // l, α coin → (1 − s)^(2s), phase → cache
            0.0, // θ = 0
            0.1, 0.5, // U2 = [1, 0]
            0.9, 0.9, // bound RP1, RP2 → clip
            0.5, // P_a2 test → cache search (Eq. 17)
            0.0, 0.1, 0.5, 0.9, 0.9, 0.5, // agent 1 up to its refused evaluation
        ])
        .indices(&[1, 2, 0, 0]);
    let mut ctx = Context::new(&rec, &mut rng, 5, None);
    let agents = agents3(&mut ctx, &rec);
    let mut noa = noa3();
    noa.init(agents, &mut ctx).unwrap();
    assert_eq!(noa.step(&mut ctx), Err(Stop::Budget));
    let s: f64 = 3.0 / 5.0;
    let alpha = (1.0 - s).powf(2.0 * s); // Eq. 11
    let pts = rec.points();
    // Eq. 6: RP1 = X_0 + α·(X_1 − X_2) = (1 + 5α, 2 − α).
    assert!(close(pts[0][0], 1.0 + 5.0 * alpha) && close(pts[0][1], 2.0 - alpha));
    // Eq. 7 as coded: RP2 = X_0 + α·ub ⊙ U2 = (1 + 10α, 2).
    assert!(close(pts[1][0], 1.0 + 10.0 * alpha) && pts[1][1] == 2.0);
    drop(ctx);
    assert!(rng.is_exhausted());
}

#[test]
fn inertia_weight_multiplies_x_i_in_rp1() {
    let rec = Recorder::new(2);
    let mut cfg = NoaConfig::manoa_weight();
    cfg.pop_size = 3;
    let iw = cfg.inertia.unwrap();
    let mut rng = Scripted::new()
        .uniforms(&[
            0.5, 0.9, // l, α coin
            0.0, // rand₁ of Eq. 25 (< ½: w = v)
            0.9, // phase → cache
            0.0, 0.5, 0.5, 0.9, 0.9, 0.5, // θ, U2 = [0, 0], bounds, P_a2
            0.0, 0.5, 0.5, 0.9, 0.9, 0.5,
        ])
        .indices(&[1, 2, 0, 0]);
    let mut ctx = Context::new(&rec, &mut rng, 5, None);
    let agents = agents3(&mut ctx, &rec);
    let mut noa = Noa::new(cfg);
    noa.init(agents, &mut ctx).unwrap();
    assert_eq!(noa.step(&mut ctx), Err(Stop::Budget));
    let s: f64 = 0.6;
    let k = iw.next_k(iw.k0);
    let w = iw.v(s, k);
    let alpha = (1.0 - s).powf(2.0 * s);
    let pts = rec.points();
    assert!(close(pts[0][0], w * 1.0 + 5.0 * alpha), "{:?}", pts[0]);
    assert!(close(pts[1][1], w * 2.0));
}
