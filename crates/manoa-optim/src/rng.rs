//! The single random-number generator type of manoa and the derivation of per-trial seeds.
//!
//! `Rng` is ChaCha8, named after its algorithm rather than `StdRng`, whose algorithm may change
//! between library versions. A trial's seed is derived from a master seed and the names that
//! identify the trial (suite, scenario, configuration, trial index), so adding a configuration
//! never shifts the seeds of the others.

use rand::SeedableRng;

/// The one RNG type used everywhere in manoa (ChaCha8: portable and reproducible).
pub type Rng = rand_chacha::ChaCha8Rng;

/// A generator seeded from a 64-bit seed.
///
/// ```
/// use rand::RngExt;
/// let mut a = manoa_optim::rng_from_seed(7);
/// let mut b = manoa_optim::rng_from_seed(7);
/// assert_eq!(a.random::<u64>(), b.random::<u64>());
/// ```
pub fn rng_from_seed(seed: u64) -> Rng {
    Rng::seed_from_u64(seed)
}

/// SplitMix64 finaliser: a bijective mixing of 64 bits.
fn mix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// Derives a seed from a master seed and a list of names (FNV-1a over the names, each
/// terminated by a zero byte, mixed with the master seed by SplitMix64).
///
/// The result depends only on its arguments: the same names give the same seed on any
/// machine and thread count.
///
/// ```
/// let a = manoa_optim::derive_seed(0, &["table3", "IDWA", "20", "3"]);
/// assert_eq!(a, manoa_optim::derive_seed(0, &["table3", "IDWA", "20", "3"]));
/// assert_ne!(a, manoa_optim::derive_seed(0, &["table3", "DWA", "20", "3"]));
/// assert_ne!(a, manoa_optim::derive_seed(1, &["table3", "IDWA", "20", "3"]));
/// ```
pub fn derive_seed(master: u64, names: &[&str]) -> u64 {
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    for name in names {
        for &b in name.as_bytes().iter().chain(std::iter::once(&0u8)) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01B3);
        }
    }
    mix64(mix64(master) ^ h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derive_seed_is_pinned() {
        // A golden value: changing the derivation silently would change every stored result.
        assert_eq!(derive_seed(0, &[]), mix64(mix64(0) ^ 0xCBF2_9CE4_8422_2325));
        let names_split = derive_seed(5, &["ab", "c"]);
        let names_joined = derive_seed(5, &["a", "bc"]);
        assert_ne!(names_split, names_joined);
    }
}
