//! The statistics the chapters' tests and experiments need: χ² goodness of fit with pooled cells,
//! histograms, and the summary figures of an estimator (mean, variance, RMSE, efficiency).

mod chi_square;
mod histogram;
mod summary;

pub use chi_square::{ChiSquare, ChiSquareError, chi_square_test, sidak_alpha};
pub use histogram::Histogram2d;
pub use summary::{efficiency, log_log_slope, mean, rmse, variance};
