//! Chapter 04: the row of spheres through a thin lens of any aperture, focused at any depth.

use std::path::Path;

use anyhow::Context;
use ch03_antialiasing::scene_file::CameraDescription;
use ch04_depth_of_field::DepthOfField;
use ch04_depth_of_field::gallery::FOCUS_SCENE;
use ch04_depth_of_field::scene_file::LensDescription;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::describe::Coordinates;
use drt_common::scene::{Scene, SceneFormat};
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::overrides;

/// The samples per pixel: enough that the blur reads as blur, few enough for a frame.
const SPP: u32 = 16;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch04-lens",
        caption: "The shipped focus scene through the thin lens. A wider aperture blurs \
                  whatever lies off the focal plane more; the focus moves the plane along the \
                  view.",
        controls: vec![
            Control::range("aperture radius", 0.0, 0.4, 0.01, 0.12),
            Control::range("focus distance", 3.0, 14.0, 0.1, 7.0),
        ],
        size: UVec2::new(240, 160),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let file = Path::new("focus.toml");
    let mut description = DepthOfField::parse_description(file, FOCUS_SCENE)?;
    let lens = description
        .table::<LensDescription>()
        .context("the focus scene has a lens")?;
    description.tables.set(LensDescription {
        aperture: values.number(0),
        ..lens.clone()
    });
    // The focal plane lies at the focal vector's length, along its direction.
    let camera = description.required::<CameraDescription>();
    let view = camera.focal.vec3().normalize();
    let focal = Coordinates::new(view * values.number(1)).map_err(anyhow::Error::msg)?;
    description.tables.set(CameraDescription {
        focal,
        ..camera.clone()
    });
    let scene = Scene::build(description, file)?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}
