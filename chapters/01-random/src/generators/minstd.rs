//! MINSTD, the "minimal standard" generator of Park & Miller, "Random number generators: good
//! ones are hard to find", CACM 31(10), 1988: the multiplicative LCG
//! `x_{n+1} = a·x_n mod (2^31 − 1)` with `a = 16807`; their 1993 revision uses `a = 48271`.
//!
//! The modulus is prime and both multipliers are primitive roots, so every seed in
//! `1..2^31 − 1` runs through all 2^31 − 2 non-zero residues before repeating. Zero is a fixed
//! point: the seed 0 (or any multiple of the modulus) would give zeros for ever.

use super::{Generator, SeedError, impl_try_rng};

/// The modulus `2^31 − 1`, a Mersenne prime.
pub const MODULUS: u32 = 0x7fff_ffff;
/// Park & Miller's 1988 multiplier, `7^5`.
pub const MULTIPLIER_1988: u32 = 16_807;
/// The multiplier of the 1993 revision (Park, Miller & Stockmeyer).
pub const MULTIPLIER_1993: u32 = 48_271;

/// The MINSTD generator; its raw output is the state `x_n` itself, in `1..2^31 − 1`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Minstd {
    state: u32,
    multiplier: u32,
}

impl Minstd {
    /// The 1988 generator (`a = 16807`) started at `seed`.
    ///
    /// # Errors
    /// When `seed` is outside `1..2^31 − 1`.
    pub fn new(seed: u64) -> Result<Self, SeedError> {
        Self::with_multiplier(seed, MULTIPLIER_1988, "minstd")
    }

    /// The 1993 revision (`a = 48271`) started at `seed`.
    ///
    /// # Errors
    /// When `seed` is outside `1..2^31 − 1`.
    pub fn revised(seed: u64) -> Result<Self, SeedError> {
        Self::with_multiplier(seed, MULTIPLIER_1993, "minstd1993")
    }

    fn with_multiplier(seed: u64, multiplier: u32, name: &'static str) -> Result<Self, SeedError> {
        match u32::try_from(seed) {
            Ok(state) if (1..MODULUS).contains(&state) => Ok(Self { state, multiplier }),
            _ => Err(SeedError {
                generator: name,
                seed,
                rule: "a seed in 1..2147483647 (1 ≤ seed < 2^31 − 1)",
            }),
        }
    }

    /// The multiplier `a` of this generator.
    #[must_use]
    pub fn multiplier(&self) -> u32 {
        self.multiplier
    }
}

// ANCHOR: minstd
impl Generator for Minstd {
    fn output_bits(&self) -> u32 {
        31
    }

    #[inline]
    fn next_raw(&mut self) -> u32 {
        // SOLUTION: Park–Miller's step x_{n+1} = a·x_n mod (2³¹ − 1), without overflow or division
        // a·x_n overflows 32 bits; 2³¹ ≡ 1 (mod 2³¹ − 1) turns the reduction into a cheap fold.
        // The tests check x_10000 = 1043618065 from seed 1 (Park–Miller) and the 1993 multiplier's.
        // DETAIL: x_{n+1} = a·x_n mod (2^31 − 1). Multiply in u64 (the product needs up to
        // 47 bits and would overflow u32). Reduce without a division: 2^31 ≡ 1 (mod 2^31 − 1),
        // so p = hi·2^31 + lo ≡ hi + lo; subtract MODULUS once if that sum reaches it.
        let product = u64::from(self.state) * u64::from(self.multiplier);
        let folded = (product & u64::from(MODULUS)) + (product >> 31);
        self.state = if folded >= u64::from(MODULUS) {
            (folded - u64::from(MODULUS)) as u32
        } else {
            folded as u32
        };
        self.state
        // END SOLUTION
    }
}
// ANCHOR_END: minstd

impl_try_rng!(Minstd);

#[cfg(test)]
mod tests {
    use super::*;

    /// `base^exponent mod modulus` by repeated squaring.
    fn pow_mod(base: u64, mut exponent: u64, modulus: u64) -> u64 {
        let (mut result, mut b) = (1, base % modulus);
        while exponent > 0 {
            if exponent & 1 == 1 {
                result = result * b % modulus;
            }
            b = b * b % modulus;
            exponent >>= 1;
        }
        result
    }

    #[test]
    fn seed_one_gives_the_powers_of_the_multiplier() {
        let mut g = Minstd::new(1).unwrap();
        assert_eq!(g.next_raw(), 16_807, "first output from seed 1: a");
        assert_eq!(
            g.next_raw(),
            282_475_249,
            "second output from seed 1: a² mod m"
        );
        assert_eq!(
            g.next_raw(),
            1_622_650_073,
            "third output from seed 1: a³ mod m"
        );
    }

    #[test]
    fn park_miller_check_value_after_ten_thousand_steps() {
        // Park & Miller 1988: from seed 1, x_10000 = 1043618065.
        let mut g = Minstd::new(1).unwrap();
        let x = (0..10_000).map(|_| g.next_raw()).last();
        assert_eq!(
            x,
            Some(1_043_618_065),
            "x_10000 from seed 1 with a = 16807 (Park & Miller 1988)"
        );
        // The 1993 revision's check value (C++ std::minstd_rand): 399268537.
        let mut g = Minstd::revised(1).unwrap();
        let x = (0..10_000).map(|_| g.next_raw()).last();
        assert_eq!(
            x,
            Some(399_268_537),
            "x_10000 from seed 1 with a = 48271 (the 1993 revision)"
        );
    }

    #[test]
    fn both_multipliers_are_primitive_roots_so_the_period_is_full() {
        // 2^31 − 2 = 2 · 3^2 · 7 · 11 · 31 · 151 · 331: a is a primitive root iff
        // a^((m − 1)/q) ≠ 1 for every prime q dividing m − 1.
        let m = u64::from(MODULUS);
        let primes = [2, 3, 7, 11, 31, 151, 331];
        assert_eq!(
            m - 1,
            2 * 9 * 7 * 11 * 31 * 151 * 331,
            "2^31 − 2 against its factorization"
        );
        for a in [MULTIPLIER_1988, MULTIPLIER_1993] {
            assert_eq!(
                pow_mod(u64::from(a), m - 1, m),
                1,
                "a^(m − 1) mod m for a = {a} (Fermat)"
            );
            for q in primes {
                assert_ne!(
                    pow_mod(u64::from(a), (m - 1) / q, m),
                    1,
                    "a^((m − 1)/q) mod m for a = {a}, q = {q}: expected anything but 1"
                );
            }
        }
    }

    #[test]
    fn seeds_outside_the_residues_are_refused() {
        for seed in [0, u64::from(MODULUS), u64::from(MODULUS) + 1, u64::MAX] {
            let err = Minstd::new(seed).unwrap_err();
            assert_eq!(err.seed, seed, "seed carried by the error");
            assert!(
                err.to_string().contains("1 ≤ seed < 2^31 − 1"),
                "seed {seed}: expected the error to name the rule \"1 ≤ seed < 2^31 − 1\", got \
                 \"{err}\""
            );
        }
        assert!(
            Minstd::new(u64::from(MODULUS) - 1).is_ok(),
            "seed 2^31 − 2, the largest valid: expected a generator, got {:?}",
            Minstd::new(u64::from(MODULUS) - 1).err()
        );
    }

    #[test]
    fn next_u32_is_the_raw_state_shifted_to_32_bits() {
        let mut a = Minstd::new(42).unwrap();
        let mut b = a.clone();
        let raw = a.next_raw();
        assert_eq!(
            rand_core::Rng::next_u32(&mut b),
            raw << 1,
            "next_u32 against the raw 31-bit state shifted left by one"
        );
    }
}
