//! What a chapter offers to the whole-workspace jobs of the `drt` command.
//!
//! Each chapter crate implements [`Chapter`] once; `drt gallery` and `drt report` walk the list
//! of chapters and call these two methods, so adding a chapter adds one line to that list.

use std::path::{Path, PathBuf};

use crate::cli::Progress;
use crate::experiment::Measurement;

/// A chapter of the lecture, as the whole-workspace jobs see it.
pub trait Chapter: Sync {
    /// The chapter's crate name, which names its files in the gallery and the report
    /// (for example `ch01-random`).
    fn crate_name(&self) -> &'static str;

    /// The chapter's title as the book and the report print it.
    fn title(&self) -> &'static str;

    /// How many steps [`Chapter::gallery`] reports to its progress bar.
    fn gallery_steps(&self) -> u64;

    /// Writes every figure of the chapter into `dir` (which exists) and returns their paths.
    ///
    /// # Errors
    /// When a figure cannot be computed or written.
    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>>;

    /// Runs the chapter's speed-against-error experiment: for each competing strategy, error
    /// against time at growing sample counts.
    ///
    /// # Errors
    /// When the experiment cannot be run.
    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment>;
}

/// The outcome of a chapter's speed-against-error experiment.
#[derive(Debug, Clone)]
pub struct Experiment {
    /// What is being estimated, and what the error is measured against.
    pub description: String,
    /// One row per (strategy, sample count).
    pub measurements: Vec<Measurement>,
    /// Further Markdown printed after the tables (for example a chapter's performance figures);
    /// empty for none.
    pub notes: String,
}
