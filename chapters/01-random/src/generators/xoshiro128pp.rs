//! xoshiro128++ of Blackman & Vigna, "Scrambled linear pseudorandom number generators",
//! ACM TOMS 47(4), 2021: 128 bits of state updated by xors, shifts and rotations (a linear map
//! over GF(2), period 2^128 − 1), and the non-linear "++" scrambler
//! `rotl(s0 + s3, 7) + s0` on the output.

use super::{Generator, impl_try_rng};

/// The xoshiro128++ generator.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Xoshiro128PlusPlus {
    s: [u32; 4],
}

impl Xoshiro128PlusPlus {
    /// The generator with the state `s`; `None` for the all-zero state, a fixed point.
    #[must_use]
    pub fn from_state(s: [u32; 4]) -> Option<Self> {
        (s != [0; 4]).then_some(Self { s })
    }

    /// The generator whose state is filled from `seed` by SplitMix64, as the authors advise
    /// (and as `rand_xoshiro` does: two 64-bit outputs, low half first). Every seed is valid.
    #[must_use]
    pub fn seed_from_u64(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        };
        let (a, b) = (next(), next());
        let s = [a as u32, (a >> 32) as u32, b as u32, (b >> 32) as u32];
        // SplitMix64 is a bijection of its counter: two zero outputs in a row do not occur.
        Self { s }
    }
}

// ANCHOR: xoshiro
impl Generator for Xoshiro128PlusPlus {
    #[inline]
    fn next_raw(&mut self) -> u32 {
        // SOLUTION: xoshiro128++: scramble the state into the output, then advance it linearly
        // The scrambler reads the state before the update, whose steps go in the paper's order.
        // The tests match the reference outputs from the state (1, 2, 3, 4).
        // DETAIL: output = rotl(s0 + s3, 7) + s0 (wrapping), from the state BEFORE the update.
        // Update: t = s1 << 9; s2 ^= s0; s3 ^= s1; s1 ^= s2; s0 ^= s3; s2 ^= t; s3 = rotl(s3, 11).
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(7).wrapping_add(s[0]);
        let t = s[1] << 9;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(11);
        result
        // END SOLUTION
    }
}
// ANCHOR_END: xoshiro

impl_try_rng!(Xoshiro128PlusPlus);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_zero_state_is_refused() {
        assert_eq!(
            Xoshiro128PlusPlus::from_state([0; 4]),
            None,
            "generator from the all-zero state"
        );
    }

    #[test]
    fn reference_outputs_of_a_known_state() {
        // Reference xoshiro128plusplus.c from s = {1, 2, 3, 4} (the rand_xoshiro test vector).
        let mut g = Xoshiro128PlusPlus::from_state([1, 2, 3, 4]).unwrap();
        let first: Vec<u32> = (0..10).map(|_| g.next_raw()).collect();
        assert_eq!(
            first,
            [
                641,
                1_573_767,
                3_222_811_527,
                3_517_856_514,
                836_907_274,
                4_247_214_768,
                3_867_114_732,
                1_355_841_295,
                495_546_011,
                621_204_420
            ],
            "first ten outputs from the state [1, 2, 3, 4]"
        );
    }
}
