//! The 1-D equidistribution test: ξ in `bins` equal bins, χ² against `samples / bins` each.

use drt_common::rng::UnitInterval;
use drt_common::stats::{ChiSquare, ChiSquareError, chi_square_test};
use rand_core::Rng;

// ANCHOR: uniform_bin
/// The bin of ξ among `bins` equal bins of `[0, 1)`.
///
/// `xi` should lie in `[0, 1)` and `bins` must be positive. The index is clamped to the last
/// bin, so that even ξ = 1 (a caller's bug) cannot index past the end.
#[must_use]
#[inline]
pub fn uniform_bin(xi: f64, bins: usize) -> usize {
    // SOLUTION: equal bins of [0, 1): ξ falls in bin ⌊N·ξ⌋ of N, never past the last one
    // The tests check the bin edges, ξ just below 1 in the last bin, and ξ = 1 (a caller's bug).
    // DETAIL: scale ξ by the number of bins and truncate; clamp with .min(bins - 1) so that
    // no index can fall off the end.
    ((xi * bins as f64) as usize).min(bins - 1)
    // END SOLUTION
}
// ANCHOR_END: uniform_bin

/// Counts `samples` numbers ξ of `rng` in `bins` equal bins of `[0, 1)`.
///
/// # Panics
/// If `bins` is zero.
pub fn uniformity_counts<R: Rng + ?Sized>(rng: &mut R, samples: u64, bins: usize) -> Vec<u64> {
    assert!(bins > 0, "the uniformity test needs bins");
    let mut counts = vec![0u64; bins];
    for _ in 0..samples {
        counts[uniform_bin(rng.unit_f64(), bins)] += 1;
    }
    counts
}

/// Pearson's χ² of `samples` numbers of `rng` in `bins` equal bins against the uniform
/// expectation.
///
/// # Errors
/// When there are too few samples for two cells of five expected samples each.
///
/// # Panics
/// If `bins` is zero.
pub fn uniformity_test<R: Rng + ?Sized>(
    rng: &mut R,
    samples: u64,
    bins: usize,
) -> Result<ChiSquare, ChiSquareError> {
    let counts = uniformity_counts(rng, samples, bins);
    let expected = vec![samples as f64 / bins as f64; bins];
    chi_square_test(&counts, &expected)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_split_the_interval_evenly() {
        assert_eq!(uniform_bin(0.0, 10), 0, "bin of 0 among 10");
        assert_eq!(uniform_bin(0.099_999, 10), 0, "bin of 0.099999 among 10");
        assert_eq!(uniform_bin(0.1, 10), 1, "bin of 0.1 among 10");
        assert_eq!(uniform_bin(0.55, 10), 5, "bin of 0.55 among 10");
        assert_eq!(
            uniform_bin(1.0 - f64::EPSILON, 10),
            9,
            "bin of 1 − ε among 10"
        );
        assert_eq!(
            uniform_bin(1.0 - f64::EPSILON / 2.0, 1009),
            1008,
            "bin of 1 − ε/2 among 1009"
        );
        assert_eq!(
            uniform_bin(1.0, 10),
            9,
            "bin of 1 among 10: the last, not past it"
        );
        assert_eq!(uniform_bin(0.75, 4), 3, "bin of 0.75 among 4");
    }

    #[test]
    fn a_constant_generator_fails_uniformity() {
        struct Constant;
        impl rand_core::TryRng for Constant {
            type Error = core::convert::Infallible;
            fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
                Ok(1 << 31)
            }
            fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
                Ok(1 << 63)
            }
            fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
                dst.fill(0);
                Ok(())
            }
        }
        let counts = uniformity_counts(&mut Constant, 100, 4);
        assert_eq!(counts, [0, 0, 100, 0], "counts of a constant 0.5 in 4 bins");
        assert!(
            !uniformity_test(&mut Constant, 1000, 10)
                .unwrap()
                .accepts(0.01),
            "uniformity test of a constant: expected p below 0.01, got {:?}",
            uniformity_test(&mut Constant, 1000, 10)
        );
    }
}
