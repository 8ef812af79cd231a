//! A full-period 64-bit linear congruential generator, `x_{n+1} = a·x_n + c mod 2^64`, with
//! the constants of Knuth's MMIX (The Art of Computer Programming, vol. 2, 3.3.4):
//! `a = 6364136223846793005`, `c = 1442695040888963407`.
//!
//! With `c` odd and `a ≡ 1 (mod 4)` the period is the full 2^64 (Hull–Dobell), but the low bits
//! are poor: bit k of the state repeats with period 2^(k+1), so the lowest bit just alternates.
//! The output is therefore the high 32 bits of the state.

use super::{Generator, impl_try_rng};

/// MMIX's multiplier.
pub const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
/// MMIX's increment.
pub const INCREMENT: u64 = 1_442_695_040_888_963_407;

/// The 64-bit LCG; its output is the high 32 bits of the new state.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Lcg64 {
    state: u64,
}

impl Lcg64 {
    /// The generator started at `seed`; every 64-bit seed is valid.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self { state: seed }
    }
}

// ANCHOR: lcg64
impl Generator for Lcg64 {
    #[inline]
    fn next_raw(&mut self) -> u32 {
        // SOLUTION: a 64-bit LCG step whose output is the high half of the new state
        // x_{n+1} = a·x_n + c mod 2⁶⁴, the wrap-around being the reduction; low bits repeat soon.
        // The tests check seed 1's first output, the top 32 bits of a + c, and the new state.
        // DETAIL: x_{n+1} = a·x_n + c mod 2^64 with wrapping_mul / wrapping_add (the
        // wrap-around is the reduction), then return the HIGH 32 bits (state >> 32): the low
        // bits have short periods.
        self.state = self.state.wrapping_mul(MULTIPLIER).wrapping_add(INCREMENT);
        (self.state >> 32) as u32
        // END SOLUTION
    }
}
// ANCHOR_END: lcg64

impl_try_rng!(Lcg64);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_output_is_the_high_half_of_a_times_seed_plus_c() {
        let mut g = Lcg64::new(1);
        let x1 = MULTIPLIER.wrapping_add(INCREMENT);
        assert_eq!(
            g.next_raw(),
            (x1 >> 32) as u32,
            "first output from seed 1: the high half of a + c"
        );
        assert_eq!(g.state, x1, "state after one step from seed 1: a + c");
    }

    #[test]
    fn low_bits_of_the_state_have_short_periods() {
        // The low k bits of an LCG modulo 2^64 form an LCG modulo 2^k: period 2^k at most.
        let mut g = Lcg64::new(2024);
        let low: Vec<u64> = (0..512)
            .map(|_| {
                g.next_raw();
                g.state & 0xff
            })
            .collect();
        assert!(
            (0..256).all(|i| low[i] == low[i + 256]),
            "low 8 bits of the state: expected period 256, got low[i] ≠ low[i + 256] at i = {}",
            (0..256)
                .position(|i| low[i] != low[i + 256])
                .unwrap_or_default()
        );
        assert!(
            (0..128).any(|i| low[i] != low[i + 128]),
            "low 8 bits of the state: expected period 256, got period 128 (low[i] = low[i + 128] \
             for every i < 128)"
        );
        assert!(
            low.windows(2).all(|w| w[0] % 2 != w[1] % 2),
            "bit 0 of the state: expected it to alternate, got the same bit twice from step {}",
            low.windows(2)
                .position(|w| w[0] % 2 == w[1] % 2)
                .unwrap_or_default()
        );
    }
}
