//! The chapter's figures, with fixed names:
//!
//! - `colour-bleeding.png`: the Cornell box lit directly (chapter 08) and path traced: the
//!   walls' colours on the boxes and the ceiling lit.
//! - `depths.png`: the box path traced with the depth cap at 0 to 8 bounces.
//! - `estimators.png`: Veach's scene by the lobe's rays alone, by light samples, and by both
//!   weighed (MIS), at equal samples per pixel.
//! - `capstone-path.png`: chapter 08's capstone, path traced.

use std::path::{Path, PathBuf};

use ch03_antialiasing::gallery::side_by_side;
use ch03_antialiasing::scene_file::{IntegratorDescription, RenderOverrides};
use ch06_refraction::integrator::Termination;
use ch07_fuzzy::scene_file::TracingDescription;
use ch08_area_lights::scenes::{CORNELL_SCENE as DIRECT_SCENE, CORNELL_SCENE_PATH as DIRECT_PATH};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::{Scene, SceneFormat};
use glam::UVec2;

use crate::PathTracing;
use crate::estimator::Estimator;
use crate::scene_file::PathDescription;
use crate::scenes::{
    CAPSTONE_SCENE, CAPSTONE_SCENE_PATH, CORNELL_SCENE, CORNELL_SCENE_PATH, VEACH_SCENE,
    VEACH_SCENE_PATH,
};

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 4] = [
    "colour-bleeding.png",
    "depths.png",
    "estimators.png",
    "capstone-path.png",
];

/// The depth caps of `depths.png`.
pub const DEPTHS: [u32; 9] = [0, 1, 2, 3, 4, 5, 6, 7, 8];

fn render(scene: &Scene<PathTracing>, size: UVec2, spp: u32) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: None,
        resolution: Some(size),
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// `scene` with the depth cap at `depth` and no roulette, so that each depth shows exactly the
/// paths it counts.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn capped_at(scene: &Scene<PathTracing>, depth: u32) -> anyhow::Result<Scene<PathTracing>> {
    let mut description = scene.description.clone();
    let mut tracing = description
        .table::<TracingDescription>()
        .copied()
        .unwrap_or_default();
    tracing.glass.termination = Termination::Depth;
    description.tables.set(tracing);
    description
        .tables
        .set(IntegratorDescription { max_depth: depth });
    Ok(Scene::build(description, Path::new(CORNELL_SCENE_PATH))?)
}

/// `scene` path traced by `estimator`.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn estimated_by(
    scene: &Scene<PathTracing>,
    estimator: Estimator,
    file: &Path,
) -> anyhow::Result<Scene<PathTracing>> {
    let mut description = scene.description.clone();
    let path = description
        .table::<PathDescription>()
        .copied()
        .unwrap_or_default();
    description
        .tables
        .set(PathDescription { estimator, ..path });
    Ok(Scene::build(description, file)?)
}

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a render is refused or a file cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    let box_size = UVec2::splat(256);
    let direct = PathTracing::parse(Path::new(DIRECT_PATH), DIRECT_SCENE)?;
    let traced = PathTracing::parse(Path::new(CORNELL_SCENE_PATH), CORNELL_SCENE)?;
    let panels = [
        render(&direct, box_size, 64)?,
        render(&traced, box_size, 64)?,
    ];
    side_by_side(&panels, &["direct light", "path traced"], 4).write(&paths[0])?;
    progress.step();
    let depths = DEPTHS
        .iter()
        .map(|&depth| render(&capped_at(&traced, depth)?, UVec2::splat(128), 49))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let labels = DEPTHS.map(|depth| format!("depth {depth}"));
    side_by_side(&depths, &labels, 4).write(&paths[1])?;
    progress.step();
    let file = Path::new(VEACH_SCENE_PATH);
    let veach = PathTracing::parse(file, VEACH_SCENE)?;
    let estimated = Estimator::ALL
        .iter()
        .map(|&estimator| {
            render(
                &estimated_by(&veach, estimator, file)?,
                UVec2::new(320, 240),
                16,
            )
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    let names = Estimator::ALL.map(|estimator| match estimator {
        Estimator::Bsdf => "the lobe's rays",
        Estimator::Nee => "light samples",
        Estimator::Mis => "both, weighed (MIS)",
    });
    side_by_side(&estimated, &names, 4).write(&paths[2])?;
    progress.step();
    let capstone = PathTracing::parse(Path::new(CAPSTONE_SCENE_PATH), CAPSTONE_SCENE)?;
    render(&capstone, UVec2::new(480, 270), 64)?.write(&paths[3])?;
    progress.step();
    Ok(paths)
}
