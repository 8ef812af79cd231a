//! Chapter 02 — shape sampling: naive against uniform.

use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand};
use drt_common::chapter::{Chapter, Experiment};
use drt_common::cli::Progress;

/// Chapter 02: sampling points on shapes.
#[derive(Debug, Parser)]
#[command(
    name = "ch02-sampling",
    about = "Shape sampling: naive against uniform"
)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The chapter's commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print samples of a shape as CSV x,y.
    Dump,
}

/// Runs the chapter's command line.
///
/// # Errors
/// When the command fails.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Dump => Ok(()),
    }
}

/// The chapter as the whole-workspace jobs see it.
pub struct Sampling;

impl Chapter for Sampling {
    fn crate_name(&self) -> &'static str {
        "ch02-sampling"
    }

    fn title(&self) -> &'static str {
        "Shape sampling"
    }

    fn gallery_steps(&self) -> u64 {
        0
    }

    fn gallery(&self, _dir: &Path, _progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        Ok(Vec::new())
    }

    fn experiment(&self, _progress: &Progress) -> anyhow::Result<Experiment> {
        Ok(Experiment {
            description: String::new(),
            measurements: Vec::new(),
        })
    }
}
