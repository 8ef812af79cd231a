//! Chapter 06: the glass balls for any index of refraction, by any choice of ray.

use std::path::Path;

use ch06_refraction::Refraction;
use ch06_refraction::experiment::GLASS_SCENE;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::SceneFormat;
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::{SceneText, number, overrides};

/// Its checkered floor.
pub(crate) const CHECKER_LIGHT: &str =
    include_str!("../../../chapters/06-refraction/scenes/meshes/checker-light.obj");
/// Its dark squares.
pub(crate) const CHECKER_DARK: &str =
    include_str!("../../../chapters/06-refraction/scenes/meshes/checker-dark.obj");

/// The rays a hit on glass sends on, as the scene file names them.
const RAYS: [&str; 3] = ["both", "half", "fresnel"];

/// The samples per pixel.
const SPP: u32 = 4;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch06-glass",
        caption: "The shipped glass balls. η = 1 is no glass at all; the higher it is, the more \
                  the balls bend the floor behind them and the wider the bubble's ring of total \
                  internal reflection. Both rays make a tree; one ray by ξ < ½ or by the Fresnel \
                  reflectance costs one ray per bounce, at more noise.",
        controls: vec![
            Control::range("η of the glass", 1.0, 2.5, 0.01, 1.5),
            Control::choice("rays", &RAYS, 2),
        ],
        size: UVec2::new(240, 160),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let meshes = [
        ("meshes/checker-light.obj", CHECKER_LIGHT),
        ("meshes/checker-dark.obj", CHECKER_DARK),
    ];
    let mut scene = SceneText::new(GLASS_SCENE, &meshes)?;
    let eta = values.number(0);
    scene.set(&["materials", "glass", "eta"], number(eta))?;
    // The bubble is air inside that glass.
    scene.set(&["materials", "air_in_glass", "eta"], number(1.0 / eta))?;
    scene.set(&["tracing", "rays"], RAYS[values.option(1)])?;
    let scene = Refraction::parse(Path::new("glass.toml"), &scene.text())?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}
