//! The chapter as the whole-workspace jobs (`drt gallery`, `drt report`) see it.

use std::path::{Path, PathBuf};

use clap::ArgMatches;
use drt_common::chapter::{Chapter, Experiment, run_parsed, subcommand};
use drt_common::cli::Progress;

use crate::experiment::{self, Plan};
use crate::gallery;

/// Chapter 02, shape sampling.
pub struct Sampling;

impl Chapter for Sampling {
    fn crate_name(&self) -> &'static str {
        "ch02-sampling"
    }

    fn title(&self) -> &'static str {
        "Shape sampling"
    }

    fn gallery_steps(&self) -> u64 {
        gallery::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        gallery::write_figures(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        let plan = Plan::default();
        Ok(Experiment {
            description: experiment::description(&plan),
            measurements: experiment::measure(&plan, progress),
            notes: String::new(),
        })
    }

    fn command(&self) -> clap::Command {
        subcommand::<crate::Args>(
            "sampling",
            "Chapter 02: sampling shapes, naive against uniform",
        )
    }

    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()> {
        run_parsed(matches, crate::run)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gallery_writes_one_file_per_step() {
        let dir = tempfile::tempdir().unwrap();
        let written = Sampling.gallery(dir.path(), &Progress::hidden()).unwrap();
        assert_eq!(
            written.len() as u64,
            Sampling.gallery_steps(),
            "files written against gallery steps"
        );
        for (path, name) in written.iter().zip(gallery::FIGURES) {
            assert_eq!(path, &dir.path().join(name), "path of figure {name}");
            assert!(
                path.is_file(),
                "expected a file at {}, got none",
                path.display()
            );
        }
    }
}
