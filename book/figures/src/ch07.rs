//! Chapter 07: the metal balls for any blur radius g.

use std::path::Path;

use ch07_fuzzy::Fuzzy;
use ch07_fuzzy::experiment::METALS_SCENE;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::SceneFormat;
use glam::UVec2;

use crate::ch06::{CHECKER_DARK, CHECKER_LIGHT};
use crate::figure::{Control, Figure, Values};
use crate::scene_text::{SceneText, number, overrides};

/// The mirrors of the scene, all given the same g.
const MIRRORS: [&str; 4] = ["polished", "satin", "brushed", "rough"];

/// The samples per pixel.
const SPP: u32 = 16;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch07-fuzz",
        caption: "The shipped metal balls, every one with the blur disc of radius g. At 0 they \
                  are perfect mirrors; the larger g, the wider the cone of reflected rays and the \
                  blurrier the reflection.",
        controls: vec![Control::range("blur radius g", 0.0, 0.6, 0.01, 0.2)],
        size: UVec2::new(240, 120),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let meshes = [
        (
            "../../06-refraction/scenes/meshes/checker-light.obj",
            CHECKER_LIGHT,
        ),
        (
            "../../06-refraction/scenes/meshes/checker-dark.obj",
            CHECKER_DARK,
        ),
    ];
    let mut scene = SceneText::new(METALS_SCENE, &meshes)?;
    let g = values.number(0);
    for mirror in MIRRORS {
        let key = ["materials", mirror, "fuzz"];
        if g > 0.0 {
            scene.set(&key, number(g))?;
        } else {
            scene.remove(&key);
        }
    }
    let scene = Fuzzy::parse(Path::new("metals.toml"), &scene.text())?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}
