//! `drt render SCENE.toml`: a scene file rendered into a PNG or EXR image.
//!
//! It reads the newest chapter's scene format (in the workspace, chapter 09's: chapter 03's with
//! a lens, a sampler, a shutter, moving shapes, glass, fuzzy surfaces, area lights and path
//! tracing; see the book's appendix on the scene format). The same file, overrides and seed give a bit-identical
//! image on any number of threads; the image is written atomically, so a failed render leaves no
//! file.

use anyhow::Context;
use drt_common::cli::SceneRenderArgs;

use crate::chapters::CHAPTERS;

/// Renders the scene of `args` in the newest chapter's format and writes its image.
///
/// # Errors
/// When no chapter reads scene files, or as the chapter's render fails.
pub fn run(args: SceneRenderArgs) -> anyhow::Result<()> {
    let newest = CHAPTERS
        .iter()
        .rev()
        .find_map(|chapter| chapter.scene_renderer())
        .context(
            "no chapter of this workspace reads scene files yet: chapter 03 is the first that does",
        )?;
    newest(args)
}
