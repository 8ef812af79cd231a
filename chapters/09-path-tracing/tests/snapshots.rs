//! Small renders at fixed seeds as quantised text (the mean colour of each 4 × 4 block of a
//! 16 × 16 image to three decimals): the path-traced box under each strategy of the experiment,
//! Veach's scene by each estimator, and the capstone path traced. A change of the estimators, the
//! weights, the lobes or roulette shows here; float noise between machines does not.

use std::fmt::Write;
use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch09_path_tracing::PathTracing;
use ch09_path_tracing::estimator::Estimator;
use ch09_path_tracing::gallery::estimated_by;
use ch09_path_tracing::scenes::{
    CAPSTONE_SCENE, CAPSTONE_SCENE_PATH, VEACH_SCENE, VEACH_SCENE_PATH,
};
use ch09_path_tracing::strategy::Strategy;
use drt_common::cli::Progress;
use drt_common::scene::SceneFormat;
use glam::UVec2;

#[test]
fn the_box_veachs_scene_and_the_capstone() {
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(4),
        resolution: Some(UVec2::splat(16)),
        threads: Some(2),
    };
    let mut text = String::new();
    for strategy in Strategy::all() {
        let image = strategy
            .scene()
            .expect("the box")
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "cornell box, {}:", strategy.name());
        text.push_str(&image.block_means());
    }
    let file = Path::new(VEACH_SCENE_PATH);
    let veach = PathTracing::parse(file, VEACH_SCENE).expect("Veach's scene");
    for estimator in Estimator::ALL {
        let image = estimated_by(&veach, estimator, file)
            .expect("Veach's scene")
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "veach, {estimator}:");
        text.push_str(&image.block_means());
    }
    let capstone =
        PathTracing::parse(Path::new(CAPSTONE_SCENE_PATH), CAPSTONE_SCENE).expect("the capstone");
    let image = capstone
        .render(&overrides, &Progress::hidden())
        .expect("renders");
    let _ = writeln!(text, "capstone:");
    text.push_str(&image.block_means());
    insta::assert_snapshot!(text);
}
