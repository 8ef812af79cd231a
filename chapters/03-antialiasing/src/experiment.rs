//! Speed against error: the edge scene rendered with each pixel pattern under the box filter,
//! whose exact pixel values are the covered area fractions ([`crate::coverage`]); the RMSE of the
//! image against them at growing samples per pixel, and the seconds per image. Then the uniform
//! and stratified patterns under the other filters, against each filter's converged image
//! ([`filtered_reference`]); and the renderer's primary-ray throughput against obvhs's raw
//! traversal of the same rays ([`throughput`]).
//!
//! What to expect, per pixel of coverage `c` with `n` samples: the uniform pattern's error is a
//! binomial mean's, MSE `c(1 − c)/n`; the stratified pattern's only comes from the strata the
//! edge crosses, MSE `Σ_s c_s(1 − c_s)/n²` over strata of coverage `c_s`, and since a line crosses
//! `O(√n)` of the `n` strata, that is `O(n^{-3/2})`: RMSE slopes −1/2 and −3/4. The centre
//! pattern's error does not fall at all: every sample is the same ray.

pub mod filtered_reference;
pub mod raw_traversal;
pub mod terrain;
pub mod throughput;

use std::time::Instant;

use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::rng::stream_rng;
use glam::{DVec2, UVec2};
use rand_core::Rng;

use crate::coverage::{pixel_coverage, square_coverage};
use crate::filter::{AnyFilter, BoxFilter, FilterName};
use crate::pattern::PatternName;
use crate::scene::{SceneName, edge_half_plane};

use filtered_reference::filtered_edge_reference;

/// How the experiment is run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plan {
    /// The seed of every render, `stream_rng(seed, [pattern, spp, repetition])`.
    pub seed: u64,
    /// Independent renders per (pattern, spp), whose squared errors are pooled.
    pub repetitions: u64,
    /// The image's width and height.
    pub size: u32,
    /// The samples per pixel, all squares (for the stratified pattern).
    pub spps: Vec<u32>,
    /// The filters besides the box whose rows follow, at the same spps.
    pub filters: Vec<FilterName>,
    /// The patterns of the filter rows.
    pub filter_patterns: Vec<PatternName>,
    /// The image's width and height for the filter rows (a wide filter costs more per sample).
    pub filter_size: u32,
    /// Independent renders per (pattern, filter, spp).
    pub filter_repetitions: u64,
}

impl Default for Plan {
    /// A 64 × 64 image, 4 renders at 1, 4, 16, 64, 256 and 1024 samples per pixel; the tent,
    /// Gaussian, Mitchell and Lanczos filters under the uniform and stratified patterns on a
    /// 32 × 32 image, 2 renders each.
    fn default() -> Self {
        Self {
            seed: 3,
            repetitions: 4,
            size: 64,
            spps: vec![1, 4, 16, 64, 256, 1024],
            filters: vec![
                FilterName::Tent,
                FilterName::Gaussian,
                FilterName::Mitchell,
                FilterName::Lanczos,
            ],
            filter_patterns: vec![PatternName::Uniform, PatternName::Stratified],
            filter_size: 32,
            filter_repetitions: 2,
        }
    }
}

/// The exact box-filtered image of the edge scene: each pixel's covered fraction, row by row.
#[must_use]
pub fn edge_reference(resolution: UVec2) -> Vec<f64> {
    let edge = edge_half_plane(resolution);
    (0..resolution.y)
        .flat_map(|y| (0..resolution.x).map(move |x| pixel_coverage(&edge, x, y)))
        .collect()
}

/// The seed of render `repetition` of `pattern` at `spp` samples per pixel.
#[must_use]
pub fn render_seed(plan_seed: u64, pattern: PatternName, spp: u32, repetition: u64) -> u64 {
    let index = PatternName::ALL
        .iter()
        .position(|&p| p == pattern)
        .unwrap_or(0);
    stream_rng(plan_seed, &[index as u64, u64::from(spp), repetition]).next_u64()
}

/// The seed of render `repetition` of `pattern` under `filter` at `spp` samples per pixel, for
/// the filter rows: `stream_rng(seed, [pattern, spp, repetition, 1 + filter])`, a stream apart
/// from every [`render_seed`] (which has three keys).
#[must_use]
pub fn filter_render_seed(
    plan_seed: u64,
    pattern: PatternName,
    filter: FilterName,
    spp: u32,
    repetition: u64,
) -> u64 {
    // Fieldless enums: `as` gives the declaration order, the order of their `ALL` lists.
    let keys = [
        pattern as u64,
        u64::from(spp),
        repetition,
        1 + filter as u64,
    ];
    stream_rng(plan_seed, &keys).next_u64()
}

/// The mean squared error over the pixels of one box-filtered render of the edge scene against
/// `reference` (from [`edge_reference`]).
///
/// # Errors
/// When the pattern cannot take `spp` samples or the image is empty.
pub fn edge_mse(
    pattern: PatternName,
    spp: u32,
    seed: u64,
    resolution: UVec2,
    reference: &[f64],
) -> anyhow::Result<f64> {
    let filter = AnyFilter::Box(BoxFilter::default());
    filtered_edge_mse(pattern, filter, spp, seed, resolution, reference)
}

/// The mean squared error over the pixels of one render of the edge scene under `filter`
/// against `reference` (from [`filtered_edge_reference`] for that filter).
///
/// # Errors
/// When the pattern cannot take `spp` samples or the image is empty.
pub fn filtered_edge_mse(
    pattern: PatternName,
    filter: AnyFilter,
    spp: u32,
    seed: u64,
    resolution: UVec2,
    reference: &[f64],
) -> anyhow::Result<f64> {
    let pattern = pattern.build(spp, seed)?;
    let image = SceneName::Edge.render(resolution, &pattern, filter, seed, &Progress::hidden())?;
    let squared: f64 = image
        .pixels()
        .iter()
        .zip(reference)
        .map(|(p, &exact)| (f64::from(p.x) - exact).powi(2))
        .sum();
    Ok(squared / reference.len() as f64)
}

/// The mean and variance of the image MSE of [`edge_mse`] over the randomness of the samples,
/// exactly, for the uniform and the stratified pattern (`None` for the others), averaged over
/// `repetitions` independent renders.
///
/// Per pixel, the error `e` is a normalised sum of independent Bernoulli variables: one of
/// probability `c` per sample for the uniform pattern, one of probability `c_s` per stratum for
/// the stratified one. With `v = p(1 − p)` and the fourth cumulant `κ₄ = v(1 − 6v)` of each,
/// `E[e²] = Σ v / n²` and `E[e⁴] = (Σ κ₄ + 3(Σ v)²) / n⁴`.
#[must_use]
pub fn edge_mse_moments(
    pattern: PatternName,
    spp: u32,
    resolution: UVec2,
    repetitions: u64,
) -> Option<(f64, f64)> {
    let edge = edge_half_plane(resolution);
    let n = f64::from(spp);
    let side = spp.isqrt();
    let (mut mean, mut variance) = (0.0, 0.0);
    for y in 0..resolution.y {
        for x in 0..resolution.x {
            let (mut sum_v, mut sum_k4) = (0.0, 0.0);
            let mut add = |p: f64, count: f64| {
                let v = p * (1.0 - p);
                sum_v += count * v;
                sum_k4 += count * v * (1.0 - 6.0 * v);
            };
            match pattern {
                PatternName::Uniform => add(pixel_coverage(&edge, x, y), n),
                PatternName::Stratified if side * side == spp => {
                    let step = 1.0 / f64::from(side);
                    for j in 0..side {
                        for i in 0..side {
                            let min = DVec2::new(
                                f64::from(x) + f64::from(i) * step,
                                f64::from(y) + f64::from(j) * step,
                            );
                            add(square_coverage(&edge, min, step), 1.0);
                        }
                    }
                }
                _ => return None,
            }
            let e2 = sum_v / (n * n);
            let e4 = (sum_k4 + 3.0 * sum_v * sum_v) / n.powi(4);
            mean += e2;
            variance += e4 - e2 * e2;
        }
    }
    let pixels = f64::from(resolution.x) * f64::from(resolution.y);
    Some((
        mean / pixels,
        variance / (pixels * pixels * repetitions as f64),
    ))
}

/// Every pattern at every spp of the plan under the box filter, then every filter pattern under
/// every further filter: seconds per image and RMSE against the exact image (the covered fractions
/// for the box, [`filtered_edge_reference`] for the others), pooled over the repetitions; one
/// progress step per row.
///
/// # Errors
/// When a render cannot be set up (a non-square spp for the stratified pattern).
pub fn measure(plan: &Plan, progress: &Progress) -> anyhow::Result<Vec<Measurement>> {
    let filter_rows = plan.filters.len() * plan.filter_patterns.len();
    progress.extend(((PatternName::ALL.len() + filter_rows) * plan.spps.len()) as u64);
    let resolution = UVec2::splat(plan.size);
    let reference = edge_reference(resolution);
    let boxed = AnyFilter::Box(BoxFilter::default());
    let mut rows = Vec::new();
    for pattern in PatternName::ALL {
        for &spp in &plan.spps {
            let seeds = |rep| render_seed(plan.seed, pattern, spp, rep);
            let (seconds, mse) = pooled(plan.repetitions, seeds, |seed| {
                filtered_edge_mse(pattern, boxed, spp, seed, resolution, &reference)
            })?;
            rows.push(row(pattern.name().to_owned(), spp, seconds, mse));
            progress.step();
        }
    }
    let resolution = UVec2::splat(plan.filter_size);
    for &filter in &plan.filters {
        let reference = filtered_edge_reference(&filter.build(), resolution);
        for &pattern in &plan.filter_patterns {
            for &spp in &plan.spps {
                let seeds = |rep| filter_render_seed(plan.seed, pattern, filter, spp, rep);
                let (seconds, mse) = pooled(plan.filter_repetitions, seeds, |seed| {
                    filtered_edge_mse(pattern, filter.build(), spp, seed, resolution, &reference)
                })?;
                rows.push(row(format!("{pattern}+{filter}"), spp, seconds, mse));
                progress.step();
            }
        }
    }
    Ok(rows)
}

/// Seconds per render and MSE, both averaged over `repetitions` renders seeded by `seeds`.
fn pooled(
    repetitions: u64,
    seeds: impl Fn(u64) -> u64,
    mse: impl Fn(u64) -> anyhow::Result<f64>,
) -> anyhow::Result<(f64, f64)> {
    let start = Instant::now();
    let mut sum = 0.0;
    for rep in 0..repetitions {
        sum += mse(seeds(rep))?;
    }
    let reps = repetitions.max(1) as f64;
    Ok((start.elapsed().as_secs_f64() / reps, sum / reps))
}

/// The measurement of `strategy` at `spp` from its seconds per image and pooled MSE.
fn row(strategy: String, spp: u32, seconds: f64, mse: f64) -> Measurement {
    Measurement {
        strategy,
        n: u64::from(spp),
        seconds,
        rmse: mse.sqrt(),
    }
}

/// What the experiment estimates, for the report.
#[must_use]
pub fn description(plan: &Plan) -> String {
    let filters: Vec<&str> = plan.filters.iter().map(|f| f.name()).collect();
    let patterns: Vec<&str> = plan.filter_patterns.iter().map(|p| p.name()).collect();
    format!(
        "A sharp black/white edge at 20° seen straight on by the pinhole camera, rendered at \
         {s} × {s} pixels with the box filter over each pixel; the exact value of a pixel is the \
         fraction of it on the white side, computed by clipping. RMSE over all pixels, pooled over \
         {r} renders, at n = {spps:?} samples per pixel; seconds per image. Expected slopes of \
         RMSE against n: −1/2 for uniform offsets, −3/4 for stratified ones (only the strata the \
         edge crosses are uncertain), 0 for the pixel centre (each sample is the same ray). \
         The rows `<pattern>+<filter>` render the same edge at {fs} × {fs} pixels ({fr} renders \
         each) with the {patterns} patterns under the {filters} filters, against each filter's \
         converged image: the filter-weighted fraction `∫ f·χ / ∫ f` over its support within \
         the image, by Gauss–Legendre quadrature on half-pixel cells (within about 1e-6 of the \
         film's limit, far below the RMSEs). Their efficiencies compare patterns under one \
         filter; across filters the references differ.",
        s = plan.size,
        r = plan.repetitions,
        spps = plan.spps,
        fs = plan.filter_size,
        fr = plan.filter_repetitions,
        patterns = patterns.join(" and "),
        filters = filters.join(", "),
    )
}
