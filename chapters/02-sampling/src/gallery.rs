//! The chapter's figures, SVG scatter plots with fixed names:
//!
//! - `polygons.svg`: the parallelogram `p(ξ1, ξ2)` and the folded triangle, 2000 samples each.
//! - `discs.svg`: the naive, uniform and concentric discs side by side, 2000 samples each.
//! - `disc-grids.svg`: where the grid lines of the unit square go under each disc map; the
//!   naive map's rings are evenly spaced, so the inner cells are small and crowded.
//! - `disc-enclosed-fraction.svg`: the lecture's point as a curve: for each of 2000 samples,
//!   the fraction of the disc's area within its radius (x) against the fraction of samples
//!   within it (y). A uniform sampler lies on the diagonal; the naive one on `y = √x`, with half
//!   the samples in a quarter of the area.
//! - `directions.svg`: the uniform sphere seen from the side, the uniform and the
//!   cosine-weighted hemisphere seen from above (Malley's method: a uniform disc, lifted).

use std::path::{Path, PathBuf};

use drt_common::cli::Progress;
use drt_common::output::ScatterPlot;
use drt_common::rng::{UnitInterval, stream_rng};
use glam::Vec2;

use crate::demo::DemoShapes;
use crate::shapes::{
    ONE_MINUS_EPSILON, sample_cosine_hemisphere, sample_disk_naive, sample_uniform_disk_concentric,
    sample_uniform_disk_polar, sample_uniform_hemisphere, sample_uniform_sphere,
};

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 5] = [
    "polygons.svg",
    "discs.svg",
    "disc-grids.svg",
    "disc-enclosed-fraction.svg",
    "directions.svg",
];

/// Samples per panel.
const SAMPLES: usize = 2000;

/// The seed of the figures' streams, `stream_rng(SEED, [figure, panel])`.
const SEED: u64 = 2;

/// A map from the unit square to the unit disc.
type DiscMap = fn(Vec2) -> Vec2;

/// The three disc maps, named as the panels show them.
const DISC_MAPS: [(&str, DiscMap); 3] = [
    ("naive: r = ξ2", sample_disk_naive),
    ("uniform: r = √ξ2", sample_uniform_disk_polar),
    ("concentric (Shirley–Chiu)", sample_uniform_disk_concentric),
];

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a figure cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let plots = [
        polygons(),
        discs(),
        disc_grids(),
        disc_enclosed_fraction(),
        directions(),
    ];
    let mut written = Vec::with_capacity(FIGURES.len());
    for (name, plot) in FIGURES.iter().zip(plots) {
        let path = dir.join(name);
        plot.write_svg(&path)?;
        written.push(path);
        progress.step();
    }
    Ok(written)
}

/// `SAMPLES` points of `sample` from the stream of (figure, panel).
fn points(figure: u64, panel: u64, sample: impl Fn(Vec2) -> (f32, f32)) -> Vec<(f64, f64)> {
    let mut rng = stream_rng(SEED, &[figure, panel]);
    (0..SAMPLES)
        .map(|_| {
            let (x, y) = sample(rng.unit_pair());
            (f64::from(x), f64::from(y))
        })
        .collect()
}

fn polygons() -> ScatterPlot {
    let shapes = DemoShapes::new();
    let xy = |p: Vec2| (p.x, p.y);
    ScatterPlot::new(-0.25..3.25, -1.25..2.25)
        .panel(
            "parallelogram: p(ξ1, ξ2)",
            points(0, 0, |u| xy(shapes.parallelogram.sample(u))),
        )
        .panel(
            "triangle: folded when ξ1 + ξ2 > 1",
            points(0, 1, |u| xy(shapes.triangle.sample(u))),
        )
}

fn discs() -> ScatterPlot {
    let mut plot = ScatterPlot::new(-1.1..1.1, -1.1..1.1);
    for (panel, (title, map)) in DISC_MAPS.into_iter().enumerate() {
        plot = plot.panel(
            title,
            points(1, panel as u64, |u| {
                let p = map(u);
                (p.x, p.y)
            }),
        );
    }
    plot
}

fn disc_grids() -> ScatterPlot {
    const LINES: u32 = 8;
    const STEPS: u32 = 100;
    let mut plot = ScatterPlot::new(-1.1..1.1, -1.1..1.1);
    for (title, map) in DISC_MAPS {
        let mut pts = Vec::new();
        for line in 0..=LINES {
            let a = (line as f32 / LINES as f32).min(ONE_MINUS_EPSILON);
            for step in 0..=STEPS {
                let b = (step as f32 / STEPS as f32).min(ONE_MINUS_EPSILON);
                for u in [Vec2::new(a, b), Vec2::new(b, a)] {
                    let p = map(u);
                    pts.push((f64::from(p.x), f64::from(p.y)));
                }
            }
        }
        plot = plot.panel(&format!("grid lines, {title}"), pts);
    }
    plot
}

fn disc_enclosed_fraction() -> ScatterPlot {
    let mut plot = ScatterPlot::new(0.0..1.0, 0.0..1.0);
    for (panel, (title, map)) in DISC_MAPS.into_iter().enumerate() {
        let mut area_fractions: Vec<f64> = points(3, panel as u64, |u| (map(u).length(), 0.0))
            .into_iter()
            .map(|(r, _)| r * r)
            .collect();
        area_fractions.sort_by(f64::total_cmp);
        let curve = area_fractions
            .iter()
            .enumerate()
            .map(|(i, &a)| (a, (i + 1) as f64 / SAMPLES as f64))
            .collect();
        plot = plot.panel(&format!("samples within r², {title}"), curve);
    }
    plot
}

fn directions() -> ScatterPlot {
    ScatterPlot::new(-1.1..1.1, -1.1..1.1)
        .panel(
            "sphere, side view (x, z)",
            points(4, 0, |u| {
                let w = sample_uniform_sphere(u);
                (w.x, w.z)
            }),
        )
        .panel(
            "hemisphere, top view (x, y)",
            points(4, 1, |u| {
                let w = sample_uniform_hemisphere(u);
                (w.x, w.y)
            }),
        )
        .panel(
            "cosine hemisphere, top view (x, y)",
            points(4, 2, |u| {
                let w = sample_cosine_hemisphere(u);
                (w.x, w.y)
            }),
        )
}
