//! Speed against error on the Cornell box, the project's benchmark: the light's points drawn
//! independently, stratified or by Sobol′, one per pixel sample or four per pixel sample with a
//! quarter of the pixel samples, at equal shadow rays per pixel, against a converged reference.

use std::path::Path;
use std::time::Instant;

use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::rng::stream_rng;
use drt_common::sampler::Dimensions;
use glam::UVec2;
use rand_core::Rng;

use crate::scene_file::{Scene08, SceneDescription, parse_scene, render_scene};
use crate::shadow_rays::{RawObvhs, parallelograms, renderer_occluded, shadow_rays, throughput};

/// The shipped Cornell box.
pub const CORNELL_SCENE: &str = include_str!("../scenes/cornell-box.toml");

/// Where it lies.
pub const CORNELL_SCENE_PATH: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/cornell-box.toml");

/// A way to draw the light's points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Strategy {
    /// How the dimensions after the pixel's are drawn.
    pub dimensions: Dimensions,
    /// Light samples per shading point.
    pub light_samples: u32,
}

impl Strategy {
    /// The six compared.
    #[must_use]
    pub fn all() -> Vec<Self> {
        let mut all = Vec::new();
        for light_samples in [1, 4] {
            for dimensions in [
                Dimensions::Independent,
                Dimensions::Stratified,
                Dimensions::Sobol,
            ] {
                all.push(Self {
                    dimensions,
                    light_samples,
                });
            }
        }
        all
    }

    /// Its name in the report.
    #[must_use]
    pub fn name(self) -> String {
        format!("{} × {}", self.light_samples, self.dimensions.name())
    }

    /// The Cornell box drawn this way.
    ///
    /// # Errors
    /// When the scene is refused (a bug here).
    pub fn scene(self) -> anyhow::Result<Scene08> {
        let text = CORNELL_SCENE
            .replace(
                "dimensions = \"stratified\"",
                &format!("dimensions = \"{}\"", self.dimensions.name()),
            )
            .replace(
                "samples = 1 ",
                &format!("samples = {} ", self.light_samples),
            );
        Ok(parse_scene(Path::new(CORNELL_SCENE_PATH), &text)?)
    }
}

/// What the experiment measures.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every render.
    pub seed: u64,
    /// Renders per (strategy, rays).
    pub repetitions: u64,
    /// The image size.
    pub size: UVec2,
    /// Shadow rays per pixel: squares whose quarter is a square too.
    pub rays: Vec<u32>,
    /// The reference's samples per pixel.
    pub reference_spp: u32,
}

impl Default for Plan {
    /// A 64 × 64 image, 2 renders at 16, 64 and 256 shadow rays per pixel, a reference of 4096
    /// samples per pixel.
    fn default() -> Self {
        Self {
            seed: 10,
            repetitions: 2,
            size: UVec2::new(64, 64),
            rays: vec![16, 64, 256],
            reference_spp: 4096,
        }
    }
}

/// One line on what the experiment measures.
#[must_use]
pub fn description(plan: &Plan) -> String {
    format!(
        "The Cornell box at {}×{} pixels, direct lighting, at equal shadow rays per pixel (n): \
         one light sample per pixel sample at n samples per pixel, or four at n/4, the light's \
         points independent, stratified or Sobol′. RMSE against {} samples per pixel of Sobol′, \
         {} renders per row.",
        plan.size.x, plan.size.y, plan.reference_spp, plan.repetitions
    )
}

fn overrides(plan: &Plan, spp: u32, seed: u64) -> RenderOverrides {
    RenderOverrides {
        spp: Some(spp),
        seed: Some(seed),
        resolution: Some(plan.size),
        threads: None,
    }
}

/// Every strategy at every ray count of `plan`; one progress step per row.
///
/// # Errors
/// When a render is refused.
pub fn measure(plan: &Plan, progress: &Progress) -> anyhow::Result<Vec<Measurement>> {
    let reference_strategy = Strategy {
        dimensions: Dimensions::Sobol,
        light_samples: 1,
    };
    let reference = render_scene(
        &reference_strategy.scene()?,
        &overrides(plan, plan.reference_spp, plan.seed),
        &Progress::hidden(),
    )?;
    let pixels = reference.pixels().len() as f64;
    let strategies = Strategy::all();
    progress.extend((strategies.len() * plan.rays.len()) as u64);
    let mut rows = Vec::new();
    for strategy in strategies {
        let scene = strategy.scene()?;
        for &rays in &plan.rays {
            let spp = rays / strategy.light_samples;
            let (mut squared, mut seconds) = (0.0, 0.0);
            for repetition in 0..plan.repetitions {
                // The same seeds for every strategy: at equal samples per pixel their pixels'
                // positions are the same, so the rows differ by how the light is sampled alone.
                let seed = stream_rng(plan.seed, &[u64::from(spp), repetition]).next_u64();
                let start = Instant::now();
                let image = render_scene(&scene, &overrides(plan, spp, seed), &Progress::hidden())?;
                seconds += start.elapsed().as_secs_f64();
                squared += image.squared_error(&reference);
            }
            let count = plan.repetitions as f64;
            rows.push(Measurement {
                strategy: strategy.name(),
                n: u64::from(rays),
                seconds: seconds / count,
                rmse: (squared / (count * pixels)).sqrt(),
            });
            progress.step();
        }
    }
    Ok(rows)
}

/// The shadow rays timed for the report.
pub const SHADOW_RAYS: usize = 200_000;

/// The report's notes: camera samples per second of each strategy at the most rays, and the
/// shadow-ray throughput of the renderer against obvhs alone on the same rays of the box.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn notes(plan: &Plan, rows: &[Measurement]) -> anyhow::Result<String> {
    let most = plan.rays.iter().copied().max().unwrap_or(1);
    let pixels = f64::from(plan.size.x * plan.size.y);
    let mut text = format!(
        "Camera samples per second on both cores at {most} shadow rays per pixel (the image's \
         samples over its time):"
    );
    for row in rows.iter().filter(|r| r.n == u64::from(most)) {
        let strategy = Strategy::all()
            .into_iter()
            .find(|s| s.name() == row.strategy)
            .map_or(1, |s| s.light_samples);
        let samples = pixels * f64::from(most / strategy);
        text.push_str(&format!(
            " {} {:.2} M;",
            row.strategy,
            samples / row.seconds / 1e6
        ));
    }
    text.pop();
    text.push('.');
    let description: SceneDescription =
        drt_common::scene::parse_toml(Path::new(CORNELL_SCENE_PATH), CORNELL_SCENE)?;
    let scene = parse_scene(Path::new(CORNELL_SCENE_PATH), CORNELL_SCENE)?;
    let rays = shadow_rays(&scene, SHADOW_RAYS, 0.95, plan.seed).unwrap_or_default();
    let raw = RawObvhs::new(&parallelograms(&description));
    let (ours, ours_blocked) = throughput(&rays, renderer_occluded(&scene));
    let (theirs, theirs_blocked) = throughput(&rays, |r| raw.occluded(r));
    text.push_str(&format!(
        "\n\nShadow rays of the box on one core, {} rays from points in the box to points on the \
         light, best of three: the renderer's any-hit traversal (obvhs's tree, its own watertight \
         tests, stopping at the first blocker) {:.1} M rays/s, {} blocked; obvhs alone (its \
         tree over the walls' triangles and its own triangle test) {:.1} M rays/s, {} blocked; \
         ratio {:.2}.\n",
        rays.len(),
        ours / 1e6,
        ours_blocked,
        theirs / 1e6,
        theirs_blocked,
        ours / theirs
    ));
    text.push_str(&format!(
        "\nWhat a feature costs where a scene does not use it: the capstone at 160×90 and 16 \
         samples per pixel with its features switched off one after another, through the \
         earliest chapter that renders it and through chapter 08's renderer, best of seven \
         renders on both cores, the two renderers in turns:\n\n{}",
        crate::feature_cost::feature_cost_table()?
    ));
    Ok(text)
}
