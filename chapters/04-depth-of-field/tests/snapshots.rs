//! Small renders of the shipped focus scene at fixed seeds as quantised text: the mean colour of
//! each 4 × 4 block of a 16 × 12 image to three decimals, with the lens closed and open under
//! every lens strategy. A change of the lens, its sampling or the scene format shows here; float
//! noise between machines does not.

use ch04_depth_of_field::DepthOfField;
use ch04_depth_of_field::scene_file::{LensDescription, SamplerDescription};
use drt_common::scene::SceneFormat;
use std::fmt::Write;
use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::gallery::FOCUS_SCENE;

use drt_common::cli::Progress;
use drt_common::sampler::Dimensions;
use glam::UVec2;

#[test]
fn the_focus_scene_closed_and_open_under_every_lens_strategy() {
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(4),
        resolution: Some(UVec2::new(16, 12)),
        threads: Some(2),
    };
    let mut text = String::new();
    let mut scene = DepthOfField::parse(Path::new("focus.toml"), FOCUS_SCENE).expect("the scene");
    // The tables a render reads, changed on the loaded scene: its world does not depend on them.
    let tables = &mut scene.description.tables;
    let open = tables.get::<LensDescription>().expect("a lens").clone();
    tables.set(LensDescription {
        aperture: 0.0,
        ..open.clone()
    });
    let image = scene
        .render(&overrides, &Progress::hidden())
        .expect("renders");
    let _ = writeln!(text, "closed:");
    text.push_str(&image.block_means());
    scene.description.tables.set(open);
    for dimensions in Dimensions::ALL {
        scene
            .description
            .tables
            .set(SamplerDescription { dimensions });
        let image = scene
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "{dimensions}:");
        text.push_str(&image.block_means());
    }
    insta::assert_snapshot!(text);
}
