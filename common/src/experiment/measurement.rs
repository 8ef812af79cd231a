//! One row of a speed-against-error experiment.

use std::path::Path;

use crate::output::{CsvTable, OutputError};
use crate::stats::{efficiency, log_log_slope};

/// One strategy at one sample count.
#[derive(Debug, Clone, PartialEq)]
pub struct Measurement {
    /// The strategy's name, spelt as the command line spells it (`mt19937`, `disc-naive`, …).
    pub strategy: String,
    /// Samples per estimate.
    pub n: u64,
    /// Mean wall-clock seconds per estimate.
    pub seconds: f64,
    /// Root-mean-square error of the estimates against the exact value.
    pub rmse: f64,
}

impl Measurement {
    /// Monte Carlo efficiency `1 / (MSE × seconds)`; infinite for an exact, instant estimate.
    #[must_use]
    pub fn efficiency(&self) -> f64 {
        efficiency(self.rmse * self.rmse, self.seconds)
    }
}

/// The strategies that `rows` measure, each once, in the order they first appear.
#[must_use]
pub fn strategies(rows: &[Measurement]) -> Vec<&str> {
    let mut names: Vec<&str> = Vec::new();
    for m in rows {
        if !names.contains(&m.strategy.as_str()) {
            names.push(&m.strategy);
        }
    }
    names
}

/// The slope of log RMSE against log n over the rows of `strategy` (see
/// [`crate::stats::log_log_slope`]): −1/2 for an unbiased Monte Carlo estimator, near 0 where
/// bias sets an error floor. `None` with fewer than two usable rows.
#[must_use]
pub fn convergence_slope(rows: &[Measurement], strategy: &str) -> Option<f64> {
    let points: Vec<(f64, f64)> = rows
        .iter()
        .filter(|m| m.strategy == strategy)
        .map(|m| (m.n as f64, m.rmse))
        .collect();
    log_log_slope(&points)
}

/// Writes measurements as CSV with the header `strategy,n,seconds,rmse,efficiency`.
///
/// # Errors
/// When the file cannot be written.
pub fn write_measurements_csv(path: &Path, rows: &[Measurement]) -> Result<(), OutputError> {
    let mut table = CsvTable::new(&["strategy", "n", "seconds", "rmse", "efficiency"]);
    for m in rows {
        table.push_row(vec![
            m.strategy.clone(),
            m.n.to_string(),
            format!("{:.6e}", m.seconds),
            format!("{:.6e}", m.rmse),
            format!("{:.6e}", m.efficiency()),
        ]);
    }
    table.write(path)
}
