//! The chapter's command line: `render` a scene file in the chapter's format.

use clap::{Parser, Subcommand};
use drt_common::cli::{SceneRenderArgs, render_scene_file};

use crate::gallery;
use crate::scene_file::Format;

/// Chapter 06: reflection and refraction, with a random choice of ray.
#[derive(Debug, Parser)]
#[command(
    name = "ch06-refraction",
    about = "Reflection and refraction: glass, and which ray to trace"
)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The chapter's commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render a scene file in chapter 06's format (chapter 05's with glass and [tracing]).
    Render(SceneRenderArgs),
    /// Write the chapter's figures into a folder.
    Figures {
        /// The folder (created if needed).
        #[arg(long)]
        out: std::path::PathBuf,
    },
}

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Render(render) => render_scene_file::<Format>(render),
        Command::Figures { out } => {
            drt_common::cli::ensure_folder(&out)?;
            let progress =
                drt_common::cli::Progress::new(gallery::FIGURES.len() as u64, "figures", false);
            for path in gallery::write_figures(&out, &progress)? {
                println!("wrote {}", path.display());
            }
            progress.finish();
            Ok(())
        }
    }
}
