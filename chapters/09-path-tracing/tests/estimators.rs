//! The three estimators count the same paths, so they agree in expectation: the path-traced box
//! rendered by the lobe's rays alone and by light samples is, block by block, the box rendered by
//! MIS, by a t test on the blocks' differences at α = 10⁻⁴ over the two comparisons (Šidák).
//! Counting a light twice — a lobe's ray that finds the light after the light sample counted
//! it — or not at all would move every block by the direct light's share.

use ch03_antialiasing::scene_file::RenderOverrides;
use ch09_path_tracing::estimator::Estimator;
use ch09_path_tracing::strategy::Strategy;
use drt_common::cli::Progress;
use drt_common::glam::UVec2;
use drt_common::output::LinearImage;
use drt_common::stats::{block_means, mean_difference_t, sidak_alpha};
use statrs::distribution::{ContinuousCDF, StudentsT};

/// The box at 48 × 48 pixels and 16 samples per pixel, by `estimator`, with `seed`.
fn the_box(estimator: Estimator, seed: u64) -> LinearImage {
    let scene = Strategy {
        estimator,
        ..Strategy::shipped()
    }
    .scene()
    .expect("the box");
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(seed),
        resolution: Some(UVec2::splat(48)),
        threads: None,
    };
    scene
        .render(&overrides, &Progress::hidden())
        .expect("a render")
}

#[test]
fn the_lobe_alone_and_light_samples_alone_render_the_box_that_mis_renders() {
    let mis = block_means(&the_box(Estimator::Mis, 1), 4);
    let alpha = sidak_alpha(1e-4, 2);
    let bound = StudentsT::new(0.0, 1.0, (mis.len() - 1) as f64)
        .expect("degrees of freedom")
        .inverse_cdf(1.0 - alpha / 2.0);
    for (estimator, seed) in [(Estimator::Bsdf, 2), (Estimator::Nee, 3)] {
        let other = block_means(&the_box(estimator, seed), 4);
        let t = mean_difference_t(&other, &mis);
        assert!(
            t.abs() < bound,
            "{estimator} against mis over {} blocks: expected |t| below {bound:.2}, got {t:.2}",
            mis.len()
        );
    }
}
