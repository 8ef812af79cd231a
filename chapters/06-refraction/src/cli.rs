//! The chapter's command line: `render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has.

use drt_common::cli::ChapterArgs;

use crate::Refraction;

/// The chapter's command line.
pub type Args = ChapterArgs;

/// What the program says it is.
pub const ABOUT: &str = "Reflection and refraction: glass, and which ray to trace";

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&Refraction, |none| match none {})
}
