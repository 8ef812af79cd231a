//! What a chapter offers to the whole-workspace jobs of the `drt` command.
//!
//! Each chapter crate implements [`Chapter`] once. `drt` walks the list of chapters for its
//! subcommands, `drt render` takes the newest chapter's scene format from it, and `drt gallery`
//! and `drt report` call each chapter's figures and experiment, so adding a chapter adds one
//! line to that list (and taking chapters away, as a week's hand-out does, removes lines).

use std::path::{Path, PathBuf};

use clap::{ArgMatches, FromArgMatches};

use crate::cli::{Progress, SceneRenderArgs};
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

    /// The chapter's subcommand of `drt`: its name (`motion-blur`), its line of help and the
    /// arguments of the chapter's own program (see [`subcommand`]).
    fn command(&self) -> clap::Command;

    /// Runs the chapter's subcommand on what `drt` parsed against [`Chapter::command`] (see
    /// [`run_parsed`]).
    ///
    /// # Errors
    /// As the chapter's own program fails.
    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()>;

    /// How the chapter renders a scene file in its format, for a chapter that reads scene
    /// files: `drt render` takes the newest chapter's.
    fn scene_renderer(&self) -> Option<SceneRenderer> {
        None
    }
}

/// A chapter's render of a scene file in its format ([`crate::cli::render_scene_file`]).
pub type SceneRenderer = fn(SceneRenderArgs) -> anyhow::Result<()>;

/// A chapter's subcommand of `drt`: named `name`, described by `about`, with the arguments `A`
/// of the chapter's own program.
#[must_use]
pub fn subcommand<A: clap::Args>(name: &'static str, about: &'static str) -> clap::Command {
    A::augment_args(clap::Command::new(name)).about(about)
}

/// Runs `run` on the arguments `A` that clap parsed into `matches` for [`subcommand`].
///
/// # Errors
/// As `run` fails, or when `matches` were not parsed against `A`'s arguments.
pub fn run_parsed<A: FromArgMatches>(
    matches: &ArgMatches,
    run: impl FnOnce(A) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    run(A::from_arg_matches(matches)?)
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
