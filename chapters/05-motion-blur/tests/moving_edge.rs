//! The moving edge against its closed form: a white region whose edge crosses the film at a
//! known speed, rendered with a time per ray and strobed.
//!
//! With uniform pixel offsets and independent times, each sample of a pixel is white with the
//! probability `p` of the exact time-averaged value, so the pixel's white count is binomial and
//! `Σ (k − N·p)² / (N·p·(1 − p))` over the pixels is χ² with one degree of freedom per pixel
//! (`N` = 1024 samples make the normal approximation good). Strobed images are binomial too, each
//! around the coverage at its own instant. Each test is at significance 0.001.

use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene_file::FilmDescription;
use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::scene_file::SamplerDescription;
use ch05_motion_blur::edge::moving_edge_pixel;
use ch05_motion_blur::experiment::{Plan, edge_reference, edge_scene};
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

/// The edge scene rendered with uniform pixel offsets and independent times.
fn render(plan: &Plan, images: Option<u32>, seed: u64) -> LinearImage {
    let mut scene = edge_scene(plan, images).expect("the edge scene");
    let tables = &mut scene.description.tables;
    let film = tables.required::<FilmDescription>().clone();
    tables.set(FilmDescription {
        pattern: PatternName::Uniform,
        ..film
    });
    tables.set(SamplerDescription {
        dimensions: Dimensions::Independent,
    });
    let overrides = RenderOverrides {
        spp: Some(SPP),
        seed: Some(seed),
        resolution: None,
        threads: None,
    };
    scene
        .render(&overrides, &Progress::hidden())
        .expect("renders")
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
                "pixel {x}: {value} where {m} is certain"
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
        "{what}: χ² = {statistic:.1} on {dof} pixels, p = {p:.2e}"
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
        "the ramp is {dof} pixels wide"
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

#[test]
fn strobed_images_average_the_edge_at_their_instants() {
    // The instants put the edge at 10.3, 14.3, 18.3 and 22.3: four pixels half-covered.
    let images = 4;
    let plan = plan(32, (8.3, 24.3));
    let image = render(&plan, Some(images), 4);
    let per_image = f64::from(SPP / images);
    let instants: Vec<f64> = (0..images)
        .map(|k| {
            plan.edge.0 + (plan.edge.1 - plan.edge.0) * (f64::from(k) + 0.5) / f64::from(images)
        })
        .collect();
    let coverage = |x: u32, edge: f64| moving_edge_pixel(x, edge, edge);
    let n = f64::from(images);
    let mean: Vec<f64> = (0..32)
        .map(|x| instants.iter().map(|&e| coverage(x, e)).sum::<f64>() / n)
        .collect();
    let variance: Vec<f64> = (0..32)
        .map(|x| {
            let sum: f64 = instants
                .iter()
                .map(|&e| coverage(x, e) * (1.0 - coverage(x, e)))
                .sum();
            sum / (n * n * per_image)
        })
        .collect();
    let (statistic, dof) = chi_square(&image, &mean, &variance);
    assert_eq!(dof, 4, "one uncertain pixel per instant");
    assert_accepted(statistic, dof, "strobed, against its instants");
    // …and so it is not the smooth ramp: the staircase stands far out of the noise.
    let exact = edge_reference(&plan);
    let variance_of_ramp: Vec<f64> = exact
        .iter()
        .map(|p| (p * (1.0 - p) / f64::from(SPP)).max(1e-9))
        .collect();
    let off_ramp: f64 = (0..32)
        .map(|x| {
            (f64::from(image.get(x, 0).x) - exact[x as usize]).powi(2)
                / variance_of_ramp[x as usize]
        })
        .sum();
    let p = ChiSquared::new(32.0).expect("dof").sf(off_ramp);
    assert!(
        p < ALPHA,
        "the strobed image passes for the smooth ramp: p = {p:.2e}"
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
