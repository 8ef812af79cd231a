//! The moving edge against its closed form: a white region whose edge crosses the film at a
//! known speed, rendered with a time per ray and strobed.
//!
//! With uniform pixel offsets and independent times, each sample of a pixel is white with the
//! probability `p` of the exact time-averaged value, so the pixel's white count is binomial and
//! `Σ (k − N·p)² / (N·p·(1 − p))` over the pixels is χ² with one degree of freedom per pixel
//! (`N` = 1024 samples make the normal approximation good). Strobed images are binomial too, each
//! around the coverage at its own instant. Each of these tests is at significance 0.001.
//!
//! Over many seeds, the lecture's strobed images are unbiased: their mean is the smooth ramp. The
//! pixels of one strobed render share its instants and so are correlated; the test bounds each
//! pixel's mean by 4 of its standard errors, and all of them at once by the union bound.

use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene_file::FilmDescription;
use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::scene_file::SamplerDescription;
use ch05_motion_blur::edge::moving_edge_pixel;
use ch05_motion_blur::edge::moving_edge_pixel_variance;
use ch05_motion_blur::experiment::{Plan, edge_reference, edge_scene};
use ch05_motion_blur::scene_file::ShutterDescription;
use ch05_motion_blur::shutter::Shutter;
use ch05_motion_blur::strobe::{StrobeInstants, image_time};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::sampler::Dimensions;
use glam::UVec2;
use statrs::distribution::{ChiSquared, ContinuousCDF};

const SPP: u32 = 1024;
const ALPHA: f64 = 1e-3;

fn plan(width: u32, edge: (f64, f64)) -> Plan {
    Plan {
        size: UVec2::new(width, 1),
        edge,
        ..Plan::default()
    }
}

/// The edge scene rendered at `spp` with uniform pixel offsets and independent times, strobed
/// with `(images, instants)` when given.
fn render_at(
    plan: &Plan,
    strobe: Option<(u32, StrobeInstants)>,
    spp: u32,
    seed: u64,
) -> LinearImage {
    let mut scene = edge_scene(plan, strobe.map(|(images, _)| images)).expect("the edge scene");
    let tables = &mut scene.description.tables;
    let film = tables.required::<FilmDescription>().clone();
    tables.set(FilmDescription {
        pattern: PatternName::Uniform,
        ..film
    });
    tables.set(SamplerDescription {
        dimensions: Dimensions::Independent,
    });
    if let Some((_, instants)) = strobe {
        let shutter = tables.get::<ShutterDescription>().cloned();
        tables.set(ShutterDescription {
            instants: Some(instants),
            ..shutter.expect("the edge scene has a [shutter]")
        });
    }
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: Some(seed),
        resolution: None,
        threads: None,
    };
    scene
        .render(&overrides, &Progress::hidden())
        .expect("renders")
}

/// As [`render_at`] at [`SPP`].
fn render(plan: &Plan, strobe: Option<(u32, StrobeInstants)>, seed: u64) -> LinearImage {
    render_at(plan, strobe, SPP, seed)
}

/// The χ² statistic of the pixel values of row 0 of `image` against the binomial means `mean`
/// and variances `variance` (per sample value), and its degrees of freedom; pixels whose
/// variance is zero must equal their mean exactly.
fn chi_square(image: &LinearImage, mean: &[f64], variance: &[f64]) -> (f64, u64) {
    let (mut statistic, mut dof) = (0.0, 0);
    for (x, (&m, &v)) in (0..).zip(mean.iter().zip(variance)) {
        let value = f64::from(image.get(x, 0).x);
        if v < 1e-9 {
            assert!(
                (value - m).abs() < 1e-6,
                "pixel {x}, certain: expected {m} ± 1e-6, got {value}"
            );
            continue;
        }
        statistic += (value - m).powi(2) / v;
        dof += 1;
    }
    (statistic, dof)
}

fn assert_accepted(statistic: f64, dof: u64, what: &str) {
    let p = ChiSquared::new(dof as f64).expect("dof").sf(statistic);
    assert!(
        p > ALPHA,
        "{what}: χ² = {statistic:.2} over {dof} degrees of freedom: expected below {:.2} \
         (α = {ALPHA}), got p = {p:.2e}",
        ChiSquared::new(dof as f64)
            .expect("dof")
            .inverse_cdf(1.0 - ALPHA)
    );
}

/// The per-ray test for an edge moving from `start` to `end` across `width` pixels.
fn per_ray_matches_the_closed_form(width: u32, start: f64, end: f64, seed: u64) {
    let plan = plan(width, (start, end));
    let image = render(&plan, None, seed);
    let mean = edge_reference(&plan);
    let variance: Vec<f64> = mean
        .iter()
        .map(|p| p * (1.0 - p) / f64::from(SPP))
        .collect();
    let (statistic, dof) = chi_square(&image, &mean, &variance);
    assert!(
        dof as f64 >= (end - start).abs() - 2.0,
        "{start} → {end}: uncertain pixels: expected at least {} (the ramp's width less 2), \
         got {dof}",
        (end - start).abs() - 2.0
    );
    assert_accepted(statistic, dof, &format!("{start} → {end}"));
}

#[test]
fn a_time_per_ray_gives_the_exact_ramp_of_an_edge_moving_16_pixels() {
    per_ray_matches_the_closed_form(32, 8.0, 24.0, 1);
}

#[test]
fn a_time_per_ray_gives_the_exact_ramp_of_an_edge_moving_100_pixels() {
    per_ray_matches_the_closed_form(112, 4.0, 104.0, 2);
}

#[test]
fn an_edge_moving_left_is_the_mirror_image() {
    per_ray_matches_the_closed_form(32, 20.0, 9.5, 3);
}

/// The edge's film position at `time` of the edge scene's shutter, `[0, 1]`.
fn edge_at(plan: &Plan, time: f32) -> f64 {
    plan.edge.0 + (plan.edge.1 - plan.edge.0) * f64::from(time)
}

/// Checks that `image`, strobed at the edge positions `instants` with `SPP/N` samples each,
/// passes the χ² test against the mean of the edge's coverage at those instants, and fails it,
/// far out of the noise, against the smooth ramp; returns the test's degrees of freedom (its
/// uncertain pixels).
fn strobed_matches_its_instants(plan: &Plan, image: &LinearImage, instants: &[f64]) -> u64 {
    let width = plan.size.x;
    let per_image = f64::from(SPP) / instants.len() as f64;
    let coverage = |x: u32, edge: f64| moving_edge_pixel(x, edge, edge);
    let n = instants.len() as f64;
    let mean: Vec<f64> = (0..width)
        .map(|x| instants.iter().map(|&e| coverage(x, e)).sum::<f64>() / n)
        .collect();
    let variance: Vec<f64> = (0..width)
        .map(|x| {
            let sum: f64 = instants
                .iter()
                .map(|&e| coverage(x, e) * (1.0 - coverage(x, e)))
                .sum();
            sum / (n * n * per_image)
        })
        .collect();
    let (statistic, dof) = chi_square(image, &mean, &variance);
    assert_accepted(statistic, dof, "strobed, against its instants");
    // …and so it is not the smooth ramp: the staircase stands far out of the noise.
    let exact = edge_reference(plan);
    let variance_of_ramp: Vec<f64> = exact
        .iter()
        .map(|p| (p * (1.0 - p) / f64::from(SPP)).max(1e-9))
        .collect();
    let off_ramp: f64 = (0..width)
        .map(|x| {
            (f64::from(image.get(x, 0).x) - exact[x as usize]).powi(2)
                / variance_of_ramp[x as usize]
        })
        .sum();
    let p = ChiSquared::new(f64::from(width)).expect("dof").sf(off_ramp);
    assert!(
        p < ALPHA,
        "strobed, against the smooth ramp: χ² = {off_ramp:.2} over {width} degrees of \
         freedom: expected above {:.2} (α = {ALPHA}), got p = {p:.2e}",
        ChiSquared::new(f64::from(width))
            .expect("dof")
            .inverse_cdf(1.0 - ALPHA)
    );
    dof
}

#[test]
fn strobed_images_at_the_midpoints_average_the_edge_there() {
    // The midpoints put the edge at 10.3, 14.3, 18.3 and 22.3: four pixels half-covered.
    let images = 4;
    let plan = plan(32, (8.3, 24.3));
    let image = render(&plan, Some((images, StrobeInstants::Midpoint)), 4);
    let instants: Vec<f64> = (0..images)
        .map(|k| {
            plan.edge.0 + (plan.edge.1 - plan.edge.0) * (f64::from(k) + 0.5) / f64::from(images)
        })
        .collect();
    let dof = strobed_matches_its_instants(&plan, &image, &instants);
    assert_eq!(dof, 4, "one uncertain pixel per instant");
}

#[test]
fn strobed_images_at_random_instants_average_the_edge_at_their_own_instants() {
    // Every ray of image k sees the edge where it is at the image's one instant: each image
    // leaves one uncertain pixel, the one its edge lies in, and nothing of the ramp between.
    let (images, seed) = (4, 4);
    let plan = plan(32, (8.3, 24.3));
    let image = render(&plan, Some((images, StrobeInstants::Random)), seed);
    let shutter = Shutter::new(0.0, 1.0).expect("the edge scene's shutter");
    let times: Vec<f32> = (0..images)
        .map(|k| image_time(&shutter, StrobeInstants::Random, seed, k, images))
        .collect();
    let instants: Vec<f64> = times.iter().map(|&t| edge_at(&plan, t)).collect();
    let dof = strobed_matches_its_instants(&plan, &image, &instants);
    let mut pixels: Vec<u64> = instants.iter().map(|e| e.floor() as u64).collect();
    pixels.sort_unstable();
    pixels.dedup();
    assert_eq!(
        dof,
        pixels.len() as u64,
        "uncertain pixels: one per pixel an instant's edge lies in, edges at {instants:?}"
    );
    // The instants are this seed's random ones, not the midpoints.
    let midpoints = (0..images).map(|k| (k as f32 + 0.5) / images as f32);
    assert!(
        times
            .iter()
            .zip(midpoints)
            .any(|(t, m)| (t - m).abs() > 0.01),
        "seed {seed}: expected an instant more than 0.01 from its midpoint, got {times:?}"
    );
}

/// The largest of the pixels' distances, in standard errors, of the mean over `seeds` renders
/// of `images` strobed images at `instants` (`spp` samples each render) from the smooth ramp,
/// the standard errors those of the lecture's random instants.
fn standard_errors_off_the_ramp(
    plan: &Plan,
    (images, instants): (u32, StrobeInstants),
    spp: u32,
    seeds: u64,
) -> f64 {
    let width = plan.size.x;
    let mut mean = vec![0.0; width as usize];
    for seed in 0..seeds {
        let image = render_at(plan, Some((images, instants)), spp, 1000 + seed);
        for (x, m) in (0..width).zip(&mut mean) {
            *m += f64::from(image.get(x, 0).x) / seeds as f64;
        }
    }
    let exact = edge_reference(plan);
    let mut worst = 0.0_f64;
    for (x, (&m, &p)) in (0..width).zip(mean.iter().zip(&exact)) {
        // One render's pixel: the spread of the mean coverage at N uniform instants, plus the
        // binomial noise of its samples around it, E[c(1 − c)]/spp.
        let spread = moving_edge_pixel_variance(x, plan.edge.0, plan.edge.1);
        let variance = spread / f64::from(images) + (p * (1.0 - p) - spread) / f64::from(spp);
        if variance < 1e-12 {
            assert!(
                (m - p).abs() < 1e-6,
                "pixel {x}, certain: expected a mean of {p} ± 1e-6, got {m}"
            );
            continue;
        }
        worst = worst.max((m - p).abs() / (variance / seeds as f64).sqrt());
    }
    worst
}

/// Standard errors a pixel's mean may stray: for 32 pixels at once the union bound gives a false
/// alarm of at most 32 · P(|Z| > 4) = 2.0e-3.
const K: f64 = 4.0;

/// The renders averaged, each at a seed of its own.
const SEEDS: u64 = 1024;

#[test]
fn strobed_images_at_random_instants_average_to_the_smooth_ramp_over_seeds() {
    let plan = plan(32, (8.3, 24.3));
    let random = standard_errors_off_the_ramp(&plan, (4, StrobeInstants::Random), 16, SEEDS);
    assert!(
        random < K,
        "the mean of {SEEDS} strobed renders at random instants: expected every pixel within \
         {K} standard errors of the ramp, got {random:.2} at the worst"
    );
    // The same test sees the midpoints' staircase: their mean over seeds keeps its bias.
    let midpoint = standard_errors_off_the_ramp(&plan, (4, StrobeInstants::Midpoint), 16, SEEDS);
    assert!(
        midpoint > 2.0 * K,
        "the mean of {SEEDS} strobed renders at the midpoints: expected more than {} standard \
         errors off the ramp at the worst pixel, got {midpoint:.2}",
        2.0 * K
    );
}

#[test]
fn a_still_edge_is_a_step_that_no_motion_blurs() {
    // Zero velocity: the edge at 10.25 stays put; every pixel but one is certain.
    let plan = plan(32, (10.25, 10.25));
    let image = render(&plan, None, 5);
    let mean = edge_reference(&plan);
    let variance: Vec<f64> = mean
        .iter()
        .map(|p| p * (1.0 - p) / f64::from(SPP))
        .collect();
    let (statistic, dof) = chi_square(&image, &mean, &variance);
    assert_eq!(dof, 1, "only the pixel the edge lies in is uncertain");
    assert_accepted(statistic, dof, "a still edge");
}
