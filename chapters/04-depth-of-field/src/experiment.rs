//! Speed against error of the lens samples: the shipped `focus.toml` scene, its pixel offsets
//! stratified, its lens points drawn by each strategy of `drt_common::sampler` (independent,
//! correlated, stratified with shuffled strata, Sobol′) at equal samples per pixel, against a
//! converged reference of many Sobol′ samples per pixel. The error of a render is the RMSE over
//! its pixels (the luminance-free mean of the three channels), pooled over repetitions with
//! different seeds; the time is the render's wall-clock time.

use std::time::Instant;

use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::output::LinearImage;
use drt_common::rng::stream_rng;
use drt_common::sampler::Dimensions;
use glam::UVec2;
use rand_core::Rng;

use crate::gallery::FOCUS_SCENE;
use drt_common::scene::{Scene, SceneFormat};

use crate::DepthOfField;
use crate::scene_file::SamplerDescription;

/// What the experiment measures.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every render.
    pub seed: u64,
    /// Renders per (strategy, spp), whose squared errors are pooled.
    pub repetitions: u64,
    /// The image size.
    pub size: UVec2,
    /// The samples per pixel, all squares (for the stratified strata).
    pub spps: Vec<u32>,
    /// The samples per pixel of the reference.
    pub reference_spp: u32,
}

impl Default for Plan {
    /// A 48 × 32 image, 2 renders at 4, 16 and 64 samples per pixel, a reference of 4096.
    fn default() -> Self {
        Self {
            seed: 5,
            repetitions: 2,
            size: UVec2::new(48, 32),
            spps: vec![4, 16, 64],
            reference_spp: 4096,
        }
    }
}

/// One line on what the experiment measures, for the report.
#[must_use]
pub fn description(plan: &Plan) -> String {
    format!(
        "The shipped focus scene at {}×{} pixels through an aperture of radius 0.12, its pixel \
         offsets stratified and its lens points drawn by each strategy; RMSE over the pixels \
         against {} Sobol′ samples per pixel, {} renders per row.",
        plan.size.x, plan.size.y, plan.reference_spp, plan.repetitions
    )
}

/// The scene with its lens points drawn by `dimensions`.
fn scene_with(dimensions: Dimensions) -> anyhow::Result<Scene<DepthOfField>> {
    let file = std::path::Path::new("scenes/focus.toml");
    let mut description = DepthOfField::parse_description(file, FOCUS_SCENE)?;
    description.tables.set(SamplerDescription { dimensions });
    Ok(Scene::build(description, file)?)
}

/// One render of `scene` at `spp` with `seed`.
fn render(
    scene: &Scene<DepthOfField>,
    plan: &Plan,
    spp: u32,
    seed: u64,
) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: Some(seed),
        resolution: Some(plan.size),
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// The seed of render `repetition` of `dimensions` at `spp`.
fn render_seed(plan: &Plan, dimensions: Dimensions, spp: u32, repetition: u64) -> u64 {
    stream_rng(plan.seed, &[dimensions as u64, u64::from(spp), repetition]).next_u64()
}

/// Measures every strategy at every spp of `plan`, stepping `progress` once per row.
///
/// # Errors
/// When a render is refused.
pub fn measure(plan: &Plan, progress: &Progress) -> anyhow::Result<Vec<Measurement>> {
    let reference = render(
        &scene_with(Dimensions::Sobol)?,
        plan,
        plan.reference_spp,
        plan.seed,
    )?;
    let pixels = reference.pixels().len() as f64;
    progress.extend((Dimensions::ALL.len() * plan.spps.len()) as u64);
    let mut rows = Vec::new();
    for dimensions in Dimensions::ALL {
        let scene = scene_with(dimensions)?;
        for &spp in &plan.spps {
            let (mut squared, mut seconds) = (0.0, 0.0);
            for repetition in 0..plan.repetitions {
                let start = Instant::now();
                let image = render(
                    &scene,
                    plan,
                    spp,
                    render_seed(plan, dimensions, spp, repetition),
                )?;
                seconds += start.elapsed().as_secs_f64();
                squared += image.squared_error(&reference);
            }
            let count = plan.repetitions as f64;
            rows.push(Measurement {
                strategy: format!("lens-{dimensions}"),
                n: u64::from(spp),
                seconds: seconds / count,
                rmse: (squared / (count * pixels)).sqrt(),
            });
            progress.step();
        }
    }
    Ok(rows)
}
