//! PCG32 — PCG XSH-RR 64/32 — of O'Neill, "PCG: A Family of Simple Fast Space-Efficient
//! Statistically Good Algorithms for Random Number Generation", HMC-CS-2014-0905, 2014.
//!
//! A 64-bit LCG whose weak low bits are never shown: the output permutes the *old* state,
//! "xorshift high" to fold good high bits into the low ones, then a "random rotation" by the
//! state's top five bits. The odd increment selects one of 2^63 streams.

use super::{Generator, impl_try_rng};

/// The LCG multiplier of PCG's reference implementation.
pub const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
/// The reference default stream (`pcg32`'s increment `1442695040888963407`, halved).
pub const DEFAULT_STREAM: u64 = 0x0a02_bdbf_7bb3_c0a7;

/// PCG32: 64 bits of state, a stream-selecting odd increment, 32-bit output.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Pcg32 {
    state: u64,
    increment: u64,
}

impl Pcg32 {
    /// The generator of the reference `pcg32_srandom(state, stream)`: the increment is
    /// `2·stream + 1` (the top bit of `stream` is lost), and the state is advanced past `state`.
    #[must_use]
    pub fn new(state: u64, stream: u64) -> Self {
        let increment = (stream << 1) | 1;
        let mut pcg = Self {
            state: 0,
            increment,
        };
        pcg.state = increment.wrapping_add(state);
        pcg.state = pcg.state.wrapping_mul(MULTIPLIER).wrapping_add(increment);
        pcg
    }

    /// The generator on the default stream, started from `seed`; every 64-bit seed is valid.
    #[must_use]
    pub fn with_default_stream(seed: u64) -> Self {
        Self::new(seed, DEFAULT_STREAM)
    }
}

// ANCHOR: xsh_rr
/// PCG's XSH-RR output permutation of a 64-bit state to 32 bits.
#[must_use]
#[inline]
pub fn xsh_rr(state: u64) -> u32 {
    // SOLUTION: PCG's XSH-RR: fold the high bits down by a xorshift, rotate by the top five bits
    // The state's good high bits go into a 32-bit word; its top 5 bits say how far to rotate it.
    // The tests rotate by one for a state whose top five bits are 00001, and map 0 to 0.
    // DETAIL: xorshift high: x = ((state >> 18) ^ state) >> 27, truncated to u32; then rotate
    // right by the top five bits, state >> 59 (u32::rotate_right).
    let xorshifted = (((state >> 18) ^ state) >> 27) as u32;
    xorshifted.rotate_right((state >> 59) as u32)
    // END SOLUTION
}
// ANCHOR_END: xsh_rr

// ANCHOR: pcg32
impl Generator for Pcg32 {
    #[inline]
    fn next_raw(&mut self) -> u32 {
        // SOLUTION: a PCG step: advance the 64-bit LCG, but output a permutation of the prior state
        // s_{n+1} = a·s_n + c mod 2⁶⁴, output XSH-RR(s_n): it need not wait for the multiply.
        // The tests match the reference library's first six outputs for the seed (42, 54).
        // DETAIL: keep the old state, advance the LCG (state·MULTIPLIER + increment, wrapping),
        // and return xsh_rr of the OLD state (so the output does not wait for the multiply).
        let old = self.state;
        self.state = old.wrapping_mul(MULTIPLIER).wrapping_add(self.increment);
        xsh_rr(old)
        // END SOLUTION
    }
}
// ANCHOR_END: pcg32

impl_try_rng!(Pcg32);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_demo_outputs() {
        // pcg32-demo of the reference C library: pcg32_srandom(42, 54), first six outputs.
        let mut g = Pcg32::new(42, 54);
        let first: Vec<u32> = (0..6).map(|_| g.next_raw()).collect();
        assert_eq!(
            first,
            [
                0xa15c_02b7,
                0x7b47_f409,
                0xba1d_3330,
                0x83d2_f293,
                0xbfa4_784b,
                0xcbed_606e
            ],
            "first six outputs of pcg32_srandom(42, 54)"
        );
    }

    #[test]
    fn rotation_uses_the_top_five_bits() {
        assert_eq!(xsh_rr(0), 0, "xsh_rr of state 0");
        // Top five bits 0b00001: the xorshifted word (1 << 32 >> 27 = 32) rotates right by one.
        let state = 1u64 << 59;
        let xorshifted = (((state >> 18) ^ state) >> 27) as u32;
        assert_eq!(
            xsh_rr(state),
            xorshifted.rotate_right(1),
            "xsh_rr of state 2^59: rotation by one"
        );
        assert_eq!(xsh_rr(1 << 32), 32, "xsh_rr of state 2^32: no rotation");
    }
}
