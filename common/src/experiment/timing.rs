//! Timing repeated, independently seeded estimates.

use std::time::Instant;

use crate::stats::rmse;

/// The outcome of running one estimator over many independent seeds.
#[derive(Debug, Clone, PartialEq)]
pub struct TimedEstimates {
    /// Mean wall-clock seconds per estimate.
    pub seconds: f64,
    /// RMSE of the estimates against the exact value.
    pub rmse: f64,
}

/// Runs `estimate(repetition)` for `repetitions` repetitions and measures the RMSE of the results
/// against `exact` and the mean time of one estimate.
///
/// Each repetition should seed its own stream from its index, so that the estimates are
/// independent and the run reproducible.
pub fn time_estimates(
    repetitions: u64,
    exact: f64,
    mut estimate: impl FnMut(u64) -> f64,
) -> TimedEstimates {
    let start = Instant::now();
    let estimates: Vec<f64> = (0..repetitions).map(&mut estimate).collect();
    let seconds = start.elapsed().as_secs_f64() / repetitions.max(1) as f64;
    TimedEstimates {
        seconds,
        rmse: rmse(&estimates, exact),
    }
}
