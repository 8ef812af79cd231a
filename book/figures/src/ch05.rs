//! Chapter 05: the moving spheres, a time per ray against strobed images, for any shutter.

use std::path::Path;

use ch05_motion_blur::MotionBlur;
use ch05_motion_blur::gallery::{MOVING_SCENE, expose, open_shutter};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::{Scene, SceneFormat};
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::{inline_meshes, overrides};

/// The samples per pixel, which the strobed images divide.
const SPP: u32 = 16;

/// The menu of how a pixel's samples get their times: `None` is a time per ray.
const TIMES: [(&str, Option<u32>); 3] = [
    ("a time per ray", None),
    ("4 strobed images", Some(4)),
    ("16 strobed images", Some(16)),
];

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch05-shutter",
        caption: "The shipped moving spheres. The shutter stays open for a fraction of the \
                  motion's time; a time per ray smears each shape along its path, strobed \
                  images break the smear into copies.",
        controls: vec![
            Control::range("shutter open for", 0.0, 1.0, 0.05, 1.0),
            Control::choice("times", &TIMES.map(|(name, _)| name), 0),
        ],
        size: UVec2::new(240, 160),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let meshes = [(
        "meshes/octahedron.obj",
        include_str!("../../../chapters/05-motion-blur/scenes/meshes/octahedron.obj"),
    )];
    let file = Path::new("moving-spheres.toml");
    let mut description =
        MotionBlur::parse_description(file, &inline_meshes(MOVING_SCENE, &meshes)?)?;
    // The same speeds through a shorter shutter, as chapter 05's shutter sweep has them.
    expose(&mut description, values.number(0));
    description
        .tables
        .set(open_shutter(TIMES[values.option(1)].1, None));
    let scene = Scene::build(description, file)?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}
