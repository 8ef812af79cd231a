//! The chapter's command line: `render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has.

use std::path::PathBuf;

use clap::{Parser, Subcommand};
use drt_common::cli::{ChapterJob, Progress, SceneRenderArgs, ensure_folder, render_scene_file};

use crate::AreaLights;
use crate::reference;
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
    /// Render the Cornell box's converged reference again, which the experiment measures
    /// against, and write it with how it was made.
    Reference(ReferenceArgs),
    /// The chapter's figures and speed-against-error experiment, as every chapter has them.
    #[command(flatten)]
    Job(ChapterJob),
}

/// Where and how finely to render the reference.
#[derive(Debug, clap::Args)]
pub struct ReferenceArgs {
    /// The folder to write `cornell-box.exr` and `cornell-box.toml` into; the chapter's
    /// `reference` folder, which the experiment reads, when absent.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Samples per pixel of each of the two halves (a square).
    #[arg(long, default_value_t = reference::HALF_SPP)]
    pub spp: u32,
    /// Show no progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Render(render) => render_scene_file::<Format>(render),
        Command::Reference(args) => {
            // Refuse a count the pattern cannot take before any folder is made.
            reference::strategy().pattern.build(args.spp, 0)?;
            let dir = args.out.unwrap_or_else(reference::folder);
            ensure_folder(&dir)?;
            let progress = Progress::new(0, "reference", args.quiet);
            let made = reference::render(args.spp, &progress)?;
            progress.finish();
            reference::write(&made, &dir)?;
            println!(
                "wrote the reference into {} (its own RMSE about {:.2e})",
                dir.display(),
                made.info.own_rmse
            );
            Ok(())
        }
        Command::Job(job) => job.run(&AreaLights),
    }
}
