//! Pearson's χ² goodness-of-fit test of observed counts against expected counts.
//!
//! As Mitsuba 3's `ChiSquareTest` does, cells expecting fewer than five samples are pooled
//! (χ² is only χ²-distributed when every cell expects a handful), and a sample in a cell that
//! expects none fails the test outright: no p-value can excuse a sample where the pdf is zero.

use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The smallest expected count a cell may have before it is pooled.
const MIN_EXPECTED: f64 = 5.0;

/// The outcome of a χ² test.
#[derive(Debug, Clone, PartialEq)]
pub struct ChiSquare {
    /// Pearson's statistic `Σ (observed − expected)² / expected` over the pooled cells.
    pub statistic: f64,
    /// Degrees of freedom: the number of pooled cells less one.
    pub degrees_of_freedom: usize,
    /// The probability of a statistic at least this large if the counts follow the expectation.
    pub p_value: f64,
    /// How many of the original cells were merged into the pool of small cells.
    pub pooled_cells: usize,
}

impl ChiSquare {
    /// Whether the counts are consistent with the expectation at significance `alpha`
    /// (the hypothesis is rejected when `p < alpha`).
    #[must_use]
    pub fn accepts(&self, alpha: f64) -> bool {
        self.p_value >= alpha
    }
}

/// Why a χ² test could not be computed or failed outright.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ChiSquareError {
    /// The two slices differ in length.
    #[error("{observed} observed cells against {expected} expected cells")]
    LengthMismatch {
        /// Length of the observed counts.
        observed: usize,
        /// Length of the expected counts.
        expected: usize,
    },
    /// An expected count is negative or not finite.
    #[error("cell {cell} expects {value} samples: expected counts must be finite and non-negative")]
    InvalidExpectation {
        /// The offending cell.
        cell: usize,
        /// Its expected count.
        value: f64,
    },
    /// A sample landed in a cell whose expected count is zero.
    #[error(
        "cell {cell} holds {observed} samples but expects none: the sampler leaves its pdf's support"
    )]
    SampleInZeroPdfCell {
        /// The offending cell.
        cell: usize,
        /// How many samples it holds.
        observed: u64,
    },
    /// After pooling, fewer than two cells are left.
    #[error("only {cells} cell(s) left after pooling: use more samples or fewer cells")]
    TooFewCells {
        /// Cells left after pooling.
        cells: usize,
    },
}

/// Pearson's χ² test of `observed` counts against `expected` counts, with cells expecting fewer
/// than five samples pooled together.
///
/// # Errors
/// See [`ChiSquareError`]: mismatched lengths, invalid expectations, samples in zero-pdf cells,
/// or too few cells after pooling.
pub fn chi_square_test(observed: &[u64], expected: &[f64]) -> Result<ChiSquare, ChiSquareError> {
    if observed.len() != expected.len() {
        return Err(ChiSquareError::LengthMismatch {
            observed: observed.len(),
            expected: expected.len(),
        });
    }
    for (cell, (&o, &e)) in observed.iter().zip(expected).enumerate() {
        if !e.is_finite() || e < 0.0 {
            return Err(ChiSquareError::InvalidExpectation { cell, value: e });
        }
        if e == 0.0 && o > 0 {
            return Err(ChiSquareError::SampleInZeroPdfCell { cell, observed: o });
        }
    }

    // Smallest expectations first, so the pool takes the small cells and then, if it is still
    // too small, the next smallest regular ones.
    let mut order: Vec<usize> = (0..expected.len()).filter(|&i| expected[i] > 0.0).collect();
    order.sort_by(|&a, &b| expected[a].total_cmp(&expected[b]));

    let (mut pool_o, mut pool_e, mut pooled_cells) = (0.0, 0.0, 0);
    let mut statistic = 0.0;
    let mut cells = 0;
    for &i in &order {
        let (o, e) = (observed[i] as f64, expected[i]);
        if e < MIN_EXPECTED || (pooled_cells > 0 && pool_e < MIN_EXPECTED) {
            pool_o += o;
            pool_e += e;
            pooled_cells += 1;
        } else {
            statistic += (o - e) * (o - e) / e;
            cells += 1;
        }
    }
    if pooled_cells > 0 {
        statistic += (pool_o - pool_e) * (pool_o - pool_e) / pool_e;
        cells += 1;
    }
    if cells < 2 {
        return Err(ChiSquareError::TooFewCells { cells });
    }
    let degrees_of_freedom = cells - 1;
    let distribution =
        ChiSquared::new(degrees_of_freedom as f64).expect("degrees of freedom are positive");
    Ok(ChiSquare {
        statistic,
        degrees_of_freedom,
        p_value: distribution.sf(statistic),
        pooled_cells,
    })
}

/// The per-test significance that keeps the chance of any false rejection among `tests`
/// independent tests at `alpha` (Šidák's correction, as Mitsuba 3 applies it).
#[must_use]
pub fn sidak_alpha(alpha: f64, tests: u32) -> f64 {
    1.0 - (1.0 - alpha).powf(1.0 / f64::from(tests))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perfect_fit_has_p_value_one() {
        let r = chi_square_test(&[10, 20, 30], &[10.0, 20.0, 30.0]).unwrap();
        assert_eq!(r.statistic, 0.0);
        assert_eq!(r.degrees_of_freedom, 2);
        assert!((r.p_value - 1.0).abs() < 1e-12);
    }

    #[test]
    fn statistic_and_p_value_match_a_hand_computation() {
        // χ² = (60−50)²/50 + (40−50)²/50 = 4 with one degree of freedom: p = 0.0455.
        let r = chi_square_test(&[60, 40], &[50.0, 50.0]).unwrap();
        assert!((r.statistic - 4.0).abs() < 1e-12);
        assert!(
            (r.p_value - 0.045_500_263_896).abs() < 1e-9,
            "{}",
            r.p_value
        );
        assert!(r.accepts(0.01) && !r.accepts(0.05));
    }

    #[test]
    fn small_cells_are_pooled() {
        let r = chi_square_test(&[2, 1, 3, 50, 44], &[2.0, 2.0, 2.0, 47.0, 47.0]).unwrap();
        assert_eq!(r.pooled_cells, 3);
        assert_eq!(r.degrees_of_freedom, 2);
    }

    #[test]
    fn a_sample_where_the_pdf_is_zero_fails() {
        let err = chi_square_test(&[5, 1], &[6.0, 0.0]).unwrap_err();
        assert_eq!(
            err,
            ChiSquareError::SampleInZeroPdfCell {
                cell: 1,
                observed: 1
            }
        );
    }

    #[test]
    fn invalid_input_is_an_error() {
        assert!(matches!(
            chi_square_test(&[1], &[1.0, 2.0]),
            Err(ChiSquareError::LengthMismatch { .. })
        ));
        assert!(matches!(
            chi_square_test(&[1, 1], &[f64::NAN, 2.0]),
            Err(ChiSquareError::InvalidExpectation { .. })
        ));
        assert!(matches!(
            chi_square_test(&[1, 1], &[1.0, 1.0]),
            Err(ChiSquareError::TooFewCells { cells: 1 })
        ));
    }

    #[test]
    fn sidak_correction_shrinks_alpha() {
        assert!((sidak_alpha(0.01, 1) - 0.01).abs() < 1e-15);
        let a = sidak_alpha(0.01, 10);
        assert!(a < 0.001_01 && a > 0.001);
    }
}
