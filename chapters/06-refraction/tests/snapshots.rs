//! Small renders of the shipped glass scene at fixed seeds as quantised text: the mean colour of
//! each 4 × 4 block of a 16 × 12 image to three decimals, traced with each answer to "which ray
//! to trace?". A change of refraction, Fresnel, the choice of ray, roulette or the scene format
//! shows here; float noise between machines does not.

use std::fmt::Write;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch06_refraction::experiment::scene_with;
use ch06_refraction::integrator::Tracing;
use drt_common::cli::Progress;
use glam::UVec2;

#[test]
fn the_glass_scene_under_every_choice_of_ray() {
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(4),
        resolution: Some(UVec2::new(16, 12)),
        threads: Some(2),
    };
    let mut text = String::new();
    // The labels the snapshot has always had.
    for (rays, label) in Tracing::ALL.into_iter().zip(["Both", "Half", "Fresnel"]) {
        let scene = scene_with(rays).expect("the scene");
        let image = scene
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "{label}:");
        text.push_str(&image.block_means());
    }
    insta::assert_snapshot!(text);
}
