//! Chapter 03: the zone plate through any pixel pattern and filter, at any samples per pixel.

use ch03_antialiasing::filter::FilterName;
use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene::SceneName;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

use crate::figure::{Control, Figure, Values};

/// The samples per pixel of the menu: squares, so that every pattern can take them.
const SPP: [u32; 4] = [1, 4, 16, 64];

/// The seed of the render (and of the Halton rotations).
const SEED: u64 = 3;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch03-zone-plate",
        caption: "The zone plate: its rings get finer towards the corners, past what the pixels \
                  can hold. One ray per pixel centre aliases; more samples under a wider filter \
                  trade the false rings for blur.",
        controls: vec![
            Control::choice("pattern", &PatternName::ALL, 2),
            Control::choice("filter", &FilterName::ALL, 3),
            Control::choice("samples per pixel", &SPP, 2),
        ],
        size: UVec2::splat(192),
        levels: 3,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let pattern = PatternName::ALL[values.option(0)].build(SPP[values.option(2)], SEED)?;
    let filter = FilterName::ALL[values.option(1)].build();
    SceneName::ZonePlate.render(size, &pattern, filter, SEED, &Progress::hidden())
}
