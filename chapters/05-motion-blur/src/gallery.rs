//! The chapter's figures, with fixed names:
//!
//! - `per-ray-and-strobed.png`: the shipped `moving-spheres.toml` scene at 16 samples per pixel,
//!   left to right with a time per ray (smooth trails), 4 strobed images of 4 samples and 16
//!   strobed images of 1 sample, each image at its own random instant (the trails break into
//!   copies, fewer the fewer images, unevenly spaced), and the midpoint variant's 4 images at the
//!   middles of the shutter's quarters (4 evenly spaced copies).
//! - `shutter-sweep.png`: the same scene with a time per ray as the shutter stays open for 0
//!   (an instant: everything sharp), ¼, ½ and all of the motion's time: the same speeds, so
//!   each shape moves a quarter, half or all of its way while the shutter is open.

use std::path::{Path, PathBuf};

use ch03_antialiasing::gallery::side_by_side;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

use drt_common::scene::describe::Triple;
use drt_common::scene::{Scene, SceneDescription, SceneFormat};

use crate::MotionBlur;
use crate::strobe::StrobeInstants;
use crate::tables::{MovingDescription, ShutterDescription};

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 2] = ["per-ray-and-strobed.png", "shutter-sweep.png"];

/// The shipped scene of the moving spheres.
pub const MOVING_SCENE: &str = include_str!("../scenes/moving-spheres.toml");

/// Where the shipped scene lies, for its mesh's relative path.
const MOVING_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/moving-spheres.toml");

/// The size of a panel.
const PANEL: UVec2 = UVec2::new(240, 160);

/// The shipped scene as written.
///
/// # Errors
/// When the shipped scene is refused (a bug here).
pub fn moving_description() -> anyhow::Result<SceneDescription<MotionBlur>> {
    Ok(MotionBlur::parse_description(
        Path::new(MOVING_SCENE_PATH),
        MOVING_SCENE,
    )?)
}

/// The shipped scene behind the shutter `shutter`.
///
/// # Errors
/// When the shutter is refused.
pub fn moving_scene_with(shutter: ShutterDescription) -> anyhow::Result<Scene<MotionBlur>> {
    let mut description = moving_description()?;
    description.tables.set(shutter);
    Ok(Scene::build(description, Path::new(MOVING_SCENE_PATH))?)
}

/// A shutter open from 0 to 1, strobed with `images` images at `instants` when given.
#[must_use]
pub fn open_shutter(images: Option<u32>, instants: Option<StrobeInstants>) -> ShutterDescription {
    ShutterDescription {
        open: 0.0,
        close: 1.0,
        images,
        instants,
    }
}

/// `description` as a shutter open for `fraction` of the motion's time sees it: every
/// `translate` scaled by `fraction` (0 is an instant: nothing moves).
pub fn expose(description: &mut SceneDescription<MotionBlur>, fraction: f32) {
    let mut moving = description.tables.list::<MovingDescription>().to_vec();
    if moving.is_empty() {
        return;
    }
    for shape in &mut moving {
        shape.translate = Triple(shape.translate.0.map(|x| fraction * x));
    }
    description.tables.set_list(moving);
}

/// The shipped scene as a shutter open for `fraction` of the motion's time sees it (see
/// [`expose`]).
///
/// # Errors
/// When the exposed scene is refused.
pub fn moving_scene_exposed(fraction: f32) -> anyhow::Result<Scene<MotionBlur>> {
    let mut description = moving_description()?;
    expose(&mut description, fraction);
    Ok(Scene::build(description, Path::new(MOVING_SCENE_PATH))?)
}

/// A panel of `scene` at `spp`.
fn panel(scene: &Scene<MotionBlur>, spp: u32) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: None,
        resolution: Some(PANEL),
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a render is refused or a file cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    let strategies = [
        open_shutter(None, None),
        open_shutter(Some(4), None),
        open_shutter(Some(16), None),
        open_shutter(Some(4), Some(StrobeInstants::Midpoint)),
    ];
    let panels = strategies
        .into_iter()
        .map(|shutter| panel(&moving_scene_with(shutter)?, 16))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let labels = [
        "a time per ray",
        "4 strobed images",
        "16 strobed images",
        "4 at the midpoints",
    ];
    side_by_side(&panels, &labels, 4).write(&paths[0])?;
    progress.step();
    let fractions = [0.0, 0.25, 0.5, 1.0];
    let panels = fractions
        .iter()
        .map(|&fraction| panel(&moving_scene_exposed(fraction)?, 64))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let labels = fractions.map(|f| format!("shutter open {f}"));
    side_by_side(&panels, &labels, 4).write(&paths[1])?;
    progress.step();
    Ok(paths)
}
