//! The chapter's figures, with fixed names:
//!
//! - `edge-patterns.png`: a 16 × 16 crop of the edge scene at 4 samples per pixel, magnified
//!   8×, left to right: the exact coverage, then the centre, uniform, stratified and Halton
//!   patterns (box filter).
//!
//! Every figure of panels names each panel above it (see [`side_by_side`]).
//! - `zone-plate-filters.png`: the zone plate at 96 × 96 pixels, magnified 2×, left to right: one
//!   ray through each pixel centre, then 16 stratified samples per pixel under the box, tent,
//!   Gaussian, Mitchell and Lanczos filters — aliasing against blur.
//! - `filter-profiles.svg`: each filter's profile `f(x, 0)`.

use std::path::{Path, PathBuf};

use drt_common::cli::Progress;
use drt_common::output::{GLYPH_SIZE, LinearImage, ScatterPlot, text_width};
use drt_common::render::Filter;
use glam::{UVec2, Vec2, Vec3};

use crate::experiment::edge_reference;
use crate::filter::{AnyFilter, BoxFilter, FilterName};
use crate::pattern::PatternName;
use crate::scene::SceneName;

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 3] = [
    "edge-patterns.png",
    "zone-plate-filters.png",
    "filter-profiles.svg",
];

/// The seed of every figure's render.
const SEED: u64 = 3;

/// The grey between panels.
const GAP_GREY: f32 = 0.25;

/// The grey of the panels' labels, light on the gaps' dark.
const LABEL_GREY: f32 = 0.85;

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a figure cannot be rendered or written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    edge_patterns()?.write(&paths[0])?;
    progress.step();
    zone_plate_filters()?.write(&paths[1])?;
    progress.step();
    filter_profiles().write_svg(&paths[2])?;
    progress.step();
    Ok(paths)
}

/// The `size × size` crop of `image` at `min`, each pixel repeated `scale × scale` times.
#[must_use]
pub fn magnified_crop(image: &LinearImage, min: UVec2, size: u32, scale: u32) -> LinearImage {
    let mut out = LinearImage::new(size * scale, size * scale);
    for y in 0..size * scale {
        for x in 0..size * scale {
            out.set(x, y, image.get(min.x + x / scale, min.y + y / scale));
        }
    }
    out
}

/// The panels side by side, of equal height, separated and framed by grey gaps, each named by
/// its label above it: the figure says what each panel is without its caption. The labels are
/// drawn at twice the font's size where every one fits its panel so, else at its size.
///
/// # Panics
/// When there are not as many labels as panels (a bug in the figure).
#[must_use]
pub fn side_by_side<S: AsRef<str>>(panels: &[LinearImage], labels: &[S], gap: u32) -> LinearImage {
    assert_eq!(panels.len(), labels.len(), "one label per panel");
    let fits = |scale| {
        panels
            .iter()
            .zip(labels)
            .all(|(panel, label)| text_width(label.as_ref(), scale) <= panel.width())
    };
    let scale = if fits(2) { 2 } else { 1 };
    let strip = GLYPH_SIZE * scale + gap;
    let height = panels.iter().map(LinearImage::height).max().unwrap_or(0) + 2 * gap + strip;
    let width = panels.iter().map(|p| p.width() + gap).sum::<u32>() + gap;
    let mut out = LinearImage::new(width, height);
    for y in 0..height {
        for x in 0..width {
            out.set(x, y, Vec3::splat(GAP_GREY));
        }
    }
    let mut left = gap;
    for (panel, label) in panels.iter().zip(labels) {
        let label = label.as_ref();
        let indent = panel.width().saturating_sub(text_width(label, scale)) / 2;
        out.draw_text(left + indent, gap, label, scale, Vec3::splat(LABEL_GREY));
        for y in 0..panel.height() {
            for x in 0..panel.width() {
                out.set(left + x, strip + gap + y, panel.get(x, y));
            }
        }
        left += panel.width() + gap;
    }
    out
}

fn edge_patterns() -> anyhow::Result<LinearImage> {
    const SIZE: u32 = 64;
    const CROP: u32 = 16;
    const SCALE: u32 = 8;
    let resolution = UVec2::splat(SIZE);
    let min = UVec2::splat((SIZE - CROP) / 2);
    let mut exact = LinearImage::new(SIZE, SIZE);
    for (i, c) in edge_reference(resolution).into_iter().enumerate() {
        exact.set(i as u32 % SIZE, i as u32 / SIZE, Vec3::splat(c as f32));
    }
    let mut panels = vec![magnified_crop(&exact, min, CROP, SCALE)];
    let mut labels = vec!["exact".to_owned()];
    for pattern in PatternName::ALL {
        labels.push(pattern.to_string());
        let pattern = pattern.build(4, SEED)?;
        let filter = AnyFilter::Box(BoxFilter::default());
        let image = SceneName::render(
            SceneName::Edge,
            resolution,
            &pattern,
            filter,
            SEED,
            &Progress::hidden(),
        )?;
        panels.push(magnified_crop(&image, min, CROP, SCALE));
    }
    Ok(side_by_side(&panels, &labels, 8))
}

fn zone_plate_filters() -> anyhow::Result<LinearImage> {
    const SIZE: u32 = 96;
    let resolution = UVec2::splat(SIZE);
    let whole = |image: &LinearImage| magnified_crop(image, UVec2::ZERO, SIZE, 2);
    let centre = PatternName::Center.build(1, SEED)?;
    let aliased = SceneName::render(
        SceneName::ZonePlate,
        resolution,
        &centre,
        AnyFilter::Box(BoxFilter::default()),
        SEED,
        &Progress::hidden(),
    )?;
    let mut panels = vec![whole(&aliased)];
    let mut labels = vec!["center, 1 spp".to_owned()];
    let stratified = PatternName::Stratified.build(16, SEED)?;
    for filter in FilterName::ALL {
        labels.push(format!("{filter}, 16 spp"));
        let image = SceneName::render(
            SceneName::ZonePlate,
            resolution,
            &stratified,
            filter.build(),
            SEED,
            &Progress::hidden(),
        )?;
        panels.push(whole(&image));
    }
    Ok(side_by_side(&panels, &labels, 8))
}

fn filter_profiles() -> ScatterPlot {
    const STEPS: u32 = 600;
    let mut plot = ScatterPlot::new(-3.2..3.2, -0.2..1.1).panel_size(260);
    for name in FilterName::ALL {
        let filter = name.build();
        let points = (0..=STEPS)
            .map(|i| {
                let x = -3.2 + 6.4 * f64::from(i) / f64::from(STEPS);
                (x, f64::from(filter.evaluate(Vec2::new(x as f32, 0.0))))
            })
            .collect();
        plot = plot.panel(&format!("{} f(x, 0)", name.name()), points);
    }
    plot
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel(width: u32, height: u32, value: f32) -> LinearImage {
        let mut image = LinearImage::new(width, height);
        for y in 0..height {
            for x in 0..width {
                image.set(x, y, Vec3::splat(value));
            }
        }
        image
    }

    #[test]
    fn each_label_is_drawn_above_its_panel_and_the_panels_are_kept_whole() {
        let gap = 4;
        let panels = [panel(64, 20, 1.0), panel(64, 20, 0.5)];
        let figure = side_by_side(&panels, &["one", "two"], gap);
        // "one" and "two" fit 64 pixels at twice the font's size: a strip of 16 + gap.
        let strip = 2 * GLYPH_SIZE + gap;
        assert_eq!(
            figure.height(),
            strip + 20 + 2 * gap,
            "figure height: label strip, panel and two gaps"
        );
        assert_eq!(
            figure.width(),
            64 * 2 + 3 * gap,
            "figure width: two panels and three gaps"
        );
        for (k, value) in [1.0, 0.5].into_iter().enumerate() {
            let left = gap + k as u32 * (64 + gap);
            for y in 0..20 {
                for x in 0..64 {
                    assert_eq!(
                        figure.get(left + x, strip + gap + y),
                        Vec3::splat(value),
                        "pixel ({x}, {y}) of panel {k}"
                    );
                }
            }
            let label_pixels = (gap..strip)
                .flat_map(|y| (left..left + 64).map(move |x| (x, y)))
                .filter(|&(x, y)| figure.get(x, y) == Vec3::splat(LABEL_GREY))
                .count();
            assert!(
                label_pixels > 0,
                "panel {k}: expected label pixels of grey {LABEL_GREY} above it, got none"
            );
        }
    }

    #[test]
    fn labels_too_wide_for_twice_the_size_are_drawn_at_the_font_size() {
        let figure = side_by_side(&[panel(64, 8, 1.0)], &["a longer name"], 2);
        assert_eq!(
            figure.height(),
            GLYPH_SIZE + 2 + 8 + 2 * 2,
            "figure height with the label at the font size"
        );
    }
}
