//! The chapter as the whole-workspace jobs (`drt gallery`, `drt report`) see it.

use std::path::{Path, PathBuf};

use clap::ArgMatches;
use drt_common::chapter::{Chapter, Experiment, SceneRenderer, run_parsed, subcommand};
use drt_common::cli::{Progress, render_scene_file};

use crate::experiment::throughput::{self, ThroughputPlan};
use crate::experiment::{self, Plan};
use crate::gallery;

/// Chapter 03, anti-aliasing with pixel patterns and filters: its jobs, and its scene format.
#[derive(Debug, Clone, Copy, Default)]
pub struct AntiAliasing;

impl Chapter for AntiAliasing {
    fn crate_name(&self) -> &'static str {
        "ch03-antialiasing"
    }

    fn title(&self) -> &'static str {
        "Anti-aliasing"
    }

    fn gallery_steps(&self) -> u64 {
        gallery::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        gallery::write_figures(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        let plan = Plan::default();
        let measurements = experiment::measure(&plan, progress)?;
        let throughput = throughput::measure(&ThroughputPlan::default(), progress)?;
        Ok(Experiment {
            description: experiment::description(&plan),
            measurements,
            notes: throughput.markdown(),
        })
    }

    fn command(&self) -> clap::Command {
        subcommand::<crate::Args>(
            "antialiasing",
            "Chapter 03: anti-aliasing with pixel filters",
        )
    }

    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()> {
        run_parsed(matches, crate::run)
    }

    fn scene_renderer(&self) -> Option<SceneRenderer> {
        Some(render_scene_file::<Self>)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gallery_writes_one_file_per_step() {
        let dir = tempfile::tempdir().unwrap();
        let written = AntiAliasing
            .gallery(dir.path(), &Progress::hidden())
            .unwrap();
        assert_eq!(
            written.len() as u64,
            AntiAliasing.gallery_steps(),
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
