//! The chapter's command line: `render` a scene file in the chapter's format, `reference`, and
//! the `figures` and `experiment` every chapter has.

use std::path::PathBuf;

use clap::Subcommand;
use drt_common::cli::{ChapterArgs, Progress, ensure_folder};

use crate::PathTracing;
use crate::reference;

/// The chapter's command line.
pub type Args = ChapterArgs<Command>;

/// What the program says it is.
pub const ABOUT: &str =
    "Path tracing: the rendering equation, by the lobe, by light samples, and both weighed";

/// The chapter's own command.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render the path-traced Cornell box's converged reference again, which the experiment
    /// measures against, and write it with how it was made.
    Reference(ReferenceArgs),
}

/// Where and how finely to render the reference.
#[derive(Debug, clap::Args)]
pub struct ReferenceArgs {
    /// The folder to write `cornell-box-path.exr` and `cornell-box-path.toml` into; the
    /// chapter's `reference` folder, which the experiment reads, when absent.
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
    args.run(&PathTracing, reference)
}

/// Renders the reference again.
fn reference(command: Command) -> anyhow::Result<()> {
    match command {
        Command::Reference(args) => {
            let side = args.spp.isqrt();
            anyhow::ensure!(
                args.spp > 0 && side * side == args.spp,
                "--spp {}: the box's pixels are stratified, so a square (1, 4, 9, 16, …)",
                args.spp
            );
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
    }
}
