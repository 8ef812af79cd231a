//! The chapter as a program of its own (`render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has) and as the whole-workspace jobs (`drt gallery`,
//! `drt report`) see it.

use std::path::{Path, PathBuf};

use clap::ArgMatches;
use drt_common::chapter::{Chapter, Experiment, SceneRenderer, run_parsed, subcommand};
use drt_common::cli::{ChapterArgs, Progress, render_scene_file};

use crate::experiment::{self, Plan};
use crate::gallery;

/// Chapter 07, fuzzy reflection and refraction.
#[derive(Debug, Clone, Copy, Default)]
pub struct Fuzzy;

/// What the program says it is.
pub const ABOUT: &str =
    "Fuzzy reflection and refraction: the lecture's blur disc, and GGX beside it";

/// The chapter's command line.
pub type Args = ChapterArgs;

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&Fuzzy, |none| match none {})
}

impl Chapter for Fuzzy {
    fn crate_name(&self) -> &'static str {
        "ch07-fuzzy"
    }

    fn title(&self) -> &'static str {
        "Fuzzy reflection and refraction"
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
            measurements: experiment::measure(&plan, progress)?,
            notes: format!(
                "The white furnace of one fuzzy reflection (reflectance 1, radiance 1 from every \
                 direction), {} draws per cell:\n\n{}",
                experiment::FURNACE_DRAWS,
                experiment::furnace_table()
            ),
        })
    }

    fn command(&self) -> clap::Command {
        subcommand::<crate::Args>("fuzzy", "Chapter 07: fuzzy reflection and refraction")
    }

    fn run_command(&self, matches: &ArgMatches) -> anyhow::Result<()> {
        run_parsed(matches, crate::run)
    }

    fn scene_renderer(&self) -> Option<SceneRenderer> {
        Some(render_scene_file::<Self>)
    }
}
