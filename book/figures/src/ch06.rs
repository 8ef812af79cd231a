//! Chapter 06: the glass balls for any index of refraction, by any choice of ray.

use std::path::Path;

use anyhow::Context;
use ch06_refraction::Refraction;
use ch06_refraction::experiment::GLASS_SCENE;
use ch06_refraction::integrator::Tracing;
use ch06_refraction::material_description::DielectricDescription;
use ch06_refraction::scene_file::TracingDescription;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::{Scene, SceneDescription, SceneFormat};
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::{inline_meshes, overrides};

/// Its checkered floor.
pub(crate) const CHECKER_LIGHT: &str =
    include_str!("../../../chapters/06-refraction/scenes/meshes/checker-light.obj");
/// Its dark squares.
pub(crate) const CHECKER_DARK: &str =
    include_str!("../../../chapters/06-refraction/scenes/meshes/checker-dark.obj");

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
            Control::choice("rays", &Tracing::ALL.map(Tracing::name), 2),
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
    let file = Path::new("glass.toml");
    let mut description =
        Refraction::parse_description(file, &inline_meshes(GLASS_SCENE, &meshes)?)?;
    let eta = values.number(0);
    set_eta(&mut description, "glass", eta)?;
    // The bubble is air inside that glass.
    set_eta(&mut description, "air_in_glass", 1.0 / eta)?;
    let tracing = description
        .table::<TracingDescription>()
        .context("the glass scene has a [tracing] table")?;
    description.tables.set(TracingDescription {
        rays: Tracing::ALL[values.option(1)],
        ..*tracing
    });
    let scene = Scene::build(description, file)?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}

/// Gives the glass `name` of `description` the index of refraction `eta`.
fn set_eta(
    description: &mut SceneDescription<Refraction>,
    name: &str,
    eta: f32,
) -> anyhow::Result<()> {
    let glass = description
        .materials
        .get_mut(name)
        .and_then(|m| m.get_mut::<DielectricDescription>())
        .with_context(|| format!("the glass scene has no glass {name}"))?;
    glass.eta = eta;
    Ok(())
}
