//! The chapter's command line: `render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has.

use drt_common::cli::ChapterArgs;

use crate::DepthOfField;

/// The chapter's command line.
pub type Args = ChapterArgs;

/// What the program says it is.
pub const ABOUT: &str = "Depth of field: the thin lens in front of the pinhole's film";

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&DepthOfField, |none| match none {})
}
