//! Helpers shared by the integration tests.
#![allow(dead_code)]

use std::sync::Mutex;

use manoa_optim::{Agent, Bounds, Context, Evaluation, Problem};

/// Sphere on [-10, 10]^D that logs every evaluated point.
pub struct Recorder {
    pub bounds: Bounds,
    pub log: Mutex<Vec<Vec<f64>>>,
}

impl Recorder {
    pub fn new(dim: usize) -> Self {
        Self {
            bounds: Bounds::uniform(dim, -10.0, 10.0).unwrap(),
            log: Mutex::new(Vec::new()),
        }
    }

    pub fn points(&self) -> Vec<Vec<f64>> {
        self.log.lock().unwrap().clone()
    }
}

impl Problem for Recorder {
    fn bounds(&self) -> &Bounds {
        &self.bounds
    }

    fn evaluate(&self, x: &[f64]) -> Evaluation {
        self.log.lock().unwrap().push(x.to_vec());
        Evaluation::feasible(x.iter().map(|v| v * v).sum())
    }
}

/// The three agents of the hand-computed tests, evaluated through `ctx` (3 FEs) and with
/// the recorder's log cleared.
pub fn agents3(ctx: &mut Context<'_>, rec: &Recorder) -> Vec<Agent> {
    let mut out = Vec::new();
    for x in [[1.0, 2.0], [3.0, -1.0], [-2.0, 0.0]] {
        let mut x = x.to_vec();
        let eval = ctx.evaluate(&mut x).unwrap();
        out.push(Agent { x, eval });
    }
    rec.log.lock().unwrap().clear();
    out
}

pub fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-9 * (1.0 + b.abs())
}
