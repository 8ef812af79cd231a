//! The serial test: non-overlapping consecutive pairs `(ξ_{2i}, ξ_{2i+1})` counted in a k × k
//! grid, χ² against `pairs / k²` per cell. A generator whose successive numbers depend on each
//! other in a way the grid resolves fails it even when each number alone is uniform.

use drt_common::rng::UnitInterval;
use drt_common::stats::{ChiSquare, ChiSquareError, chi_square_test};
use rand_core::Rng;

use super::uniform_bin;

// ANCHOR: serial_pair_counts
/// Counts `pairs` non-overlapping consecutive pairs of `rng` in a `k × k` grid over the unit
/// square, row by row (row = the second number's bin).
///
/// # Panics
/// If `k` is zero.
pub fn serial_pair_counts<R: Rng + ?Sized>(rng: &mut R, pairs: u64, k: usize) -> Vec<u64> {
    assert!(k > 0, "the serial test needs cells");
    // SOLUTION: the serial test: count non-overlapping consecutive pairs in a grid of cells
    // Two fresh numbers per pair; the second picks the row, the first the column, binned as in 1-D.
    // The tests count every pair once and catch a generator that repeats each number.
    // DETAIL: for each pair draw x = ξ then y = ξ (two fresh numbers: pairs do not overlap),
    // bin each with uniform_bin(·, k) and count cell y_bin · k + x_bin.
    let mut counts = vec![0u64; k * k];
    for _ in 0..pairs {
        let x = uniform_bin(rng.unit_f64(), k);
        let y = uniform_bin(rng.unit_f64(), k);
        counts[y * k + x] += 1;
    }
    counts
    // END SOLUTION
}
// ANCHOR_END: serial_pair_counts

/// Pearson's χ² of `pairs` consecutive pairs in a `k × k` grid against the uniform expectation.
///
/// # Errors
/// When there are too few pairs for two cells of five expected samples each.
///
/// # Panics
/// If `k` is zero.
pub fn serial_pair_test<R: Rng + ?Sized>(
    rng: &mut R,
    pairs: u64,
    k: usize,
) -> Result<ChiSquare, ChiSquareError> {
    let counts = serial_pair_counts(rng, pairs, k);
    let expected = vec![pairs as f64 / (k * k) as f64; k * k];
    chi_square_test(&counts, &expected)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::Lcg64;

    #[test]
    fn counts_every_pair_once() {
        let counts = serial_pair_counts(&mut Lcg64::new(5), 1000, 7);
        assert_eq!(counts.len(), 49, "cells of a 7 × 7 grid");
        assert_eq!(counts.iter().sum::<u64>(), 1000, "pairs counted of 1000");
    }

    #[test]
    fn a_generator_repeating_each_number_fails_the_serial_test() {
        // Each number twice: every pair lands on the diagonal, yet each number is uniform.
        struct Twice(Lcg64, Option<u32>);
        impl rand_core::TryRng for Twice {
            type Error = core::convert::Infallible;
            fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
                Ok(self.1.take().unwrap_or_else(|| {
                    let x = self.0.next_u32();
                    self.1 = Some(x);
                    x
                }))
            }
            fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
                rand_core::utils::next_u64_via_u32(self)
            }
            fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
                rand_core::utils::fill_bytes_via_next_word(dst, || self.try_next_u32())
            }
        }
        let mut twice = Twice(Lcg64::new(9), None);
        let counts = serial_pair_counts(&mut twice, 1000, 4);
        assert_eq!(
            (0..4).map(|i| counts[i * 4 + i]).sum::<u64>(),
            1000,
            "pairs on the diagonal of 1000, each number repeated"
        );
        let mut twice = Twice(Lcg64::new(9), None);
        assert!(
            !serial_pair_test(&mut twice, 10_000, 8)
                .unwrap()
                .accepts(1e-6),
            "serial test of each number twice: expected p below 1e-6, got {:?}",
            serial_pair_test(&mut Twice(Lcg64::new(9), None), 10_000, 8)
        );
    }
}
