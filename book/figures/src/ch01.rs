//! Chapter 01: a generator's numbers as points, in pairs or as triples edge-on to RANDU's planes.

use ch01_random::evenness::edge_on_view;
use ch01_random::generators::RngName;
use drt_common::output::LinearImage;
use drt_common::rng::UnitInterval;
use glam::{UVec2, Vec2};

use crate::figure::{Control, Figure, Values};
use crate::scatter::scatter;

/// The point counts of the menu.
const COUNTS: [usize; 4] = [300, 1000, 3000, 10_000];

/// How the numbers become points.
const VIEWS: [&str; 2] = ["pairs (x, y)", "triples edge-on to RANDU's planes"];

/// The seed of every generator (odd and below 2³¹ − 1, so valid for all).
const SEED: u64 = 12_345;

pub(crate) fn figure() -> Figure {
    Figure {
        id: "ch01-generators",
        caption: "Consecutive numbers of a generator as points. In pairs every generator looks \
                  even at these counts; seen edge-on to RANDU's planes, RANDU's triples fall on \
                  15 lines, and the others' fill the view.",
        controls: vec![
            Control::choice("generator", &RngName::ALL.map(RngName::as_str), 2),
            Control::choice("view", &VIEWS, 1),
            Control::choice("n", &COUNTS, 2),
        ],
        size: UVec2::splat(320),
        levels: 1,
        render,
    }
}

fn render(values: &Values, size: UVec2) -> anyhow::Result<LinearImage> {
    let mut rng = RngName::ALL[values.option(0)].build(SEED)?;
    let count = COUNTS[values.option(2)];
    let points: Vec<Vec2> = if values.option(1) == 0 {
        (0..count)
            .map(|_| Vec2::new(rng.unit_f64() as f32, rng.unit_f64() as f32))
            .collect()
    } else {
        (0..count)
            .map(|_| {
                let triple = [rng.unit_f64(), rng.unit_f64(), rng.unit_f64()];
                let (across, along) = edge_on_view(triple);
                Vec2::new(across as f32, along as f32)
            })
            .collect()
    };
    let (min, extent) = if values.option(1) == 0 {
        (Vec2::ZERO, 1.0)
    } else {
        (Vec2::new(-0.75, -0.05), 1.5)
    };
    Ok(scatter(points, min, extent, size))
}
