//! The chapter's command line: `render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has.

use clap::{Parser, Subcommand};
use drt_common::cli::{ChapterJob, SceneRenderArgs, render_scene_file};

use crate::AreaLights;
use crate::scene_file::Format;

/// Chapter 08: area lights and soft shadows.
#[derive(Debug, Parser)]
#[command(
    name = "ch08-area-lights",
    about = "Area lights and soft shadows: the light's area sampled, the Cornell box"
)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The chapter's commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene file in chapter 08's format (chapter 07's with area lights).
    Render(SceneRenderArgs),
    /// The chapter's figures and speed-against-error experiment, as every chapter has them.
    #[command(flatten)]
    Job(ChapterJob),
}

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Render(render) => render_scene_file::<Format>(render),
        Command::Job(job) => job.run(&AreaLights),
    }
}
