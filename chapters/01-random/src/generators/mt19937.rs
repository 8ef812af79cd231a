//! MT19937, the Mersenne Twister of Matsumoto & Nishimura, "Mersenne Twister: a
//! 623-dimensionally equidistributed uniform pseudo-random number generator", ACM TOMACS 8(1),
//! 1998.
//!
//! A twisted generalised feedback shift register over 624 words: period 2^19937 − 1, and
//! equidistributed in up to 623 dimensions at 32-bit accuracy. Every 624 outputs the whole state
//! is "twisted" at once; each output word is then "tempered" by a few shifts and masks. Seeding
//! from one 32-bit number follows the 2002 reference code (`init_genrand`).

use super::{Generator, impl_try_rng};

/// Words of state.
const N: usize = 624;
/// The middle word of the recurrence.
const M: usize = 397;
/// The twist matrix's last row.
const MATRIX_A: u32 = 0x9908_b0df;
/// The most significant bit of a word.
const UPPER_MASK: u32 = 0x8000_0000;
/// The 31 least significant bits.
const LOWER_MASK: u32 = 0x7fff_ffff;

/// The Mersenne Twister MT19937 (32-bit).
#[derive(Clone, PartialEq, Eq)]
pub struct Mt19937 {
    state: [u32; N],
    index: usize,
}

impl std::fmt::Debug for Mt19937 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Mt19937")
            .field("index", &self.index)
            .finish_non_exhaustive()
    }
}

impl Mt19937 {
    /// The reference default seed (used by `std::mt19937` when none is given).
    pub const DEFAULT_SEED: u32 = 5489;

    /// The generator seeded with a 32-bit number, as the reference `init_genrand` does:
    /// `s_i = 1812433253 · (s_{i−1} ⊕ (s_{i−1} >> 30)) + i`.
    #[must_use]
    pub fn new(seed: u32) -> Self {
        let mut state = [0u32; N];
        state[0] = seed;
        for i in 1..N {
            let prev = state[i - 1];
            state[i] = 1_812_433_253u32
                .wrapping_mul(prev ^ (prev >> 30))
                .wrapping_add(i as u32);
        }
        Self { state, index: N }
    }

    // ANCHOR: twist
    /// Replaces all 624 words: each new word mixes the top bit of word i with the low 31 bits
    /// of word i + 1, shifts that right by one, xors in `MATRIX_A` when its low bit was set, and
    /// xors the result with word i + 397.
    fn twist(&mut self) {
        // SOLUTION: the twist: renew all 624 words by the Mersenne Twister's linear recurrence
        // x_{k+624} = x_{k+397} ⊕ (x_k^u | x_{k+1}^l)·A (Matsumoto–Nishimura), indices modulo 624;
        // work in place and in order, as the reference code does: the tests match it exactly.
        // DETAIL: for i in 0..624: y = (s[i] & UPPER_MASK) | (s[(i + 1) % N] & LOWER_MASK);
        // s[i] = s[(i + M) % N] ^ (y >> 1) ^ (if y is odd { MATRIX_A } else { 0 }).
        // Work in place and in order: words before i are already new, as the reference code has it.
        for i in 0..N {
            let y = (self.state[i] & UPPER_MASK) | (self.state[(i + 1) % N] & LOWER_MASK);
            let mag = if y & 1 == 1 { MATRIX_A } else { 0 };
            self.state[i] = self.state[(i + M) % N] ^ (y >> 1) ^ mag;
        }
        // END SOLUTION
    }
    // ANCHOR_END: twist
}

// ANCHOR: temper
/// MT19937's tempering: an invertible scramble of one state word that improves the
/// equidistribution of the output's leading bits.
#[must_use]
#[inline]
pub fn temper(y: u32) -> u32 {
    // SOLUTION: MT19937's tempering: four xor-shift steps that scramble one state word
    // The paper's shifts (11, 7, 15, 18) and masks b, c; each step works on the last one's result.
    // The tests temper the word 1 by hand (it becomes 0x00400091) and match the reference outputs.
    // DETAIL: the paper's tempering, with (u, s, b, t, c, l) = (11, 7, 0x9d2c5680, 15,
    // 0xefc60000, 18): xor y with y >> u, then with (y << s) & b, then (y << t) & c, then y >> l.
    // Each step takes the y of the step before, and a mask applies to the shifted word.
    let mut y = y;
    y ^= y >> 11;
    y ^= (y << 7) & 0x9d2c_5680;
    y ^= (y << 15) & 0xefc6_0000;
    y ^ (y >> 18)
    // END SOLUTION
}
// ANCHOR_END: temper

impl Generator for Mt19937 {
    #[inline]
    fn next_raw(&mut self) -> u32 {
        if self.index >= N {
            self.twist();
            self.index = 0;
        }
        let y = self.state[self.index];
        self.index += 1;
        temper(y)
    }
}

impl_try_rng!(Mt19937);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tempering_of_one_bit_worked_by_hand() {
        // 1 → (≫11) 1 → (≪7 & B) 0x81 → (≪15 & C) 0x0040_0081 → (≫18) 0x0040_0091.
        assert_eq!(temper(0), 0, "temper(0)");
        assert_eq!(temper(1), 0x0040_0091, "temper(1), worked by hand above");
    }

    #[test]
    fn reference_outputs_for_the_default_seed() {
        // Matsumoto & Nishimura's reference code; the C++ standard requires the 10000th.
        let mut g = Mt19937::new(Mt19937::DEFAULT_SEED);
        assert_eq!(g.next_raw(), 3_499_211_612, "first output from seed 5489");
        let x = (1..10_000).map(|_| g.next_raw()).last();
        assert_eq!(x, Some(4_123_659_995), "10000th output from seed 5489");
    }

    #[test]
    fn seeding_follows_init_genrand() {
        let g = Mt19937::new(Mt19937::DEFAULT_SEED);
        assert_eq!(g.state[0], 5489, "state[0]: the seed itself");
        // 1812433253 · (5489 ⊕ (5489 >> 30)) + 1 mod 2^32, and 5489 >> 30 = 0.
        assert_eq!(g.state[1], 1_301_868_182, "state[1] from init_genrand");
    }
}
