//! Small renders of the shipped moving scene at fixed seeds as quantised text: the mean colour of
//! each 4 × 4 block of a 16 × 12 image to three decimals, with a time per ray under every time
//! strategy and strobed with 4 images, at the lecture's random instants and at the midpoints; and
//! the moving edge's pixels, one row of 32, the same ways. A change of the shutter, the strobed
//! instants, the moving intersection, the index or the scene format shows here; float noise
//! between machines does not.

use ch04_depth_of_field::scene_file::SamplerDescription;
use ch05_motion_blur::scene_file::ShutterDescription;
use std::fmt::Write;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch05_motion_blur::experiment::{Plan, edge_scene};
use ch05_motion_blur::gallery::{moving_scene_with, open_shutter};
use ch05_motion_blur::strobe::StrobeInstants;
use drt_common::cli::Progress;
use drt_common::sampler::Dimensions;
use glam::UVec2;

fn overrides(spp: u32) -> RenderOverrides {
    RenderOverrides {
        spp: Some(spp),
        seed: Some(4),
        resolution: Some(UVec2::new(16, 12)),
        threads: Some(2),
    }
}

#[test]
fn the_moving_scene_per_ray_under_every_time_strategy_and_strobed() {
    let mut text = String::new();
    let mut scene = moving_scene_with(open_shutter(None, None)).expect("the scene");
    for dimensions in Dimensions::ALL {
        scene
            .description
            .tables
            .set(SamplerDescription { dimensions });
        let image = scene
            .render(&overrides(16), &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "per ray, {dimensions}:");
        text.push_str(&image.block_means());
    }
    let strobed = moving_scene_with(open_shutter(Some(4), None)).expect("the scene");
    let image = strobed
        .render(&overrides(16), &Progress::hidden())
        .expect("renders");
    let _ = writeln!(text, "strobed, 4 images:");
    text.push_str(&image.block_means());
    let midpoints = open_shutter(Some(4), Some(StrobeInstants::Midpoint));
    let strobed = moving_scene_with(midpoints).expect("the scene");
    let image = strobed
        .render(&overrides(16), &Progress::hidden())
        .expect("renders");
    let _ = writeln!(text, "strobed, 4 images at the midpoints:");
    text.push_str(&image.block_means());
    insta::assert_snapshot!(text);
}

#[test]
fn the_moving_edge_per_ray_and_strobed() {
    let plan = Plan {
        size: UVec2::new(32, 1),
        edge: (8.0, 24.0),
        ..Plan::default()
    };
    let mut text = String::new();
    let ways = [
        (None, StrobeInstants::Random),
        (Some(4), StrobeInstants::Random),
        (Some(4), StrobeInstants::Midpoint),
    ];
    for (images, instants) in ways {
        let mut scene = edge_scene(&plan, images).expect("the edge scene");
        if images.is_some() {
            let tables = &mut scene.description.tables;
            let shutter = tables.get::<ShutterDescription>().cloned();
            tables.set(ShutterDescription {
                instants: Some(instants),
                ..shutter.expect("the edge scene has a [shutter]")
            });
        }
        let overrides = RenderOverrides {
            spp: Some(64),
            seed: Some(4),
            resolution: None,
            threads: Some(2),
        };
        let image = scene
            .render(&overrides, &Progress::hidden())
            .expect("renders");
        let row: Vec<String> = (0..32)
            .map(|x| format!("{:.3}", image.get(x, 0).x))
            .collect();
        let way = match (images, instants) {
            (Some(_), StrobeInstants::Midpoint) => format!("{images:?} at the midpoints"),
            _ => format!("{images:?}"),
        };
        let _ = writeln!(text, "{way}: {}", row.join(" "));
    }
    insta::assert_snapshot!(text);
}
