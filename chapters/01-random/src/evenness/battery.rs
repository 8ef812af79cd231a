//! The chapter's tests as one battery, at the sizes the test suite uses, for one generator.

use std::fmt;

use drt_common::stats::{ChiSquare, ChiSquareError};

use super::lattice::consecutive_triples;
use super::{cube_test, distinct_planes, serial_pair_test, uniformity_test};
use crate::generators::{AnyRng, RngName, SeedError};

/// 1-D: numbers drawn, and bins (a prime, so that bin edges avoid binary fractions).
pub const SAMPLES: u64 = 1_000_000;
/// 1-D: equal bins of `[0, 1)`.
pub const BINS: usize = 1009;
/// 2-D: non-overlapping consecutive pairs drawn (about 126 per cell).
pub const PAIRS: u64 = 500_000;
/// 2-D: cells per side of the grid.
pub const PAIR_GRID: usize = 63;
/// 3-D: non-overlapping consecutive triples drawn (about 32 per cell).
pub const TRIPLES: u64 = 300_000;
/// 3-D: cells per side; 1/21 ≈ 0.048 is narrower than the 0.092 between RANDU's planes.
pub const CUBE_GRID: usize = 21;
/// Triples whose plane offsets are examined.
pub const PLANE_TRIPLES: usize = 100_000;

/// The outcome of every evenness test for one generator and seed; each test starts the
/// generator afresh from the seed.
#[derive(Debug, Clone, PartialEq)]
pub struct Battery {
    /// The 1-D equidistribution test.
    pub uniformity: ChiSquare,
    /// The 2-D serial test.
    pub serial_pairs: ChiSquare,
    /// The 3-D cube test.
    pub cube: ChiSquare,
    /// RANDU's planes that the triples lie on, or `None` if some triple lies on none of them.
    pub planes: Option<Vec<i64>>,
}

/// Why the battery could not run.
#[derive(Debug, Clone, PartialEq)]
pub enum BatteryError {
    /// The seed breaks the generator's rule.
    Seed(SeedError),
    /// A χ² test could not be computed.
    ChiSquare(ChiSquareError),
}

impl fmt::Display for BatteryError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Seed(e) => e.fmt(f),
            Self::ChiSquare(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for BatteryError {}

impl From<SeedError> for BatteryError {
    fn from(e: SeedError) -> Self {
        Self::Seed(e)
    }
}

impl From<ChiSquareError> for BatteryError {
    fn from(e: ChiSquareError) -> Self {
        Self::ChiSquare(e)
    }
}

/// Runs every test of the battery on `name` seeded with `seed`.
///
/// # Errors
/// When the seed breaks the generator's rule.
pub fn run_battery(name: RngName, seed: u64) -> Result<Battery, BatteryError> {
    let fresh = || -> Result<AnyRng, SeedError> { name.build(seed) };
    Ok(Battery {
        uniformity: uniformity_test(&mut fresh()?, SAMPLES, BINS)?,
        serial_pairs: serial_pair_test(&mut fresh()?, PAIRS, PAIR_GRID)?,
        cube: cube_test(&mut fresh()?, TRIPLES, CUBE_GRID)?,
        planes: distinct_planes(&consecutive_triples(&mut fresh()?, PLANE_TRIPLES)),
    })
}

impl fmt::Display for Battery {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let rows = [
            ("1-D uniformity", &self.uniformity),
            ("2-D serial pairs", &self.serial_pairs),
            ("3-D cube", &self.cube),
        ];
        for (test, r) in rows {
            // A p-value below f64's range comes back as 0; say so rather than print "p = 0".
            let p = if r.p_value > 0.0 {
                format!("= {:.4e}", r.p_value)
            } else {
                "< 1e-300".to_owned()
            };
            writeln!(
                f,
                "{test:<17} χ² = {:>12.1}  dof = {:>5}  p {p}",
                r.statistic, r.degrees_of_freedom
            )?;
        }
        match &self.planes {
            Some(planes) => writeln!(
                f,
                "RANDU's planes    every triple has 9x − 6y + z an integer: {} planes, {:?}",
                planes.len(),
                planes
            ),
            None => writeln!(f, "RANDU's planes    the triples do not lie on them"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_seed_is_an_error_not_a_panic() {
        let err = run_battery(RngName::Randu, 8).unwrap_err();
        assert!(
            matches!(err, BatteryError::Seed(_)),
            "randu seed 8: expected a seed error, got \"{err}\""
        );
    }
}
