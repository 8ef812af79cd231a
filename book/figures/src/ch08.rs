//! Chapter 08: the ball under a square light of any size, with any number of light samples.

use std::path::Path;

use ch08_area_lights::gallery::{penumbra_description, with_light_side};
use ch08_area_lights::light_description::AreaLightDescription;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::Scene;
use glam::UVec2;

use crate::figure::{Control, Figure, Values};
use crate::scene_text::overrides;

/// The light samples per shading point of the menu.
const LIGHT_SAMPLES: [u32; 3] = [1, 4, 16];

/// The samples per pixel.
const SPP: u32 = 4;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch08-penumbra",
        caption: "A ball under a square light of the same power at every size: a small light \
                  casts a sharp shadow, a large one a wide penumbra. More light samples per \
                  shading point make the penumbra smoother at the same pixel samples.",
        controls: vec![
            Control::range("light side", 0.1, 3.0, 0.05, 1.0),
            Control::choice("light samples", &LIGHT_SAMPLES, 0),
        ],
        size: UVec2::new(240, 180),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let mut description = penumbra_description()?;
    with_light_side(&mut description, values.number(0))?;
    for light in &mut description.lights {
        if let Some(area) = light.get_mut::<AreaLightDescription>() {
            area.samples = LIGHT_SAMPLES[values.option(1)];
        }
    }
    let scene = Scene::build(description, Path::new("penumbra.toml"))?;
    scene.render(&overrides(SPP, size), &Progress::hidden())
}
