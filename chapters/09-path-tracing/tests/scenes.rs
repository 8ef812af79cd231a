//! The shipped scenes of every chapter that reads scene files, and small renders of them.

use std::path::{Path, PathBuf};

use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::glam::UVec2;
use drt_common::output::LinearImage;
use drt_common::scene::{Scene, SceneFormat};

/// Every shipped scene of chapters 03 to 08, in chapter order.
pub fn earlier_scenes() -> Vec<PathBuf> {
    let chapters = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut scenes = Vec::new();
    for chapter in [
        "03-antialiasing",
        "04-depth-of-field",
        "05-motion-blur",
        "06-refraction",
        "07-fuzzy",
        "08-area-lights",
    ] {
        let folder = chapters.join(chapter).join("scenes");
        let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
            .unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
            .map(|entry| entry.expect("a folder entry").path())
            .filter(|path| path.extension().is_some_and(|e| e == "toml"))
            .collect();
        files.sort();
        scenes.extend(files);
    }
    scenes
}

/// A small, fast render: 24 × 16 pixels, 4 samples per pixel, the film's seed.
pub fn small() -> RenderOverrides {
    RenderOverrides {
        spp: Some(4),
        seed: None,
        resolution: Some(UVec2::new(24, 16)),
        threads: None,
    }
}

/// `scene` rendered with `overrides`.
pub fn render<F: SceneFormat>(scene: &Scene<F>, overrides: &RenderOverrides) -> LinearImage {
    scene
        .render(overrides, &Progress::hidden())
        .expect("a render")
}

/// The pixels' bit patterns, to compare images bit for bit.
pub fn bits(image: &LinearImage) -> Vec<[u32; 3]> {
    image.bits()
}
