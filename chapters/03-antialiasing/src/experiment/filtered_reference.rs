//! The converged image of the edge scene under any filter: what the splatting film's weighted
//! average tends to as the samples per pixel grow.
//!
//! With samples spread evenly over the image, `Σ f(p_i − c)·L(p_i) / Σ f(p_i − c)` tends to
//! `∫ f(p − c)·χ(p) dp / ∫ f(p − c) dp` over the filter's support clipped to the image (no samples
//! fall outside it), `χ` the indicator of the white half-plane. Both integrals are computed here by
//! Gauss–Legendre quadrature on a grid of half-pixel cells centred on the pixel: every filter of
//! the chapter is separable and smooth between multiples of 1/2 from its centre (the box's jump at
//! 1/2, the tent's and Mitchell's kinks at the integers, the Gaussian's cut at 3/2), so on a cell
//! the kernel is smooth, and a cell that the edge does not cross is the product of two 1-D
//! integrals. A crossed cell is cut at the abscissae where the edge meets its top and bottom, so
//! that the inner integral, over `y` up to the edge, is smooth in `x` on each piece.
//!
//! Eight nodes per piece integrate a polynomial of degree 15 exactly: the box, tent and Mitchell
//! pieces (degree ≤ 7 after the inner integral) to rounding, the Gaussian and Lanczos ones to far
//! below 1e-9 on half-pixel cells. What remains is the kernel's own f32 evaluation, about 1e-7
//! relative; the film evaluates the same f32 kernel, so this is its limit to about 1e-6.

use drt_common::render::Filter;
use glam::{DVec2, UVec2, Vec2};

use crate::coverage::HalfPlane;
use crate::filter::AnyFilter;

/// The 8-point Gauss–Legendre rule on [−1, 1]: nodes and weights (Abramowitz & Stegun 25.4).
const GAUSS_LEGENDRE: [(f64, f64); 8] = [
    (-0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
    (-0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (-0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (-0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.183_434_642_495_649_8, 0.362_683_783_378_362),
    (0.525_532_409_916_329, 0.313_706_645_877_887_3),
    (0.796_666_477_413_626_7, 0.222_381_034_453_374_5),
    (0.960_289_856_497_536_3, 0.101_228_536_290_376_3),
];

/// The spacing of the cells, in pixels: every kernel's breakpoints are multiples of it.
const CELL: f64 = 0.5;

/// `∫_a^b g` by the 8-point rule.
fn integrate(a: f64, b: f64, g: impl Fn(f64) -> f64) -> f64 {
    let (mid, half) = ((a + b) / 2.0, (b - a) / 2.0);
    half * GAUSS_LEGENDRE
        .iter()
        .map(|&(node, weight)| weight * g(mid + half * node))
        .sum::<f64>()
}

/// The cell boundaries from `centre − radius` to `centre + radius` in steps of [`CELL`],
/// clipped to `[0, extent]`.
fn cuts(centre: f64, radius: f64, extent: f64) -> Vec<f64> {
    let (lo, hi) = ((centre - radius).max(0.0), (centre + radius).min(extent));
    let mut cuts = vec![lo];
    let mut k = ((lo - (centre - radius)) / CELL).floor() + 1.0;
    loop {
        let cut = centre - radius + k * CELL;
        if cut >= hi {
            break;
        }
        cuts.push(cut);
        k += 1.0;
    }
    cuts.push(hi);
    cuts
}

/// The filtered value at the centre of pixel `(x, y)` of the image `resolution` of the scene that
/// is 1 inside `half_plane` and 0 outside: `∫ f·χ / ∫ f` over the filter's support within the
/// image, in `[0, 1]` for a non-negative filter (a filter with negative lobes can overshoot).
///
/// `filter` must be separable, `f(x, y) = f(x, 0)·f(0, y) / f(0, 0)`, as every filter of the
/// chapter is, with its breakpoints at multiples of 1/2 from the centre.
#[must_use]
pub fn filtered_coverage(
    filter: &AnyFilter,
    half_plane: &HalfPlane,
    resolution: UVec2,
    x: u32,
    y: u32,
) -> f64 {
    let centre = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
    let radius = filter.radius().as_dvec2();
    let size = resolution.as_dvec2();
    // The common factor f(0, 0) of the separable product cancels in the quotient.
    let kx = |t: f64| f64::from(filter.evaluate(Vec2::new((t - centre.x) as f32, 0.0)));
    let ky = |t: f64| f64::from(filter.evaluate(Vec2::new(0.0, (t - centre.y) as f32)));
    let (xs, ys) = (
        cuts(centre.x, radius.x, size.x),
        cuts(centre.y, radius.y, size.y),
    );
    let wx: Vec<f64> = xs.windows(2).map(|w| integrate(w[0], w[1], kx)).collect();
    let wy: Vec<f64> = ys.windows(2).map(|w| integrate(w[0], w[1], ky)).collect();
    let mut covered = 0.0;
    for (i, xw) in xs.windows(2).enumerate() {
        for (j, yw) in ys.windows(2).enumerate() {
            let corners = [
                DVec2::new(xw[0], yw[0]),
                DVec2::new(xw[1], yw[0]),
                DVec2::new(xw[0], yw[1]),
                DVec2::new(xw[1], yw[1]),
            ];
            let inside = corners.iter().filter(|&&p| half_plane.contains(p)).count();
            covered += match inside {
                0 => 0.0,
                4 => wx[i] * wy[j],
                _ => crossed_cell(half_plane, [xw[0], xw[1]], [yw[0], yw[1]], &kx, &ky),
            };
        }
    }
    let total = wx.iter().sum::<f64>() * wy.iter().sum::<f64>();
    if total == 0.0 { 0.0 } else { covered / total }
}

// ANCHOR: crossed_cell
/// `∫∫ kx(x)·ky(y)·χ(x, y)` over the cell `[x0, x1] × [y0, y1]` that the edge crosses.
fn crossed_cell(
    half_plane: &HalfPlane,
    [x0, x1]: [f64; 2],
    [y0, y1]: [f64; 2],
    kx: &impl Fn(f64) -> f64,
    ky: &impl Fn(f64) -> f64,
) -> f64 {
    let (n, c) = (half_plane.normal, half_plane.offset);
    // Cut where the edge meets the cell's bottom and top, so the inner integral is smooth.
    let mut pieces = vec![x0, x1];
    if n.x != 0.0 {
        for y in [y0, y1] {
            let x = (c - n.y * y) / n.x;
            if x > x0 && x < x1 {
                pieces.push(x);
            }
        }
    }
    pieces.sort_by(f64::total_cmp);
    let inner = |x: f64| {
        // The part of [y0, y1] with n.x·x + n.y·y ≤ c.
        let (lo, hi) = if n.y > 0.0 {
            (y0, ((c - n.x * x) / n.y).clamp(y0, y1))
        } else if n.y < 0.0 {
            (((c - n.x * x) / n.y).clamp(y0, y1), y1)
        } else if n.x * x <= c {
            (y0, y1)
        } else {
            (y0, y0)
        };
        if hi > lo { integrate(lo, hi, ky) } else { 0.0 }
    };
    pieces
        .windows(2)
        .map(|w| integrate(w[0], w[1], |x| kx(x) * inner(x)))
        .sum()
}
// ANCHOR_END: crossed_cell

/// The converged image of the edge scene ([`crate::scene::edge_half_plane`]) under `filter`,
/// row by row: [`filtered_coverage`] of every pixel.
#[must_use]
pub fn filtered_edge_reference(filter: &AnyFilter, resolution: UVec2) -> Vec<f64> {
    let edge = crate::scene::edge_half_plane(resolution);
    (0..resolution.y)
        .flat_map(|y| {
            (0..resolution.x).map(move |x| filtered_coverage(filter, &edge, resolution, x, y))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cuts_step_by_half_pixels_and_stop_at_the_image() {
        assert_eq!(
            cuts(2.5, 1.0, 10.0),
            vec![1.5, 2.0, 2.5, 3.0, 3.5],
            "cuts(2.5, 1.0, 10.0)"
        );
        assert_eq!(
            cuts(0.5, 1.5, 10.0),
            vec![0.0, 0.5, 1.0, 1.5, 2.0],
            "cuts(0.5, 1.5, 10.0): stopped at 0"
        );
        assert_eq!(
            cuts(9.5, 1.0, 10.0),
            vec![8.5, 9.0, 9.5, 10.0],
            "cuts(9.5, 1.0, 10.0): stopped at 10"
        );
    }

    #[test]
    fn the_rule_integrates_a_degree_15_polynomial_exactly() {
        let exact = (2f64.powi(16) - 1.0) / 16.0;
        let got = integrate(1.0, 2.0, |x| x.powi(15));
        assert!(
            (got - exact).abs() < 1e-12 * exact,
            "∫ x^15 dx over [1, 2]: expected {exact} ± {:.1e} (relative 1e-12), got {got}",
            1e-12 * exact
        );
    }
}
