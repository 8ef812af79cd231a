//! Small renders at fixed seeds as quantised text (the mean colour of each 4 × 4 block of a
//! 16 × 16 image to three decimals): the Cornell box under each strategy of the experiment, and
//! the small and the large light over a ball. A change of the light sample, the geometry term,
//! the cone, emission or the scene format shows here; float noise between machines does not.

use std::fmt::Write;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::experiment::Strategy;
use ch08_area_lights::gallery::penumbra_scene;
use drt_common::cli::Progress;
use glam::UVec2;

#[test]
fn the_cornell_box_and_the_penumbrae() {
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(4),
        resolution: Some(UVec2::splat(16)),
        threads: Some(2),
    };
    let mut text = String::new();
    for strategy in Strategy::all() {
        let scene = strategy.scene().expect("the box");
        let image = scene
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "cornell box, {}:", strategy.name());
        text.push_str(&image.block_means());
    }
    for side in [0.2, 2.0] {
        let scene = penumbra_scene(side).expect("the ball");
        let image = scene
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "penumbra, light of side {side}:");
        text.push_str(&image.block_means());
    }
    insta::assert_snapshot!(text);
}
