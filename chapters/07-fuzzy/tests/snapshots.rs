//! Small renders of the shipped scenes at fixed seeds as quantised text (the mean colour of each
//! 4 × 4 block of a 16 × 8 image to three decimals), and the first perturbed directions of the
//! blur disc to four decimals. A change of the perturbation, the side test, the fuzzy materials,
//! splitting or the scene format shows here; float noise between machines does not.

use ch07_fuzzy::Fuzzy;
use drt_common::scene::SceneFormat;
use std::fmt::Write;
use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch07_fuzzy::experiment::Strategy;
use ch07_fuzzy::furnace::Model;
use ch07_fuzzy::gallery::{FROSTED_SCENE, FROSTED_SCENE_PATH, furnace_scene};
use ch07_fuzzy::perturbation::perturb;

use drt_common::cli::Progress;
use drt_common::rng::{UnitInterval, stream_rng};
use glam::{UVec2, Vec3};

fn overrides() -> RenderOverrides {
    RenderOverrides {
        spp: Some(16),
        seed: Some(4),
        resolution: Some(UVec2::new(16, 8)),
        threads: Some(2),
    }
}

#[test]
fn the_shipped_scenes_and_the_furnace_balls() {
    let mut text = String::new();
    for strategy in Strategy::ALL {
        let image = strategy
            .scene()
            .expect("the metals")
            .render(&overrides(), &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "metals, {}:", strategy.name());
        text.push_str(&image.block_means());
    }
    let frosted = Fuzzy::parse(Path::new(FROSTED_SCENE_PATH), FROSTED_SCENE).expect("the glass");
    let image = frosted
        .render(&overrides(), &Progress::hidden())
        .expect("renders");
    let _ = writeln!(text, "frosted:");
    text.push_str(&image.block_means());
    for model in Model::ALL {
        let scene = furnace_scene(model).expect("the furnace");
        let image = scene
            .render(&overrides(), &Progress::hidden())
            .expect("renders");
        let _ = writeln!(text, "furnace, {}:", model.name());
        text.push_str(&image.block_means());
    }
    insta::assert_snapshot!(text);
}

#[test]
fn the_first_perturbed_directions() {
    let ideal = Vec3::new(0.3, 0.8, -0.5);
    let mut rng = stream_rng(11, &[0]);
    let mut text = String::new();
    for g in [0.1f32, 0.5, 2.0] {
        for _ in 0..4 {
            let d = perturb(ideal, g, rng.unit_pair());
            let _ = writeln!(text, "g = {g}: {:.4} {:.4} {:.4}", d.x, d.y, d.z);
        }
    }
    insta::assert_snapshot!(text);
}
