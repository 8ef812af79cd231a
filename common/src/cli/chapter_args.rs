//! The command line of a chapter that reads scene files, written once: `render SCENE.toml` in
//! the chapter's format, the `figures` and `experiment` every chapter has, and whatever commands
//! of its own the chapter adds.

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};

use super::{ChapterJob, SceneRenderArgs, render_scene_file};
use crate::chapter::Chapter;
use crate::scene::SceneFormat;

/// A chapter's command line: one of its commands. `X` are the chapter's own commands besides
/// the shared ones ([`NoCommands`] for none).
#[derive(Debug, Parser)]
pub struct ChapterArgs<X: Subcommand = NoCommands> {
    /// What to do.
    #[command(subcommand)]
    pub command: ChapterCommand<X>,
}

/// The commands of a chapter that reads scene files.
#[derive(Debug, Subcommand)]
pub enum ChapterCommand<X: Subcommand = NoCommands> {
    /// Render a scene file in the chapter's format into an image.
    Render(SceneRenderArgs),
    /// The chapter's own commands.
    #[command(flatten)]
    Own(X),
    /// The chapter's figures and speed-against-error experiment, as every chapter has them.
    #[command(flatten)]
    Job(ChapterJob),
}

/// No commands of a chapter's own.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NoCommands {}

impl FromArgMatches for NoCommands {
    fn from_arg_matches(matches: &clap::ArgMatches) -> Result<Self, clap::Error> {
        Err(clap::Error::raw(
            clap::error::ErrorKind::InvalidSubcommand,
            format!("no command {:?}", matches.subcommand_name()),
        ))
    }

    fn update_from_arg_matches(&mut self, _matches: &clap::ArgMatches) -> Result<(), clap::Error> {
        match *self {}
    }
}

impl Subcommand for NoCommands {
    fn augment_subcommands(command: clap::Command) -> clap::Command {
        command
    }

    fn augment_subcommands_for_update(command: clap::Command) -> clap::Command {
        command
    }

    fn has_subcommand(_name: &str) -> bool {
        false
    }
}

impl<X: Subcommand> ChapterArgs<X> {
    /// The arguments of the process, parsed for the chapter's own program `name` (its crate),
    /// described by `about`; clap's message and exit for a wrong one.
    #[must_use]
    pub fn parse_for(name: &'static str, about: &'static str) -> Self {
        let matches = Self::command().name(name).about(about).get_matches();
        Self::from_arg_matches(&matches).unwrap_or_else(|e| e.exit())
    }

    /// Runs the command: `render` in format `F`, a shared job of `F`'s [`Chapter`], or one of
    /// the chapter's own through `own`.
    ///
    /// # Errors
    /// When the scene, an override or the output is refused, all before any render; or as
    /// `own` fails.
    pub fn run<F: SceneFormat + Chapter>(
        self,
        chapter: &F,
        own: impl FnOnce(X) -> anyhow::Result<()>,
    ) -> anyhow::Result<()> {
        match self.command {
            ChapterCommand::Render(args) => render_scene_file::<F>(args),
            ChapterCommand::Own(command) => own(command),
            ChapterCommand::Job(job) => job.run(chapter),
        }
    }
}
