//! The chapter's command line: `render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has.

use drt_common::cli::ChapterArgs;

use crate::MotionBlur;

/// The chapter's command line.
pub type Args = ChapterArgs;

/// What the program says it is.
pub const ABOUT: &str = "Motion blur: a time per ray, or strobed images superimposed";

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&MotionBlur, |none| match none {})
}
