//! The chapter's command line: `render` a scene file, `picture` (the edge or the zone plate, the
//! chapter's analytic test scenes), and the `figures` and `experiment` every chapter has.

use std::path::PathBuf;

use anyhow::Context;
use clap::Subcommand;
use drt_common::cli::{ChapterArgs, Progress};
use drt_common::limits::{check_resolution, check_samples};
use drt_common::output::LinearImage;
use glam::UVec2;

use crate::AntiAliasing;
use crate::filter::FilterName;
use crate::pattern::PatternName;
use crate::scene::SceneName;

/// The chapter's command line.
pub type Args = ChapterArgs<Command>;

/// What the program says it is.
pub const ABOUT: &str = "Anti-aliasing: pixel sample patterns and reconstruction filters";

/// The chapter's own command.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Render the edge or the zone plate seen by the pinhole camera into a PNG or EXR file.
    Picture {
        /// What to render.
        #[arg(long, value_enum, default_value_t = SceneName::Edge)]
        scene: SceneName,
        /// Where in each pixel the samples go.
        #[arg(long, value_enum, default_value_t = PatternName::Stratified)]
        pattern: PatternName,
        /// How samples are weighted into pixels.
        #[arg(long, value_enum, default_value_t = FilterName::Box)]
        filter: FilterName,
        /// Samples per pixel (a square for the stratified pattern).
        #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u32).range(1..))]
        spp: u32,
        /// The seed of the pixels' streams.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// The image's width in pixels.
        #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(1..))]
        width: u32,
        /// The image's height in pixels.
        #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(1..))]
        height: u32,
        /// The output file, `.png` (sRGB) or `.exr` (linear).
        #[arg(long)]
        out: PathBuf,
    },
}

/// Runs the chapter's command line.
///
/// # Errors
/// When the settings are invalid (a non-square spp for the stratified pattern, an image or a
/// sample count beyond the limits on work) or the output cannot be written; all checked before
/// the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&AntiAliasing, picture)
}

/// Renders one of the chapter's analytic pictures.
fn picture(command: Command) -> anyhow::Result<()> {
    match command {
        Command::Picture {
            scene,
            pattern,
            filter,
            spp,
            seed,
            width,
            height,
            out,
        } => {
            let resolution = UVec2::new(width, height);
            check_resolution(resolution)?;
            check_samples(resolution, spp)?;
            LinearImage::check_output(&out)?;
            let pattern = pattern.build(spp, seed)?;
            let progress = Progress::new(0, "render", false);
            let image = scene.render(resolution, &pattern, filter.build(), seed, &progress)?;
            progress.finish();
            image
                .write(&out)
                .with_context(|| format!("cannot save the render to {}", out.display()))?;
            println!("wrote {}", out.display());
            Ok(())
        }
    }
}
