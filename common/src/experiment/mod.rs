//! Speed against error: the measurements every chapter reports, and their CSV, plot and table.
//!
//! A measurement is one strategy at one sample count: the seconds one estimate takes and the RMSE
//! of the estimates against the exact value. Efficiency, `1 / (MSE × seconds)` (pbrt), is the
//! figure that compares strategies: a strategy twice as slow must halve its MSE to break even.

mod files;
mod measurement;
mod table;
mod timing;

pub use files::write_experiment_files;
pub use measurement::{Measurement, convergence_slope, strategies, write_measurements_csv};
pub use table::{efficiency_table, markdown_table};
pub use timing::{TimedEstimates, time_estimates};
