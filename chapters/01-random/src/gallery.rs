//! The chapter's figures, as SVG, with fixed file names:
//!
//! - `randu-planes.svg`: consecutive triples of RANDU and MT19937 seen edge-on to RANDU's
//!   planes — 15 lines against a cloud;
//! - `pairs.svg`: 1024 non-overlapping consecutive pairs of every generator;
//! - `minstd-lines.svg`: the pairs whose first number is below 1/1000, stretched sideways a
//!   thousand times: MINSTD's follow 17 lines `y = 16807·x − j`, MT19937's fill the strip;
//! - `discrepancy.svg`: the L2-star discrepancy of the first n pairs of every generator against
//!   n, log–log, with `√(5/(36n))`, the expectation for random points, as a guide.

use std::path::{Path, PathBuf};

use drt_common::cli::Progress;
use drt_common::output::{LogLogPlot, ScatterPlot};
use drt_common::rng::UnitInterval;

use crate::evenness::lattice::consecutive_triples;
use crate::evenness::{edge_on_view, l2_star_discrepancy, random_l2_star_discrepancy};
use crate::generators::{AnyRng, RngName};

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 4] = [
    "randu-planes.svg",
    "pairs.svg",
    "minstd-lines.svg",
    "discrepancy.svg",
];
/// The seed of every figure's generators (odd and below 2^31 − 1, so valid for all).
pub const FIGURE_SEED: u64 = 12_345;
/// Triples per panel of the planes figure.
const TRIPLES: usize = 3000;
/// Pairs per panel of the pairs figure.
const PAIRS: usize = 1024;
/// The first number's bound in the strip figure.
const STRIP: f64 = 1e-3;
/// The discrepancy figure's largest point count.
const MAX_POINTS: usize = 4096;

fn generator(name: RngName) -> anyhow::Result<AnyRng> {
    Ok(name.build(FIGURE_SEED)?)
}

/// Consecutive non-overlapping pairs of `rng`.
pub fn consecutive_pairs(rng: &mut AnyRng, count: usize) -> Vec<(f64, f64)> {
    (0..count)
        .map(|_| (rng.unit_f64(), rng.unit_f64()))
        .collect()
}

/// The first `count` pairs `(1000·x, y)` with `x < 1/1000`, from consecutive pairs of `rng`
/// (at most `budget` pairs are drawn).
pub fn strip_pairs(rng: &mut AnyRng, count: usize, budget: usize) -> Vec<(f64, f64)> {
    let mut points = Vec::with_capacity(count);
    for _ in 0..budget {
        let (x, y) = (rng.unit_f64(), rng.unit_f64());
        if x < STRIP {
            points.push((x / STRIP, y));
            if points.len() == count {
                break;
            }
        }
    }
    points
}

/// `(n, T)` for n = 16, 32, …, 4096: the L2-star discrepancy of the first n pairs of `rng`.
pub fn discrepancy_curve(rng: &mut AnyRng) -> Vec<(f64, f64)> {
    let points: Vec<[f64; 2]> = (0..MAX_POINTS)
        .map(|_| [rng.unit_f64(), rng.unit_f64()])
        .collect();
    std::iter::successors(Some(16usize), |&n| (n < MAX_POINTS).then_some(2 * n))
        .map(|n| (n as f64, l2_star_discrepancy(&points[..n])))
        .collect()
}

fn planes(path: &Path) -> anyhow::Result<()> {
    let mut plot = ScatterPlot::new(-0.6..1.0, 0.0..1.4).panel_size(420);
    for name in [RngName::Randu, RngName::Mt19937] {
        let triples = consecutive_triples(&mut generator(name)?, TRIPLES);
        let view = triples.into_iter().map(edge_on_view).collect();
        plot = plot.panel(&format!("{}: triples edge-on", name.as_str()), view);
    }
    Ok(plot.write_svg(path)?)
}

fn pairs(path: &Path) -> anyhow::Result<()> {
    let mut plot = ScatterPlot::new(0.0..1.0, 0.0..1.0).panel_size(240);
    for name in RngName::ALL {
        plot = plot.panel(
            name.as_str(),
            consecutive_pairs(&mut generator(name)?, PAIRS),
        );
    }
    Ok(plot.write_svg(path)?)
}

fn minstd_lines(path: &Path) -> anyhow::Result<()> {
    let mut plot = ScatterPlot::new(0.0..1.0, 0.0..1.0).panel_size(420);
    for name in [RngName::Minstd, RngName::Mt19937] {
        let points = strip_pairs(&mut generator(name)?, 1500, 3_000_000);
        plot = plot.panel(
            &format!("{}: (1000·x, y), x < 0.001", name.as_str()),
            points,
        );
    }
    Ok(plot.write_svg(path)?)
}

fn discrepancy(path: &Path) -> anyhow::Result<()> {
    let mut plot = LogLogPlot::new(
        "L2-star discrepancy of the first n consecutive pairs",
        "n (pairs)",
        "discrepancy T",
    );
    for name in RngName::ALL {
        plot = plot.series(name.as_str(), discrepancy_curve(&mut generator(name)?));
    }
    let guide = std::iter::successors(Some(16usize), |&n| (n < MAX_POINTS).then_some(2 * n))
        .map(|n| (n as f64, random_l2_star_discrepancy(n)))
        .collect();
    Ok(plot
        .series("random points: √(5/36n)", guide)
        .write_svg(path)?)
}

/// Writes every figure of [`FIGURES`] into `dir` (which must exist), one progress step each.
///
/// # Errors
/// When a figure cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let writers: [fn(&Path) -> anyhow::Result<()>; 4] = [planes, pairs, minstd_lines, discrepancy];
    let mut written = Vec::with_capacity(FIGURES.len());
    for (file, write) in FIGURES.iter().zip(writers) {
        let path = dir.join(file);
        write(&path)?;
        written.push(path);
        progress.step();
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minstd_strip_points_lie_on_seventeen_lines() {
        // y = 16807·x − j exactly in the raw integers, so the stretched points satisfy
        // y − 16.807·(1000 x) ∈ {0, −1, …, −16} up to float rounding.
        let mut rng = generator(RngName::Minstd).unwrap();
        let points = strip_pairs(&mut rng, 500, 2_000_000);
        assert_eq!(points.len(), 500, "points of the strip");
        let mut lines: Vec<i64> = points
            .iter()
            .map(|&(x, y)| {
                let j = 16.807 * x - y;
                assert!(
                    (j - j.round()).abs() < 1e-3,
                    "point ({x}, {y}): expected 16.807·x − y within 1e-3 of an integer, got {j}"
                );
                j.round() as i64
            })
            .collect();
        lines.sort_unstable();
        lines.dedup();
        assert_eq!(
            lines,
            (0..=16).collect::<Vec<i64>>(),
            "lines 16.807·x − y = j the points lie on"
        );
    }

    #[test]
    fn discrepancy_curve_spans_sixteen_to_4096() {
        let curve = discrepancy_curve(&mut generator(RngName::Pcg32).unwrap());
        assert_eq!(curve.len(), 9, "points of the curve");
        assert_eq!(
            (curve[0].0, curve[8].0),
            (16.0, 4096.0),
            "n of the first and the last point"
        );
    }
}
