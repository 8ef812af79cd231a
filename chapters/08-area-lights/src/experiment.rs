//! Speed against error on the Cornell box, the project's benchmark: the light's points drawn
//! independently, stratified or by Sobol′, one per pixel sample or four per pixel sample with a
//! quarter of the pixel samples, at equal shadow rays per pixel, against a converged reference;
//! and the best of them refined, with more samples where two pilots find the image noisiest.

use std::path::Path;
use std::time::Instant;

use ch03_antialiasing::refine::{self, SampleMap};
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::output::LinearImage;
use drt_common::rng::stream_rng;
use rand_core::Rng;

use crate::reference::ReferenceInfo;
use ch03_antialiasing::scene_file::FilmDescription;
use drt_common::scene::{Scene, SceneFormat};

use crate::AreaLights;
pub use crate::scenes::{CORNELL_SCENE, CORNELL_SCENE_PATH};
use crate::shadow_rays::{RawObvhs, parallelograms, renderer_occluded, shadow_rays, throughput};
pub use crate::strategy::{REFINE, Strategy};

/// What the experiment measures.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every render.
    pub seed: u64,
    /// Shadow rays per pixel: squares whose quarter is a square too.
    pub rays: Vec<u32>,
}

impl Default for Plan {
    /// The box at its own 256 × 256 pixels, at 16, 64 and 256 shadow rays per pixel.
    fn default() -> Self {
        Self {
            seed: 10,
            rays: vec![16, 64, 256],
        }
    }
}

/// One line on what the experiment measures.
#[must_use]
pub fn description(reference: &ReferenceInfo) -> String {
    format!(
        "The Cornell box at its 256×256 pixels, direct lighting, at equal shadow rays per pixel \
         (n): one light sample per pixel sample at n samples per pixel, or four at n/4, the \
         light's points independent, stratified or Sobol′, the pixels' positions stratified; \
         then everything independent, Halton or Sobol′ pixels with Sobol′ light points, and \
         Sobol′ pixels refined: up to {REFINE} times the samples where two pilots of n/16 find the \
         image noisiest (n counts the base samples; the pilots' and the refinement's are in the \
         notes' samples per pixel). \
         RMSE against the shipped reference of 2 × {} samples per pixel of Sobol′, whose own \
         RMSE is about {:.1e}.",
        reference.half_spp, reference.own_rmse
    )
}

/// One row of the experiment: the measurement, and the RMSE over the pixels that do not see
/// the light through their filter.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The strategy measured.
    pub strategy: Strategy,
    /// Time and RMSE over every pixel.
    pub measurement: Measurement,
    /// RMSE over the pixels away from the visible light.
    pub rmse_away_from_light: f64,
    /// The camera samples traced per pixel, a refined render's pilots included.
    pub samples_per_pixel: f64,
}

/// The camera samples per pixel that a render of `scene` (drawn by `strategy`) at `spp` and
/// `seed` traces: `spp`, or, refined, the two pilots' and `spp` times the mean factor of its map,
/// made again here from the same pilots.
///
/// # Errors
/// When a pilot's render fails.
pub fn samples_per_pixel(
    strategy: Strategy,
    scene: &Scene<AreaLights>,
    spp: u32,
    seed: u64,
) -> anyhow::Result<f64> {
    let Some(most) = strategy.refine else {
        return Ok(f64::from(spp));
    };
    let plain = Strategy {
        refine: None,
        ..strategy
    }
    .scene()?;
    refined_samples_per_pixel(&plain, scene, spp, seed, most)
}

/// The camera samples per pixel that `refined`, refined to at most `most` times `spp`, traces
/// at `spp` and `seed`: its two pilots' (renders of `plain`, the same scene unrefined) and `spp`
/// times the mean factor of the map they make.
///
/// # Errors
/// When a pilot's render fails.
pub fn refined_samples_per_pixel<F: SceneFormat>(
    plain: &Scene<F>,
    refined: &Scene<F>,
    spp: u32,
    seed: u64,
    most: u32,
) -> anyhow::Result<f64> {
    let pilot_spp = refine::pilot_spp(spp);
    let [a, b] = refine::pilot_seeds(seed)
        .map(|seed| plain.render(&overrides(pilot_spp, seed), &Progress::hidden()));
    let filter = refined
        .description
        .required::<FilmDescription>()
        .filter()
        .map_err(|(_, m)| anyhow::anyhow!(m))?;
    let map = SampleMap::from_pilots(&a?, &b?, refine::reach(&filter), most);
    Ok(2.0 * f64::from(pilot_spp) + f64::from(spp) * map.mean_factor())
}

/// The radiance above which a reference pixel sees the light (the lit walls stay below 1).
const SEES_THE_LIGHT: f32 = 2.0;

/// Pixels farther than this from one that sees the light are away from it: the filter's
/// radius, so that no sample of the light reaches them.
const LIGHT_MARGIN: i64 = 2;

/// Which pixels of `reference` are away from the visible light.
#[must_use]
pub fn away_from_light(reference: &LinearImage) -> Vec<bool> {
    let (w, h) = (i64::from(reference.width()), i64::from(reference.height()));
    let sees = |x: i64, y: i64| {
        (0..w).contains(&x)
            && (0..h).contains(&y)
            && reference.get(x as u32, y as u32).max_element() > SEES_THE_LIGHT
    };
    let mut away = Vec::with_capacity((w * h) as usize);
    for y in 0..h {
        for x in 0..w {
            let near = (-LIGHT_MARGIN..=LIGHT_MARGIN)
                .any(|dy| (-LIGHT_MARGIN..=LIGHT_MARGIN).any(|dx| sees(x + dx, y + dy)));
            away.push(!near);
        }
    }
    away
}

/// Which `side × side` blocks of `reference` (row of blocks by row) lie wholly away from the
/// visible light, by [`away_from_light`].
#[must_use]
pub fn blocks_away_from_light(reference: &LinearImage, side: u32) -> Vec<bool> {
    let away = away_from_light(reference);
    let width = reference.width();
    let (columns, rows) = (width / side, reference.height() / side);
    (0..rows * columns)
        .map(|index| {
            let (bx, by) = (index % columns, index / columns);
            (by * side..(by + 1) * side)
                .all(|y| (bx * side..(bx + 1) * side).all(|x| away[(y * width + x) as usize]))
        })
        .collect()
}

/// The summed squared error of `image` against `reference` over the pixels `keep` selects.
fn squared_error_where(image: &LinearImage, reference: &LinearImage, keep: &[bool]) -> f64 {
    image
        .pixels()
        .iter()
        .zip(reference.pixels())
        .zip(keep)
        .filter(|(_, keep)| **keep)
        .map(|((a, b), _)| f64::from((*a - *b).length_squared()) / 3.0)
        .sum()
}

fn overrides(spp: u32, seed: u64) -> RenderOverrides {
    RenderOverrides {
        spp: Some(spp),
        seed: Some(seed),
        resolution: None,
        threads: None,
    }
}

/// Every strategy at every ray count of `plan` against `reference`; one progress step per row.
///
/// # Errors
/// When a render is refused, or the reference is not of the box's size.
pub fn measure(
    plan: &Plan,
    reference: &LinearImage,
    progress: &Progress,
) -> anyhow::Result<Vec<Row>> {
    let strategies = Strategy::all();
    let away = away_from_light(reference);
    let (pixels, away_pixels) = (
        away.len() as f64,
        away.iter().filter(|a| **a).count() as f64,
    );
    progress.extend((strategies.len() * plan.rays.len()) as u64);
    let mut rows = Vec::new();
    for strategy in strategies {
        let scene = strategy.scene()?;
        for &rays in &plan.rays {
            let spp = rays / strategy.light_samples;
            // The same seeds for every strategy: at equal samples per pixel their pixels'
            // positions are the same, so the rows differ by how the light is sampled alone.
            let seed = stream_rng(plan.seed, &[u64::from(spp)]).next_u64();
            let start = Instant::now();
            let image = scene.render(&overrides(spp, seed), &Progress::hidden())?;
            let seconds = start.elapsed().as_secs_f64();
            anyhow::ensure!(
                (image.width(), image.height()) == (reference.width(), reference.height()),
                "the reference is {}×{} pixels, the box {}×{}: make it again with \
                 `ch08-area-lights reference`",
                reference.width(),
                reference.height(),
                image.width(),
                image.height()
            );
            rows.push(Row {
                strategy,
                measurement: Measurement {
                    strategy: strategy.name(),
                    n: u64::from(rays),
                    seconds,
                    rmse: (image.squared_error(reference) / pixels).sqrt(),
                },
                rmse_away_from_light: (squared_error_where(&image, reference, &away) / away_pixels)
                    .sqrt(),
                samples_per_pixel: samples_per_pixel(strategy, &scene, spp, seed)?,
            });
            progress.step();
        }
    }
    Ok(rows)
}

/// The box's pixels, 256 × 256.
const BOX_PIXELS: u32 = 256 * 256;

/// The shadow rays timed for the report.
pub const SHADOW_RAYS: usize = 200_000;

/// The report's notes: camera samples per second of each strategy at the most rays, and the
/// shadow-ray throughput of the renderer against obvhs alone on the same rays of the box.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn notes(plan: &Plan, rows: &[Row]) -> anyhow::Result<String> {
    let most = plan.rays.iter().copied().max().unwrap_or(1);
    let mut text = format!(
        "At {most} shadow rays per pixel, the error over every pixel and over the pixels away \
         from the visible light (farther than the filter's radius from a pixel that sees it), and \
         the camera samples per second on both cores (the image's samples over its time):\n\n\
         | strategy | samples per pixel | RMSE | RMSE away from the light | efficiency | M camera samples/s |\n\
         |---|---:|---:|---:|---:|---:|\n"
    );
    for row in rows.iter().filter(|r| r.measurement.n == u64::from(most)) {
        let m = &row.measurement;
        let spp = row.samples_per_pixel;
        let samples = f64::from(BOX_PIXELS) * spp;
        text.push_str(&format!(
            "| {} | {spp:.1} | {:.3e} | {:.3e} | {:.3e} | {:.2} |\n",
            m.strategy,
            m.rmse,
            row.rmse_away_from_light,
            1.0 / (m.rmse * m.rmse * m.seconds),
            samples / m.seconds / 1e6
        ));
    }
    text.push_str(
        "\nFor scale, an independent vectorised CPU renderer is reported to render the same box \
         (direct lighting, 256², its Gaussian filter, 256 samples per pixel) on this kind of \
         machine at about 10 M camera samples/s: RMSE 0.0061 with independent samples \
         (efficiency about 16,000), 0.00096 in 1.7 s with its best low-discrepancy sampler \
         (about 650,000).\n",
    );
    let scene = AreaLights::parse(Path::new(CORNELL_SCENE_PATH), CORNELL_SCENE)?;
    let rays = shadow_rays(&scene, SHADOW_RAYS, 0.95, plan.seed).unwrap_or_default();
    let raw = RawObvhs::new(&parallelograms(&scene.description));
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
         earliest chapter that renders it and through chapter 08's renderer, best of eight \
         renders on both cores, the two renderers in turns, each first in half of them. The \
         first row renders the same scene through the same renderer twice: its ratio is the \
         measurement's noise.\n\n{}",
        crate::feature_cost::feature_cost_table()?
    ));
    Ok(text)
}
