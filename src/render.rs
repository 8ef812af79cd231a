//! `drt render SCENE.toml`: a scene file rendered into a PNG or EXR image.
//!
//! It reads the newest chapter's scene format (chapter 08's: chapter 03's with a lens, a sampler,
//! a shutter, moving shapes, glass, fuzzy surfaces and area lights; see the book's appendix on
//! the scene format). The same
//! file, overrides and seed give a bit-identical image on any number of threads; the image is
//! written atomically, so a failed render leaves no file.

use drt_common::cli::{SceneRenderArgs, render_scene_file};

/// The newest chapter's format.
pub type NewestFormat = ch08_area_lights::AreaLights;

/// Renders the scene of `args` and writes its image.
pub fn run(args: SceneRenderArgs) -> anyhow::Result<()> {
    render_scene_file::<NewestFormat>(args)
}
