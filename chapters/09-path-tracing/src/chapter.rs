//! The chapter as the whole-workspace jobs (`drt gallery`, `drt report`) see it.

use std::path::{Path, PathBuf};

use clap::ArgMatches;
use drt_common::chapter::{Chapter, Experiment, SceneRenderer, run_parsed, subcommand};
use drt_common::cli::{Progress, render_scene_file};

use crate::experiment::{self, Plan};
use crate::{gallery, reference};

/// Chapter 09, path tracing.
#[derive(Debug, Clone, Copy, Default)]
pub struct PathTracing;

impl Chapter for PathTracing {
    fn crate_name(&self) -> &'static str {
        "ch09-path-tracing"
    }

    fn title(&self) -> &'static str {
        "Path tracing"
    }

    fn gallery_steps(&self) -> u64 {
        gallery::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        gallery::write_figures(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        let plan = Plan::default();
        let reference = reference::load()?;
        let rows = experiment::measure(&plan, &reference.image, progress)?;
        let mitsuba = experiment::mitsuba_rows(&plan, &reference.image);
        Ok(Experiment {
            description: experiment::description(&reference.info),
            notes: experiment::notes(&plan, &rows, &mitsuba),
            measurements: rows.into_iter().map(|row| row.measurement).collect(),
        })
    }

    fn command(&self) -> clap::Command {
        subcommand::<crate::Args>("path-tracing", "Chapter 09: path tracing")
    }

    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()> {
        run_parsed(matches, crate::run)
    }

    fn scene_renderer(&self) -> Option<SceneRenderer> {
        Some(render_scene_file::<Self>)
    }
}
