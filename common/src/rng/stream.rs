//! Deterministic RNG streams: a generator for every (seed, purpose, index, …) key.
//!
//! Work that runs in parallel never shares a generator; each unit of work (a pixel, a sample, a
//! repetition of an experiment) builds its own from its key, so the numbers it sees do not depend
//! on which thread runs it or in which order.

use rand_core::SeedableRng;

/// The generator behind every stream: PCG32 (O'Neill 2014), from `rand_pcg`.
pub type StreamRng = rand_pcg::Pcg32;

/// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mix, so distinct keys
/// never collide before hashing.
#[must_use]
const fn mix64(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// A 64-bit hash of `seed` and the key `ids`: the number a stream is seeded from, and what a
/// sampler keys its permutations and scrambles by. Distinct keys give unrelated hashes.
#[must_use]
pub fn stream_key(seed: u64, ids: &[u64]) -> u64 {
    let mut h = mix64(seed ^ 0x9e37_79b9_7f4a_7c15);
    for &id in ids {
        h = mix64(h ^ mix64(id.wrapping_add(0x632b_e59b_d9b4_e019)));
    }
    h
}

/// The stream of random numbers for `seed` and the key `ids` (for example `[pixel_x, pixel_y]`
/// or `[strategy, repetition]`).
///
/// The same seed and key always give the same stream; changing any part of the key gives an
/// unrelated one. The key picks both PCG's state and its increment, so streams differ not only
/// by their starting point.
#[must_use]
pub fn stream_rng(seed: u64, ids: &[u64]) -> StreamRng {
    let h = stream_key(seed, ids);
    let state = mix64(h);
    let increment = mix64(h ^ 0xd6e8_feb8_6659_fd93);
    let mut seed_bytes = [0u8; 16];
    seed_bytes[..8].copy_from_slice(&state.to_le_bytes());
    seed_bytes[8..].copy_from_slice(&increment.to_le_bytes());
    StreamRng::from_seed(seed_bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand_core::Rng;

    fn first_outputs(seed: u64, ids: &[u64]) -> [u32; 4] {
        let mut rng = stream_rng(seed, ids);
        std::array::from_fn(|_| rng.next_u32())
    }

    #[test]
    fn same_key_gives_same_stream() {
        assert_eq!(first_outputs(7, &[3, 4]), first_outputs(7, &[3, 4]));
    }

    #[test]
    fn any_change_of_key_gives_another_stream() {
        let base = first_outputs(7, &[3, 4]);
        for other in [
            first_outputs(8, &[3, 4]),
            first_outputs(7, &[4, 3]),
            first_outputs(7, &[3, 5]),
            first_outputs(7, &[3]),
            first_outputs(7, &[3, 4, 0]),
        ] {
            assert_ne!(base, other);
        }
    }
}
