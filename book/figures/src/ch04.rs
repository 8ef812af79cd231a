//! Chapter 04: the row of spheres through a thin lens of any aperture, focused at any depth.

use std::path::Path;

use ch04_depth_of_field::gallery::FOCUS_SCENE;
use ch04_depth_of_field::scene_file::{parse_scene, render_scene};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::{SceneText, number, overrides, triple};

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
    let shipped = parse_scene(Path::new("focus.toml"), FOCUS_SCENE)?;
    let mut scene = SceneText::new(FOCUS_SCENE, &[])?;
    scene.set(&["lens", "aperture"], number(values.number(0)))?;
    // The focal plane lies at the focal vector's length, along its direction.
    let view = shipped.base.camera.focal.vec3().normalize();
    scene.set(&["camera", "focal"], triple(view * values.number(1)))?;
    let scene = parse_scene(Path::new("focus.toml"), &scene.text())?;
    render_scene(&scene, &overrides(SPP, size), &Progress::hidden())
}
