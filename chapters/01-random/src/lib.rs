//! Chapter 01 — random numbers: speed against evenness.

use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand};
use drt_common::chapter::{Chapter, Experiment};
use drt_common::cli::Progress;

/// Chapter 01: pseudo-random number generators.
#[derive(Debug, Parser)]
#[command(name = "ch01-random", about = "Random numbers: speed against evenness")]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The chapter's commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print a generator's raw 32-bit outputs, one decimal number per line.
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
pub struct Random;

impl Chapter for Random {
    fn crate_name(&self) -> &'static str {
        "ch01-random"
    }

    fn title(&self) -> &'static str {
        "Random numbers"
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
