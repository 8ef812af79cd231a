//! Chapter 07: the metal balls for any blur radius g.

use std::path::Path;

use anyhow::Context;
use ch07_fuzzy::Fuzzy;
use ch07_fuzzy::experiment::METALS_SCENE;
use ch07_fuzzy::material::FuzzyMaterial;
use ch07_fuzzy::material_description::FuzzyMirrorDescription;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::{Described, Scene, SceneFormat};
use glam::UVec2;

use crate::ch06::{CHECKER_DARK, CHECKER_LIGHT};
use crate::figure::{Control, Figure, Values};
use crate::scene_text::{inline_meshes, overrides};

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
    let file = Path::new("metals.toml");
    let mut description = Fuzzy::parse_description(file, &inline_meshes(METALS_SCENE, &meshes)?)?;
    let g = values.number(0);
    for mirror in MIRRORS {
        let blurred = description
            .materials
            .get(mirror)
            .and_then(|material| blurred_mirror(material, g))
            .with_context(|| format!("the metals scene has no mirror {mirror}"))?;
        description.materials.insert(mirror.to_owned(), blurred);
    }
    let scene = Scene::build(description, file)?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}

/// The mirror `material` blurred by the disc of radius `g`, as its table with `fuzz = g` reads:
/// chapter 03's perfect mirror at 0. `None` when it is not a mirror.
fn blurred_mirror(material: &Described<FuzzyMaterial>, g: f32) -> Option<Described<FuzzyMaterial>> {
    let mirror = material.get::<FuzzyMirrorDescription>()?;
    Some(Described::new(FuzzyMirrorDescription {
        fuzz: g,
        ..*mirror
    }))
}
