//! The chapter as the whole-workspace jobs (`drt gallery`, `drt report`) see it.

use std::path::{Path, PathBuf};

use clap::ArgMatches;
use drt_common::chapter::{Chapter, Experiment, run_parsed, subcommand};
use drt_common::cli::Progress;

use crate::{experiment, gallery};

/// Chapter 01, random numbers.
pub struct Random;

impl Chapter for Random {
    fn crate_name(&self) -> &'static str {
        "ch01-random"
    }

    fn title(&self) -> &'static str {
        "Random numbers"
    }

    fn gallery_steps(&self) -> u64 {
        gallery::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        gallery::write_figures(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        Ok(experiment::run(progress))
    }

    fn command(&self) -> clap::Command {
        subcommand::<crate::Args>(
            "random",
            "Chapter 01: random numbers, speed against evenness",
        )
    }

    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()> {
        run_parsed(matches, crate::run)
    }
}
