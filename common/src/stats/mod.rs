//! The statistics the chapters' tests and experiments need: χ² goodness of fit with pooled cells,
//! histograms, the summary figures of an estimator (mean, variance, RMSE, efficiency), and renders
//! compared block by block.

mod blocks;
mod chi_square;
mod histogram;
mod summary;

pub use blocks::{block_disagreement, block_means, mean_difference_t};
pub use chi_square::{ChiSquare, ChiSquareError, chi_square_test, sidak_alpha};
pub use histogram::Histogram2d;
pub use summary::{efficiency, log_log_slope, mean, rmse, variance};
