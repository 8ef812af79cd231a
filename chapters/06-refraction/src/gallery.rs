//! The chapter's figures, with fixed names:
//!
//! - `glass.png`: the shipped glass scene — a glass ball, and one with an air bubble inside, over
//!   a checkered floor.
//! - `strategies.png`: its left ball magnified, traced with both rays (the tree), one ray by
//!   `ξ < ½` and one by the Fresnel reflectance, at equal time: each at the samples per pixel
//!   that its time per sample, measured in the same run, allows out of one budget (the tree's
//!   camera rays are few but each costs many rays).
//! - `depth-cap.png`: the Fresnel choice with a depth cap of 2 (paths that need more bounces come
//!   back black: the balls darken) beside Russian roulette.

use std::path::{Path, PathBuf};
use std::time::Instant;

use ch03_antialiasing::gallery::{magnified_crop, side_by_side};
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

use crate::experiment::{GLASS_SCENE, GLASS_SCENE_PATH, scene_with};
use ch03_antialiasing::scene_file::IntegratorDescription;
use drt_common::scene::{Scene, SceneFormat};

use crate::Refraction;
use crate::integrator::{Termination, Tracing};
use crate::scene_file::TracingDescription;

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 3] = ["glass.png", "strategies.png", "depth-cap.png"];

/// The size of a panel.
const PANEL: UVec2 = UVec2::new(240, 160);

fn render(scene: &Scene<Refraction>, spp: u32) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: None,
        resolution: Some(PANEL),
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// The largest square not above `n`, at least 1.
fn square_at_most(n: f64) -> u32 {
    let side = n.max(1.0).sqrt().floor() as u32;
    side.max(1).pow(2)
}

/// The seconds per camera sample of `scene` at the panel's size: the best of two renders at 4
/// samples per pixel, the least disturbed by whatever else the machine does.
fn seconds_per_sample(scene: &Scene<Refraction>) -> anyhow::Result<f64> {
    let mut best = f64::INFINITY;
    for _ in 0..2 {
        let start = Instant::now();
        render(scene, 4)?;
        best = best.min(start.elapsed().as_secs_f64());
    }
    Ok(best / f64::from(PANEL.x * PANEL.y * 4))
}

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a render is refused or a file cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    let file = Path::new(GLASS_SCENE_PATH);
    let scene = Refraction::parse(file, GLASS_SCENE)?;
    render(&scene, 64)?.write(&paths[0])?;
    progress.step();
    // Equal time: each strategy gets the samples per pixel its time per sample allows out of
    // the time of 64 samples per pixel of the cheapest.
    let mut panels = Vec::new();
    let mut costs = Vec::new();
    for rays in Tracing::ALL {
        let scene = scene_with(rays)?;
        let cost = seconds_per_sample(&scene)?;
        costs.push((scene, cost));
    }
    let cheapest = costs.iter().map(|(_, c)| *c).fold(f64::INFINITY, f64::min);
    let mut labels = Vec::new();
    for ((scene, cost), rays) in costs.iter().zip(Tracing::ALL.map(Tracing::name)) {
        let spp = square_at_most(64.0 * cheapest / cost);
        let image = render(scene, spp)?;
        panels.push(magnified_crop(&image, UVec2::new(36, 68), 64, 2));
        labels.push(format!("{rays}, {spp} spp"));
    }
    side_by_side(&panels, &labels, 4).write(&paths[1])?;
    progress.step();
    // ANCHOR: variant
    // The same scene with paths cut at depth 2 instead of ended by roulette: a changed value.
    let mut capped = scene.description.clone();
    let tracing = capped.table::<TracingDescription>().copied();
    capped.tables.set(TracingDescription {
        termination: Termination::Depth,
        ..tracing.unwrap_or_default()
    });
    capped.tables.set(IntegratorDescription { max_depth: 2 });
    let capped = Scene::build(capped, file)?;
    // ANCHOR_END: variant
    let panels = [render(&capped, 16)?, render(&scene, 16)?];
    side_by_side(&panels, &["depth cap 2", "Russian roulette"], 4).write(&paths[2])?;
    progress.step();
    Ok(paths)
}
