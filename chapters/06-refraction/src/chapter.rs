//! The chapter as a program of its own (`render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has) and as the whole-workspace jobs (`drt gallery`,
//! `drt report`) see it.

use std::path::{Path, PathBuf};

use clap::ArgMatches;
use drt_common::chapter::{Chapter, Experiment, SceneRenderer, run_parsed, subcommand};
use drt_common::cli::{ChapterArgs, Progress, render_scene_file};

use crate::experiment::{self, Plan};
use crate::gallery;

/// Chapter 06, reflection and refraction.
#[derive(Debug, Clone, Copy, Default)]
pub struct Refraction;

/// What the program says it is.
pub const ABOUT: &str = "Reflection and refraction: glass, and which ray to trace";

/// The chapter's command line.
pub type Args = ChapterArgs;

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&Refraction, |none| match none {})
}

impl Chapter for Refraction {
    fn crate_name(&self) -> &'static str {
        "ch06-refraction"
    }

    fn title(&self) -> &'static str {
        "Reflection and refraction"
    }

    fn gallery_steps(&self) -> u64 {
        gallery::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        gallery::write_figures(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        let plan = Plan::default();
        let (measurements, counts) = experiment::measure(&plan, progress)?;
        Ok(Experiment {
            description: experiment::description(&plan),
            measurements,
            notes: format!(
                "{}\n\n{}\n",
                experiment::rays_note(&counts),
                experiment::schlick_note()
            ),
        })
    }

    fn command(&self) -> clap::Command {
        subcommand::<crate::Args>(
            "refraction",
            "Chapter 06: reflection and refraction, with a random choice of ray",
        )
    }

    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()> {
        run_parsed(matches, crate::run)
    }

    fn scene_renderer(&self) -> Option<SceneRenderer> {
        Some(render_scene_file::<Self>)
    }
}
