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

use drt_common::scene::{Scene, SceneFormat};

use crate::MotionBlur;

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 2] = ["per-ray-and-strobed.png", "shutter-sweep.png"];

/// The shipped scene of the moving spheres.
pub const MOVING_SCENE: &str = include_str!("../scenes/moving-spheres.toml");

/// Where the shipped scene lies, for its mesh's relative path.
const MOVING_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/moving-spheres.toml");

/// The size of a panel.
const PANEL: UVec2 = UVec2::new(240, 160);

/// The shipped scene with its `[shutter]` lines replaced by `shutter`.
///
/// # Errors
/// When the edited scene is refused.
pub fn moving_scene_with(shutter: &str) -> anyhow::Result<Scene<MotionBlur>> {
    let original = "open = 0.0                     # t0\nclose = 1.0";
    anyhow::ensure!(
        MOVING_SCENE.contains(original),
        "the shipped scene's shutter has changed"
    );
    let text = MOVING_SCENE.replacen(original, shutter, 1);
    Ok(MotionBlur::parse(Path::new(MOVING_SCENE_PATH), &text)?)
}

/// The shipped scene as a shutter open for `fraction` of the motion's time sees it: every
/// `translate` scaled by `fraction` (0 is an instant: nothing moves).
///
/// # Errors
/// When the edited scene is refused.
pub fn moving_scene_exposed(fraction: f32) -> anyhow::Result<Scene<MotionBlur>> {
    let text = moving_scene_text_exposed(fraction)?;
    Ok(MotionBlur::parse(Path::new(MOVING_SCENE_PATH), &text)?)
}

/// The scene file of [`moving_scene_exposed`].
///
/// # Errors
/// When a `translate` of the shipped scene is not three numbers.
pub fn moving_scene_text_exposed(fraction: f32) -> anyhow::Result<String> {
    let mut text = String::new();
    for line in MOVING_SCENE.lines() {
        match line.strip_prefix("translate = [") {
            Some(rest) => {
                let vector = rest.split(']').next().unwrap_or_default();
                let scaled: Vec<String> = vector
                    .split(',')
                    .map(|x| Ok(format!("{:?}", fraction * x.trim().parse::<f32>()?)))
                    .collect::<anyhow::Result<_>>()?;
                text.push_str(&format!("translate = [{}]\n", scaled.join(", ")));
            }
            None => {
                text.push_str(line);
                text.push('\n');
            }
        }
    }
    Ok(text)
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
        "open = 0.0\nclose = 1.0",
        "open = 0.0\nclose = 1.0\nimages = 4",
        "open = 0.0\nclose = 1.0\nimages = 16",
        "open = 0.0\nclose = 1.0\nimages = 4\ninstants = \"midpoint\"",
    ];
    let panels = strategies
        .iter()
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
