//! Speed against error of the three answers to "which ray to trace?": the shipped glass scene at
//! equal samples per pixel, traced with both rays (the tree, to the depth cap), one ray chosen by
//! `ξ < ½` and one chosen by the Fresnel reflectance (both with roulette), against a converged
//! reference of the Fresnel choice at many samples per pixel. Each strategy's rays per camera ray
//! (closest-hit and shadow queries) are counted in a separate render, so that counting does not
//! slow the timed ones.

use std::path::Path;
use std::time::Instant;

use ch03_antialiasing::scene_file::{RenderOverrides, render_world};
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::rng::stream_rng;
use glam::UVec2;
use rand_core::Rng;

use crate::counting::{CountingGeometry, RayCount};
use crate::fresnel::{fresnel_exact, fresnel_schlick};
use crate::integrator::GlassIntegrator;
use ch03_antialiasing::scene_file::IntegratorDescription;
use ch04_depth_of_field::scene_file::{dimensions, thin_lens};
use ch05_motion_blur::world::MotionWorld;
use drt_common::scene::{Scene, SceneFormat};

use crate::Refraction;
use crate::integrator::{Termination, Tracing};
use crate::scene_file::{TracingDescription, glass_tracer};
use crate::tracer::GlassTracer;

/// The shipped glass scene.
pub const GLASS_SCENE: &str = include_str!("../scenes/glass.toml");

/// Where it lies.
pub const GLASS_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/glass.toml");

/// What the experiment measures.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every render.
    pub seed: u64,
    /// Renders per (strategy, spp).
    pub repetitions: u64,
    /// The image size.
    pub size: UVec2,
    /// The samples per pixel, squares.
    pub spps: Vec<u32>,
    /// The reference's samples per pixel.
    pub reference_spp: u32,
}

impl Default for Plan {
    /// A 48 × 32 image, 2 renders at 4, 16 and 64 samples per pixel, a reference of 4096.
    fn default() -> Self {
        Self {
            seed: 8,
            repetitions: 2,
            size: UVec2::new(48, 32),
            spps: vec![4, 16, 64],
            reference_spp: 4096,
        }
    }
}

/// One line on what the experiment measures.
#[must_use]
pub fn description(plan: &Plan) -> String {
    format!(
        "The shipped glass scene at {}×{} pixels: both rays (the tree, depth cap {}), one ray by \
         ξ < ½ and one by the Fresnel reflectance (with roulette); RMSE against {} samples per \
         pixel of the Fresnel choice, {} renders per row.",
        plan.size.x, plan.size.y, TREE_DEPTH, plan.reference_spp, plan.repetitions
    )
}

/// The depth cap of the ray tree: `2^depth` rays at most per camera ray.
pub const TREE_DEPTH: u32 = 8;

/// The shipped scene traced with `rays`; the tree with [`TREE_DEPTH`] and no roulette.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn scene_with(rays: Tracing) -> anyhow::Result<Scene<Refraction>> {
    let (termination, max_depth) = match rays {
        Tracing::Both => (Termination::Depth, TREE_DEPTH),
        Tracing::Choose(_) => (Termination::Roulette, 64),
    };
    let file = Path::new(GLASS_SCENE_PATH);
    let mut description = Refraction::parse_description(file, GLASS_SCENE)?;
    description
        .tables
        .set(TracingDescription { rays, termination });
    description.tables.set(IntegratorDescription { max_depth });
    Ok(Scene::build(description, file)?)
}

fn overrides(plan: &Plan, spp: u32, seed: u64) -> RenderOverrides {
    RenderOverrides {
        spp: Some(spp),
        seed: Some(seed),
        resolution: Some(plan.size),
        threads: None,
    }
}

/// The rays (closest-hit and shadow queries) per camera ray of `scene` at `spp`.
///
/// # Errors
/// When the render is refused.
pub fn rays_per_camera_ray(
    scene: &Scene<Refraction>,
    plan: &Plan,
    spp: u32,
) -> anyhow::Result<f64> {
    let rays = RayCount::default();
    let MotionWorld::Still(world) = &scene.world else {
        anyhow::bail!("the glass scene has no moving shapes");
    };
    let counting = world.with_geometry(CountingGeometry {
        geometry: world.geometry(),
        count: &rays,
    })?;
    let GlassTracer {
        tracing,
        termination,
    } = glass_tracer(&scene.description.tables);
    let integrator = GlassIntegrator::new(&counting, tracing, termination);
    let tables = &scene.description.tables;
    let lens = |pinhole| Ok(thin_lens(tables, pinhole)?);
    let overrides = overrides(plan, spp, plan.seed);
    render_world(
        tables,
        &overrides,
        dimensions(tables),
        lens,
        &integrator,
        &Progress::hidden(),
    )?;
    let camera_rays = f64::from(plan.size.x * plan.size.y * spp);
    Ok(rays.total() as f64 / camera_rays)
}

/// Each strategy's rays per camera ray.
pub type RayCounts = Vec<(Tracing, f64)>;

/// Every strategy at every spp of `plan`, and each strategy's rays per camera ray; one progress
/// step per row.
///
/// # Errors
/// When a render is refused.
pub fn measure(plan: &Plan, progress: &Progress) -> anyhow::Result<(Vec<Measurement>, RayCounts)> {
    let reference_scene = scene_with(Tracing::default())?;
    let reference = reference_scene.render(
        &overrides(plan, plan.reference_spp, plan.seed),
        &Progress::hidden(),
    )?;
    let pixels = reference.pixels().len() as f64;

    progress.extend((Tracing::ALL.len() * plan.spps.len()) as u64);
    let (mut rows, mut counts) = (Vec::new(), Vec::new());
    for (index, rays) in (0_u64..).zip(Tracing::ALL) {
        let scene = scene_with(rays)?;
        counts.push((rays, rays_per_camera_ray(&scene, plan, plan.spps[0])?));
        for &spp in &plan.spps {
            let (mut squared, mut seconds) = (0.0, 0.0);
            for repetition in 0..plan.repetitions {
                let seed = stream_rng(plan.seed, &[index, u64::from(spp), repetition]).next_u64();
                let start = Instant::now();
                let image = scene.render(&overrides(plan, spp, seed), &Progress::hidden())?;
                seconds += start.elapsed().as_secs_f64();
                squared += image.squared_error(&reference);
            }
            let count = plan.repetitions as f64;
            rows.push(Measurement {
                strategy: rays.name().to_owned(),
                n: u64::from(spp),
                seconds: seconds / count,
                rmse: (squared / (count * pixels)).sqrt(),
            });
            progress.step();
        }
    }
    Ok((rows, counts))
}

/// The rays per camera ray as a sentence for the report.
#[must_use]
pub fn rays_note(counts: &[(Tracing, f64)]) -> String {
    let parts: Vec<String> = counts
        .iter()
        .map(|(rays, n)| format!("{} {n:.2}", rays.name()))
        .collect();
    format!(
        "Rays per camera ray (closest-hit and shadow queries, roulette on for the chosen rays, \
         the tree to depth {TREE_DEPTH}): {}.",
        parts.join(", ")
    )
}

/// The largest difference between Schlick's approximation and the exact reflectance over 10⁴
/// angles, for light from `eta_i` into `eta_t`, and the angle (in degrees) where it lies.
#[must_use]
pub fn schlick_largest_error(eta_i: f32, eta_t: f32) -> (f32, f32) {
    (0..=10_000)
        .map(|k| k as f32 / 10_000.0)
        .map(|cos| {
            let error =
                (fresnel_schlick(cos, eta_i, eta_t) - fresnel_exact(cos, eta_i, eta_t)).abs();
            (error, cos.acos().to_degrees())
        })
        .fold(
            (0.0, 0.0),
            |worst, next| if next.0 > worst.0 { next } else { worst },
        )
}

/// Schlick's largest errors for glass of index 1.5, entering and leaving, as a sentence.
#[must_use]
pub fn schlick_note() -> String {
    let (entering, at_entering) = schlick_largest_error(1.0, 1.5);
    let (leaving, at_leaving) = schlick_largest_error(1.5, 1.0);
    format!(
        "Schlick's approximation against the exact Fresnel reflectance of glass (η = 1.5) over \
         10⁴ angles: largest error {entering:.4} entering (at {at_entering:.1}°), {leaving:.4} \
         leaving with the transmitted angle (at {at_leaving:.1}°)."
    )
}
