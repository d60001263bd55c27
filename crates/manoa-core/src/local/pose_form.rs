//! A rollout's path poses as a formula, computed where they are read instead of stored.
//!
//! A constant-command rollout's pose `k` is `x0 + chord · (Σcos, Σsin)_k` from its yaw rate's
//! prefix sums ([`crate::local::Rollouts`]), and its extension past the end `x_end + chord ·
//! (Σcos, Σsin)_i` from its group's ([`crate::local::critics::extension`]): each a [`PoseRun`],
//! a base plus a chord times shared tables. [`PoseRun::at`] does the arithmetic a stored pose
//! was written with (`base + chord · a`, the same value bit for bit), so a reader gets the same
//! poses without the writes of those it never reads. A ramped rollout's stored poses are a run
//! too: base `−0` and chord `1` (`−0 + 1 · a = a` exactly, zeros' signs included).

/// Poses `base + chord · (a[k], b[k])`, m.
#[derive(Debug, Clone, Copy)]
pub struct PoseRun<'a> {
    /// The x table (prefix sums, or stored x coordinates).
    pub a: &'a [f64],
    /// The y table.
    pub b: &'a [f64],
    /// The base point, m.
    pub base: [f64; 2],
    /// The factor of the tables, m (1 for stored coordinates).
    pub chord: f64,
}

impl<'a> PoseRun<'a> {
    /// Stored poses `xs`, `ys` as a run.
    pub fn stored(xs: &'a [f64], ys: &'a [f64]) -> Self {
        PoseRun {
            a: xs,
            b: ys,
            base: [-0.0, -0.0],
            chord: 1.0,
        }
    }

    /// Pose `k`, m.
    #[inline(always)]
    pub fn at(&self, k: usize) -> [f64; 2] {
        [
            self.base[0] + self.chord * self.a[k],
            self.base[1] + self.chord * self.b[k],
        ]
    }

    /// Writes poses `0, 1, …` into `xs` and `ys` (as many as the shortest of them holds), m.
    #[inline]
    pub fn write(&self, xs: &mut [f64], ys: &mut [f64]) {
        for (x, &a) in xs.iter_mut().zip(self.a) {
            *x = self.base[0] + self.chord * a;
        }
        for (y, &b) in ys.iter_mut().zip(self.b) {
            *y = self.base[1] + self.chord * b;
        }
    }
}

/// A path of two runs: poses `0..split` from `lo`, then `split..` from `hi` (its pose
/// `k − split`).
#[derive(Debug, Clone, Copy)]
pub struct PathForm<'a> {
    /// The first poses (a rollout's own, after its first).
    pub lo: PoseRun<'a>,
    /// The poses from `split` on (the extension's).
    pub hi: PoseRun<'a>,
    /// The first pose of `hi`.
    pub split: usize,
}

impl<'a> PathForm<'a> {
    /// Stored poses `xs`, `ys` as a path (one run), m.
    pub fn stored(xs: &'a [f64], ys: &'a [f64]) -> Self {
        let lo = PoseRun::stored(xs, ys);
        PathForm {
            lo,
            hi: PoseRun::stored(&[], &[]),
            split: xs.len().min(ys.len()),
        }
    }

    /// Pose `k`, m.
    #[inline(always)]
    pub fn at(&self, k: usize) -> [f64; 2] {
        if k < self.split {
            self.lo.at(k)
        } else {
            self.hi.at(k - self.split)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stored_poses_read_back_bit_for_bit() {
        let xs = [0.0, -0.0, 1.5, -2.25e-300, f64::MAX];
        let ys = [-0.0, 0.0, 3.0, 7.0, -1.0];
        let p = PathForm::stored(&xs, &ys);
        for k in 0..xs.len() {
            let [x, y] = p.at(k);
            assert_eq!(
                (x.to_bits(), y.to_bits()),
                (xs[k].to_bits(), ys[k].to_bits())
            );
        }
        let (mut wx, mut wy) = ([1.0; 5], [1.0; 5]);
        p.lo.write(&mut wx, &mut wy);
        assert_eq!(wx.map(f64::to_bits), xs.map(f64::to_bits));
        assert_eq!(wy.map(f64::to_bits), ys.map(f64::to_bits));
    }

    #[test]
    fn two_runs_meet_at_the_split() {
        let (a, b) = ([1.0, 2.0, 3.0], [0.5, 0.25, 0.125]);
        let lo = PoseRun {
            a: &a,
            b: &b,
            base: [10.0, 20.0],
            chord: 0.5,
        };
        let hi = PoseRun {
            base: [-1.0, -2.0],
            chord: 2.0,
            ..lo
        };
        let p = PathForm { lo, hi, split: 2 };
        assert_eq!(p.at(1), [11.0, 20.125]);
        assert_eq!(p.at(2), [1.0, -1.0]);
        assert_eq!(p.at(3), [3.0, -1.5]);
    }
}
