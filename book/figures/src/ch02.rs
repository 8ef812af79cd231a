//! Chapter 02: where a sampler puts n points, by the chapter's own samplers.

use ch02_sampling::ShapeName;
use ch02_sampling::demo::{DemoPoint, DemoShapes};
use drt_common::output::LinearImage;
use drt_common::rng::{UnitInterval, stream_rng};
use glam::{UVec2, Vec2};

use crate::figure::{Control, Figure, Values};
use crate::scatter::scatter;

/// The point counts of the menu.
const COUNTS: [u32; 5] = [100, 300, 1000, 3000, 10_000];

/// The seed of the points.
const SEED: u64 = 2;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch02-samplers",
        caption: "n points of each of the chapter's samplers (directions seen from above, \
                  looking down the z axis). The naive disc crowds its centre; the uniform and \
                  the concentric ones do not.",
        controls: vec![
            Control::choice("sampler", &ShapeName::ALL, 2),
            Control::choice("n", &COUNTS, 2),
        ],
        size: UVec2::splat(320),
        levels: 1,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let shape = ShapeName::ALL[values.option(0)];
    let count = COUNTS[values.option(1)];
    let shapes = DemoShapes::new();
    // The square of the plane that the picture shows: the demo polygons, or the unit disc.
    let (min, extent) = if matches!(shape, ShapeName::Parallelogram | ShapeName::Triangle) {
        (Vec2::new(-0.25, -1.25), 3.5)
    } else {
        (Vec2::splat(-1.1), 2.2)
    };
    let mut rng = stream_rng(SEED, &[shape as u64]);
    let points = (0..count).map(|_| match shapes.sample(shape, rng.unit_pair()) {
        DemoPoint::Plane(p) => p,
        DemoPoint::Direction(w) => w.truncate(),
    });
    Ok(scatter(points, min, extent, size))
}
