//! RANDU, IBM's generator of the 1960s: `x_{n+1} = 65539·x_n mod 2^31`, from an odd seed.
//!
//! Its multiplier `2^16 + 3` was chosen because it is cheap, and it is the cautionary tale of
//! the field: squaring gives `x_{n+2} = 6·x_{n+1} − 9·x_n (mod 2^31)`, so every consecutive
//! triple of normalised outputs satisfies `9x − 6y + z ∈ ℤ` and lies on one of 15 parallel
//! planes (Marsaglia, "Random numbers fall mainly in the planes", PNAS 61(1), 1968). The
//! modulus is a power of two, so the period is only 2^29 and every output is odd.

use super::{Generator, SeedError, impl_try_rng};

/// RANDU's multiplier, `2^16 + 3`.
pub const MULTIPLIER: u32 = 65_539;
/// The modulus 2^31, as a mask.
const MASK: u32 = 0x7fff_ffff;

/// The RANDU generator; its raw output is the state `x_n`, an odd number below 2^31.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Randu {
    state: u32,
}

impl Randu {
    /// RANDU started at `seed`.
    ///
    /// # Errors
    /// When `seed` is even or not below 2^31 (even seeds shorten the period and a multiple of
    /// 2^31 is stuck at zero).
    pub fn new(seed: u64) -> Result<Self, SeedError> {
        match u32::try_from(seed) {
            Ok(state) if state % 2 == 1 && state <= MASK => Ok(Self { state }),
            _ => Err(SeedError {
                generator: "randu",
                seed,
                rule: "an odd seed below 2^31 (1, 3, 5, …, 2147483647)",
            }),
        }
    }
}

// ANCHOR: randu
impl Generator for Randu {
    fn output_bits(&self) -> u32 {
        31
    }

    #[inline]
    fn next_raw(&mut self) -> u32 {
        // SOLUTION: RANDU's step x_{n+1} = 65539·x_n mod 2³¹: a power-of-two modulus is cheap
        // 32-bit arithmetic wraps modulo 2³² already; 2³¹ keeps one bit fewer.
        // The tests check the powers of 65539 from seed 1, and that every output stays odd.
        // DETAIL: x_{n+1} = 65539·x_n mod 2^31. A wrapping u32 multiply already reduces
        // mod 2^32; masking with 0x7fff_ffff finishes the reduction mod 2^31.
        self.state = self.state.wrapping_mul(MULTIPLIER) & MASK;
        self.state
        // END SOLUTION
    }
}
// ANCHOR_END: randu

impl_try_rng!(Randu);

#[cfg(test)]
mod tests {
    use super::*;

    /// For failure messages: the index of the first even output among the first `count`.
    fn first_even_output(seed: u64, count: usize) -> Option<usize> {
        let mut g = Randu::new(seed).ok()?;
        (0..count).position(|_| g.next_raw() % 2 == 0)
    }

    #[test]
    fn seed_one_gives_the_powers_of_65539() {
        let mut g = Randu::new(1).unwrap();
        assert_eq!(g.next_raw(), 65_539, "first output from seed 1: 65539");
        assert_eq!(
            g.next_raw(),
            393_225,
            "second output from seed 1: 65539² mod 2^31"
        );
        assert_eq!(
            g.next_raw(),
            1_769_499,
            "third output from seed 1: 65539³ mod 2^31"
        );
    }

    #[test]
    fn period_is_two_to_the_twenty_ninth() {
        // The multiplicative order of 65539 modulo 2^31: a^(2^29) ≡ 1 but a^(2^28) ≢ 1.
        let order_divides = |log2: u32| {
            let mut a = MULTIPLIER;
            for _ in 0..log2 {
                a = a.wrapping_mul(a) & MASK;
            }
            a == 1
        };
        assert!(
            order_divides(29),
            "65539^(2^29) mod 2^31: expected 1, got {}",
            (0..29).fold(MULTIPLIER, |a, _| a.wrapping_mul(a) & MASK)
        );
        assert!(
            !order_divides(28),
            "65539^(2^28) mod 2^31: expected anything but 1, got 1 (a period of 2^28 at most)"
        );
    }

    #[test]
    fn every_output_is_odd() {
        let mut g = Randu::new(12_345).unwrap();
        assert!(
            (0..10_000).all(|_| g.next_raw() % 2 == 1),
            "seed 12345: expected every output to be odd, got an even one at output {}",
            first_even_output(12_345, 10_000).unwrap_or_default()
        );
    }

    #[test]
    fn even_or_large_seeds_are_refused() {
        for seed in [0, 2, 1 << 31, (1 << 31) + 1, u64::MAX] {
            assert_eq!(
                Randu::new(seed).unwrap_err().seed,
                seed,
                "seed carried by the error"
            );
        }
        assert!(
            Randu::new(u64::from(MASK)).is_ok(),
            "seed 2^31 − 1, the largest valid: expected a generator, got {:?}",
            Randu::new(u64::from(MASK)).err()
        );
    }
}
