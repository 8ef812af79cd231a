//! The 3-D serial test: non-overlapping consecutive triples counted in a k × k × k grid, χ²
//! against `triples / k³` per cell. RANDU's triples lie on 15 planes about 0.09 apart, so with
//! cells narrower than that most cells stay empty and the test fails by a huge margin.

use drt_common::rng::UnitInterval;
use drt_common::stats::{ChiSquare, ChiSquareError, chi_square_test};
use rand_core::Rng;

use super::uniform_bin;

/// Counts `triples` non-overlapping consecutive triples of `rng` in a `k × k × k` grid over the
/// unit cube (index `(z·k + y)·k + x`).
///
/// # Panics
/// If `k` is zero.
pub fn cube_counts<R: Rng + ?Sized>(rng: &mut R, triples: u64, k: usize) -> Vec<u64> {
    assert!(k > 0, "the cube test needs cells");
    let mut counts = vec![0u64; k * k * k];
    for _ in 0..triples {
        let x = uniform_bin(rng.unit_f64(), k);
        let y = uniform_bin(rng.unit_f64(), k);
        let z = uniform_bin(rng.unit_f64(), k);
        counts[(z * k + y) * k + x] += 1;
    }
    counts
}

/// Pearson's χ² of `triples` consecutive triples in a `k × k × k` grid against the uniform
/// expectation.
///
/// # Errors
/// When there are too few triples for two cells of five expected samples each.
///
/// # Panics
/// If `k` is zero.
pub fn cube_test<R: Rng + ?Sized>(
    rng: &mut R,
    triples: u64,
    k: usize,
) -> Result<ChiSquare, ChiSquareError> {
    let counts = cube_counts(rng, triples, k);
    let cells = k * k * k;
    chi_square_test(&counts, &vec![triples as f64 / cells as f64; cells])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::Lcg64;

    #[test]
    fn counts_every_triple_once() {
        let counts = cube_counts(&mut Lcg64::new(3), 500, 5);
        assert_eq!(counts.len(), 125, "cells of a 5 × 5 × 5 grid");
        assert_eq!(counts.iter().sum::<u64>(), 500, "triples counted of 500");
    }
}
