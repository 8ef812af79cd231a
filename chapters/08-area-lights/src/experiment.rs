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

use crate::scene_file::{Scene08, parse_scene, render_scene};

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
    for (index, strategy) in strategies.into_iter().enumerate() {
        let scene = strategy.scene()?;
        for &rays in &plan.rays {
            let spp = rays / strategy.light_samples;
            let (mut squared, mut seconds) = (0.0, 0.0);
            for repetition in 0..plan.repetitions {
                let seed =
                    stream_rng(plan.seed, &[index as u64, u64::from(rays), repetition]).next_u64();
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
