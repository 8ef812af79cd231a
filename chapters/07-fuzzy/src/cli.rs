//! The chapter's command line: `render` a scene file in the chapter's format, and the
//! `figures` and `experiment` every chapter has.

use drt_common::cli::ChapterArgs;

use crate::Fuzzy;

/// The chapter's command line.
pub type Args = ChapterArgs;

/// What the program says it is.
pub const ABOUT: &str =
    "Fuzzy reflection and refraction: the lecture's blur disc, and GGX beside it";

/// Runs the chapter's command line.
///
/// # Errors
/// When the scene, an override or the output is refused, all before the render.
pub fn run(args: Args) -> anyhow::Result<()> {
    args.run(&Fuzzy, |none| match none {})
}
