//! Speed against error on the path-traced Cornell box: the three estimators, independent against
//! Sobol′ dimensions padded per bounce, roulette from the first, the third and the fifth vertex or
//! not at all, and the shipped strategy refined, against a converged reference.

use std::time::Instant;

use ch03_antialiasing::scene_file::{RenderOverrides, render_world};
use ch04_depth_of_field::scene_file::{dimensions, thin_lens};
use ch05_motion_blur::world::MotionWorld;
use ch06_refraction::counting::{CountingGeometry, RayCount};
use ch08_area_lights::experiment::refined_samples_per_pixel;
use ch08_area_lights::reference::ReferenceInfo;
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::output::LinearImage;
use drt_common::rng::stream_rng;
use drt_common::scene::Scene;
use rand_core::Rng;
use std::sync::atomic::Ordering;

use crate::PathTracing;
use crate::integrator::PathIntegrator;
use crate::mitsuba;
use crate::scene_file::path_tracer;
use crate::strategy::{REFINE, Strategy};

/// What the experiment measures.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every render.
    pub seed: u64,
    /// Samples per pixel: squares, for the stratified pattern.
    pub spp: Vec<u32>,
}

impl Default for Plan {
    /// The box at its own 256 × 256 pixels, at 4, 16 and 64 samples per pixel.
    fn default() -> Self {
        Self {
            seed: 20,
            spp: vec![4, 16, 64],
        }
    }
}

/// One line on what the experiment measures.
#[must_use]
pub fn description(reference: &ReferenceInfo) -> String {
    format!(
        "The Cornell box path traced at its 256×256 pixels (paths of at most 8 segments, the \
         last light sample's included), at n samples per pixel: the light arriving straight \
         from the light found by the lobe's rays alone (bsdf), by light samples (nee) or by both \
         weighed by the power heuristic (mis); each bounce's dimensions Sobol′ or independent; \
         Russian roulette from the vertex of depth 0, 2 or 4, or not at all; and the shipped \
         strategy refined, up to {REFINE} times the samples where two pilots of n/16 find the \
         image noisiest. RMSE against the shipped reference of 2 × {} samples per pixel, whose \
         own RMSE is about {:.1e}.",
        reference.half_spp, reference.own_rmse
    )
}

/// One row of the experiment.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The strategy measured.
    pub strategy: Strategy,
    /// Time and RMSE.
    pub measurement: Measurement,
    /// The camera samples traced per pixel, a refined render's pilots included.
    pub samples_per_pixel: f64,
    /// Closest-hit queries per camera sample: the camera ray and the rays paths go on along.
    pub vertices_per_sample: f64,
    /// Shadow rays per camera sample.
    pub shadow_rays_per_sample: f64,
}

fn overrides(spp: u32, seed: u64) -> RenderOverrides {
    RenderOverrides {
        spp: Some(spp),
        seed: Some(seed),
        resolution: None,
        threads: None,
    }
}

/// The closest-hit and shadow queries per camera sample of `scene` at `spp`, counted in a render
/// of their own (so that counting costs the timed renders nothing).
///
/// # Errors
/// When the render is refused, or the scene is not path traced or moves.
pub fn rays_per_sample(scene: &Scene<PathTracing>, spp: u32) -> anyhow::Result<(f64, f64)> {
    let MotionWorld::Still(world) = &scene.world else {
        anyhow::bail!("the box has no moving shapes");
    };
    let count = RayCount::default();
    let counting = world.with_geometry(CountingGeometry {
        geometry: world.geometry(),
        count: &count,
    })?;
    let tables = &scene.description.tables;
    let Some(tracer) = path_tracer(tables)? else {
        anyhow::bail!("the box is path traced");
    };
    let integrator = PathIntegrator::new(&counting, tracer.settings);
    let lens = |pinhole| Ok(thin_lens(tables, pinhole)?);
    let image = render_world(
        tables,
        &overrides(spp, 1),
        dimensions(tables),
        lens,
        &integrator,
        &Progress::hidden(),
    )?;
    let samples = f64::from(image.width() * image.height() * spp);
    Ok((
        count.closest.load(Ordering::Relaxed) as f64 / samples,
        count.shadow.load(Ordering::Relaxed) as f64 / samples,
    ))
}

/// Every strategy at every count of `plan` against `reference`; one progress step per row.
///
/// # Errors
/// When a render is refused, or the reference is not of the box's size.
pub fn measure(
    plan: &Plan,
    reference: &LinearImage,
    progress: &Progress,
) -> anyhow::Result<Vec<Row>> {
    let strategies = Strategy::all();
    let pixels = f64::from(reference.width() * reference.height());
    progress.extend((strategies.len() * plan.spp.len()) as u64);
    let mut rows = Vec::new();
    for strategy in strategies {
        let scene = strategy.scene()?;
        let plain = Strategy {
            refine: None,
            ..strategy
        };
        let (vertices, shadow) = rays_per_sample(&plain.scene()?, 4)?;
        for &spp in &plan.spp {
            // The same seeds for every strategy at equal samples per pixel.
            let seed = stream_rng(plan.seed, &[u64::from(spp)]).next_u64();
            let start = Instant::now();
            let image = scene.render(&overrides(spp, seed), &Progress::hidden())?;
            let seconds = start.elapsed().as_secs_f64();
            anyhow::ensure!(
                (image.width(), image.height()) == (reference.width(), reference.height()),
                "the reference is {}×{} pixels, the box {}×{}: make it again with \
                 `ch09-path-tracing reference`",
                reference.width(),
                reference.height(),
                image.width(),
                image.height()
            );
            let samples_per_pixel = match strategy.refine {
                None => f64::from(spp),
                Some(most) => refined_samples_per_pixel(&plain.scene()?, &scene, spp, seed, most)?,
            };
            rows.push(Row {
                strategy,
                measurement: Measurement {
                    strategy: strategy.name(),
                    n: u64::from(spp),
                    seconds,
                    rmse: (image.squared_error(reference) / pixels).sqrt(),
                },
                samples_per_pixel,
                vertices_per_sample: vertices,
                shadow_rays_per_sample: shadow,
            });
            progress.step();
        }
    }
    Ok(rows)
}

/// The box's pixels, 256 × 256.
const BOX_PIXELS: f64 = 256.0 * 256.0;

/// Mitsuba 3's box at the most samples of `plan`, by each of its samplers, against
/// `reference`: the sampler, the RMSE and the seconds.
///
/// # Errors
/// Why it could not be measured (Python or Mitsuba missing, its render failed), for the notes.
pub fn mitsuba_rows(
    plan: &Plan,
    reference: &LinearImage,
) -> Result<Vec<(String, f64, f64)>, String> {
    let most = plan.spp.iter().copied().max().unwrap_or(1);
    let pixels = f64::from(reference.width() * reference.height());
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    mitsuba::SAMPLERS
        .iter()
        .map(|&sampler| {
            let render = mitsuba::render(sampler, most, plan.seed, dir.path())
                .map_err(|e| format!("{e:#}"))?;
            if (render.image.width(), render.image.height())
                != (reference.width(), reference.height())
            {
                return Err("Mitsuba's image is not the box's size".to_owned());
            }
            let rmse = (render.image.squared_error(reference) / pixels).sqrt();
            Ok((sampler.to_owned(), rmse, render.seconds))
        })
        .collect()
}

/// The report's notes: at the most samples, each strategy's error, efficiency, camera samples
/// and path vertices per second, and its rays per sample; then Mitsuba 3's box in the same run.
#[must_use]
pub fn notes(
    plan: &Plan,
    rows: &[Row],
    mitsuba: &Result<Vec<(String, f64, f64)>, String>,
) -> String {
    let most = plan.spp.iter().copied().max().unwrap_or(1);
    let mut text = format!(
        "At {most} samples per pixel, on both cores: the error, the efficiency 1/(MSE × s), the \
         camera samples and the path vertices (closest-hit queries: the camera ray's and each \
         bounce's) per second, and the rays each camera sample traces (counted in a render of \
         its own at 4 samples per pixel):\n\n\
         | strategy | samples per pixel | RMSE | efficiency | M samples/s | M vertices/s | vertices per sample | shadow rays per sample |\n\
         |---|---:|---:|---:|---:|---:|---:|---:|\n"
    );
    for row in rows.iter().filter(|r| r.measurement.n == u64::from(most)) {
        let m = &row.measurement;
        let samples = BOX_PIXELS * row.samples_per_pixel;
        text.push_str(&format!(
            "| {} | {:.1} | {:.3e} | {:.3e} | {:.2} | {:.2} | {:.2} | {:.2} |\n",
            m.strategy,
            row.samples_per_pixel,
            m.rmse,
            m.efficiency(),
            samples / m.seconds / 1e6,
            samples * row.vertices_per_sample / m.seconds / 1e6,
            row.vertices_per_sample,
            row.shadow_rays_per_sample,
        ));
    }
    let at_most: Vec<&Row> = rows
        .iter()
        .filter(|r| r.measurement.n == u64::from(most))
        .collect();
    let shipped = at_most
        .iter()
        .find(|r| r.strategy == Strategy::shipped())
        .map(|r| r.measurement.efficiency());
    let best = at_most
        .iter()
        .map(|r| r.measurement.efficiency())
        .fold(f64::NAN, f64::max);
    text.push_str(&format!(
        "\nThe standard to beat, in the same run: Mitsuba 3's `path` integrator (its vectorised \
         CPU variant, `llvm_ad_rgb`) on its own Cornell box, the scene this one's was copied \
         from, its light's surface black as this one's, paths of at most 8 segments, roulette \
         from the fifth vertex, the same 256² film and Gaussian filter, {most} samples per pixel \
         by each of its samplers, timed after a first render that compiles its kernels:\n\n"
    ));
    match mitsuba {
        Ok(renders) => {
            text.push_str(
                "| Mitsuba's sampler | RMSE | seconds | efficiency | the shipped strategy's over it | the best strategy's over it |\n\
                 |---|---:|---:|---:|---:|---:|\n",
            );
            for (sampler, rmse, seconds) in renders {
                let efficiency = 1.0 / (rmse * rmse * seconds);
                let shipped = shipped.map_or(f64::NAN, |e| e / efficiency);
                text.push_str(&format!(
                    "| {sampler} | {rmse:.3e} | {seconds:.3e} | {efficiency:.3e} | {shipped:.2} | \
                     {:.2} |\n",
                    best / efficiency
                ));
            }
        }
        Err(why) => text.push_str(&format!("Not measured in this run: {why}.\n")),
    }
    text
}
