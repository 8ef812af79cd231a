//! Speed against error of ways to estimate a fuzzy reflection, and the furnace of the lecture's
//! rule beside resampling and GGX.
//!
//! The shipped metal balls at equal perturbed rays per pixel: one perturbation per path, the
//! pixel's samples carrying the blur, against [`SPLIT`] perturbations at a camera ray's first
//! fuzzy hit with a quarter of the samples; each with independent and with stratified dimensions
//! (the stratified sampler stratifies each perturbation across the pixel's samples). Errors
//! against a converged reference of many samples per pixel.

use std::path::Path;
use std::time::Instant;

use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::rng::stream_rng;
use glam::UVec2;
use rand_core::Rng;

use crate::furnace::{Model, kept_by_ignoring, measured_energy};
use anyhow::Context;
use ch04_depth_of_field::scene_file::SamplerDescription;
use drt_common::sampler::Dimensions;
use drt_common::scene::{Scene, SceneFormat};

use crate::Fuzzy;
use crate::scene_file::TracingDescription;

/// The shipped metal balls.
pub const METALS_SCENE: &str = include_str!("../scenes/metals.toml");

/// Where they lie.
pub const METALS_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/metals.toml");

/// The perturbations of the splitting strategies.
pub const SPLIT: u32 = 4;

/// A way to estimate the blur.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Strategy {
    /// Perturbed rays at a camera ray's first fuzzy hit.
    pub perturbations: u32,
    /// Whether the sampler stratifies the dimensions after the pixel's.
    pub stratified: bool,
}

impl Strategy {
    /// The four compared.
    pub const ALL: [Self; 4] = [
        Self {
            perturbations: 1,
            stratified: false,
        },
        Self {
            perturbations: 1,
            stratified: true,
        },
        Self {
            perturbations: SPLIT,
            stratified: false,
        },
        Self {
            perturbations: SPLIT,
            stratified: true,
        },
    ];

    /// Its name in the report.
    #[must_use]
    pub fn name(self) -> String {
        let dimensions = if self.stratified {
            "stratified"
        } else {
            "independent"
        };
        if self.perturbations == 1 {
            format!("1 per path ({dimensions})")
        } else {
            format!("{} per hit ({dimensions})", self.perturbations)
        }
    }

    /// The shipped scene traced this way.
    ///
    /// # Errors
    /// When the scene is refused (a bug here).
    pub fn scene(self) -> anyhow::Result<Scene<Fuzzy>> {
        let dimensions = if self.stratified {
            Dimensions::Stratified
        } else {
            Dimensions::Independent
        };
        let file = Path::new(METALS_SCENE_PATH);
        let mut description = Fuzzy::parse_description(file, METALS_SCENE)?;
        description.tables.set(SamplerDescription { dimensions });
        let tracing = description.table::<TracingDescription>().cloned();
        description.tables.set(TracingDescription {
            perturbations: self.perturbations,
            ..tracing.context("the metals scene has a [tracing] table")?
        });
        Ok(Scene::build(description, file)?)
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
    /// Perturbed rays per pixel: squares whose quarter is a square too.
    pub rays: Vec<u32>,
    /// The reference's samples per pixel.
    pub reference_spp: u32,
}

impl Default for Plan {
    /// A 96 × 48 image, 2 renders at 16, 64 and 256 rays per pixel, a reference of 4096.
    fn default() -> Self {
        Self {
            seed: 9,
            repetitions: 2,
            size: UVec2::new(96, 48),
            rays: vec![16, 64, 256],
            reference_spp: 4096,
        }
    }
}

/// One line on what the experiment measures.
#[must_use]
pub fn description(plan: &Plan) -> String {
    format!(
        "The shipped metal balls at {}×{} pixels and equal perturbed rays per pixel (n): one \
         perturbation per path at n samples per pixel, against {SPLIT} at a camera ray's first \
         fuzzy hit at n/{SPLIT}; each with independent and stratified dimensions. RMSE against {} \
         samples per pixel, {} renders per row.",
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
    let reference_strategy = Strategy::ALL[1];
    let reference = reference_strategy.scene()?.render(
        &overrides(plan, plan.reference_spp, plan.seed),
        &Progress::hidden(),
    )?;
    let pixels = reference.pixels().len() as f64;
    progress.extend((Strategy::ALL.len() * plan.rays.len()) as u64);
    let mut rows = Vec::new();
    for (index, strategy) in Strategy::ALL.into_iter().enumerate() {
        let scene = strategy.scene()?;
        for &rays in &plan.rays {
            let spp = rays / strategy.perturbations;
            let (mut squared, mut seconds) = (0.0, 0.0);
            for repetition in 0..plan.repetitions {
                let seed =
                    stream_rng(plan.seed, &[index as u64, u64::from(rays), repetition]).next_u64();
                let start = Instant::now();
                let image = scene.render(&overrides(plan, spp, seed), &Progress::hidden())?;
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

/// The angles of incidence of the furnace, in degrees.
pub const FURNACE_ANGLES: [f32; 8] = [0.0, 30.0, 45.0, 60.0, 70.0, 80.0, 85.0, 89.0];

/// The blur radii of the furnace.
pub const FURNACE_FUZZ: [f32; 3] = [0.2, 0.5, 1.0];

/// The draws per furnace measurement.
pub const FURNACE_DRAWS: u32 = 20_000;

/// The furnace of every model at every radius and angle, as a Markdown table: the energy
/// reflected by a surface of reflectance 1, measured (± one standard error) and, for the
/// lecture's rule, its closed form.
#[must_use]
pub fn furnace_table() -> String {
    let mut table = String::from(
        "| g | θ | ignore: closed form | ignore: measured | resample | GGX (matched) |\n\
         |---:|---:|---:|---:|---:|---:|\n",
    );
    for g in FURNACE_FUZZ {
        for theta in FURNACE_ANGLES {
            let radians = theta.to_radians();
            let exact = kept_by_ignoring(f64::from(g), f64::from(radians));
            let cells: Vec<String> = Model::ALL
                .iter()
                .map(|&model| {
                    let (mean, error) = measured_energy(model, g, radians, FURNACE_DRAWS, 7);
                    format!("{mean:.4} ± {error:.4}")
                })
                .collect();
            table.push_str(&format!(
                "| {g} | {theta}° | {exact:.4} | {} |\n",
                cells.join(" | ")
            ));
        }
    }
    table
}
