//! χ² goodness of fit of every sampler against its own density, and the lecture's point: the
//! naive disc fails the test of uniformity.
//!
//! Every test draws 10⁶ samples from a fixed stream and bins them where the expected count of
//! each cell is exact: the polygons in Cartesian cells, with the area of cell ∩ shape computed by
//! clipping; the discs in polar cells (r², φ/2π), where the uniform density is constant; the naive
//! disc against its own density in (r, φ/2π); directions in (cos θ, φ/2π), where the densities
//! are constant or linear, so that the midpoint rule integrates them exactly. Cells expecting
//! fewer than 5 samples are pooled. The eight tests that must accept form one family at
//! α = 0.01, so each runs at Šidák's α' = 1 − (1 − α)^(1/8) ≈ 0.00126; odd cell counts keep the
//! cell edges off round numbers (as Mitsuba 3 does).

mod clip;

use std::f64::consts::PI;

use ch02_sampling::demo::{DEMO_CORNERS, DemoShapes};
use ch02_sampling::shapes::{
    cosine_hemisphere_pdf, naive_disk_pdf, sample_cosine_hemisphere, sample_uniform_hemisphere,
    sample_uniform_sphere, uniform_disk_pdf, uniform_hemisphere_pdf, uniform_sphere_pdf,
};
use drt_common::rng::{UnitInterval, stream_rng};
use drt_common::stats::{ChiSquare, Histogram2d, chi_square_test, sidak_alpha};
use glam::{Vec2, Vec3};

const SAMPLES: u64 = 1_000_000;
const SEED: u64 = 2026;
/// The tests of the family that must accept.
const FAMILY: u32 = 8;

fn alpha() -> f64 {
    sidak_alpha(0.01, FAMILY)
}

/// `SAMPLES` samples of `sample`, each binned at `bin(sample)`, from the stream of `test`.
fn histogram(test: u64, mut hist: Histogram2d, sample: impl Fn(Vec2) -> (f64, f64)) -> Histogram2d {
    let mut rng = stream_rng(SEED, &[test]);
    for _ in 0..SAMPLES {
        let (x, y) = sample(rng.unit_pair());
        hist.add(x, y);
    }
    hist
}

/// The χ² test of `hist` against `expected`; every sample must be inside the histogram.
fn chi_square(name: &str, hist: &Histogram2d, expected: &[f64]) -> ChiSquare {
    assert_eq!(
        hist.outside(),
        0,
        "{name}: samples outside the binned domain"
    );
    let result = chi_square_test(hist.counts(), expected).unwrap_or_else(|e| panic!("{name}: {e}"));
    println!(
        "{name}: χ² = {:.1}, {} degrees of freedom, p = {:.3e} (α' = {:.3e})",
        result.statistic,
        result.degrees_of_freedom,
        result.p_value,
        alpha()
    );
    result
}

fn assert_accepts(name: &str, hist: &Histogram2d, expected: &[f64]) {
    let result = chi_square(name, hist, expected);
    assert!(
        result.accepts(alpha()),
        "{name} against its density: χ² = {:.1} over {} degrees of freedom: expected p ≥ α' = \
         {:.3e} (0.01 Šidák-corrected over {FAMILY} tests), got p = {:.3e}",
        result.statistic,
        result.degrees_of_freedom,
        alpha(),
        result.p_value
    );
}

/// Expected counts of a uniform sampler of a convex polygon in each cell of `hist`.
fn polygon_expectation(hist: &Histogram2d, polygon: &[(f64, f64)], area: f64) -> Vec<f64> {
    let (columns, rows) = hist.shape();
    let mut expected = Vec::with_capacity(columns * rows);
    for r in 0..rows {
        for c in 0..columns {
            let (lo, hi) = hist.cell_bounds(c, r);
            expected.push(SAMPLES as f64 * clip::clipped_area(polygon, lo, hi) / area);
        }
    }
    expected
}

fn as_f64(p: Vec2) -> (f64, f64) {
    (f64::from(p.x), f64::from(p.y))
}

/// `(r², φ/2π)` of a point of the unit disc: the cells where the uniform density is constant.
fn area_polar(p: Vec2) -> (f64, f64) {
    let (x, y) = as_f64(p);
    (x * x + y * y, y.atan2(x).rem_euclid(2.0 * PI) / (2.0 * PI))
}

/// `(cos θ, φ/2π)` of a unit direction.
fn height_polar(w: Vec3) -> (f64, f64) {
    let (x, y, z) = (f64::from(w.x), f64::from(w.y), f64::from(w.z));
    (z, y.atan2(x).rem_euclid(2.0 * PI) / (2.0 * PI))
}

fn corners() -> Vec<(f64, f64)> {
    DEMO_CORNERS.iter().map(|&p| as_f64(p)).collect()
}

#[test]
fn parallelogram_is_uniform() {
    let shapes = DemoShapes::new();
    let [p0, p1, p2] = DEMO_CORNERS;
    let polygon: Vec<(f64, f64)> = [p0, p1, p1 + p2 - p0, p2]
        .iter()
        .map(|&p| as_f64(p))
        .collect();
    let hist = histogram(0, Histogram2d::new(51, 17, [0.0, 0.0], [3.0, 1.0]), |u| {
        as_f64(shapes.parallelogram.sample(u))
    });
    let area = 1.0 / f64::from(shapes.parallelogram.pdf());
    assert_accepts(
        "parallelogram",
        &hist,
        &polygon_expectation(&hist, &polygon, area),
    );
}

#[test]
fn triangle_is_uniform() {
    let shapes = DemoShapes::new();
    let hist = histogram(1, Histogram2d::new(41, 21, [0.0, 0.0], [2.0, 1.0]), |u| {
        as_f64(shapes.triangle.sample(u))
    });
    let area = 1.0 / f64::from(shapes.triangle.pdf());
    assert_accepts(
        "triangle",
        &hist,
        &polygon_expectation(&hist, &corners(), area),
    );
}

/// The density of a uniform disc sampler in `(s, t) = (r², φ/2π)`: `dA = π ds dt`.
fn uniform_disc_expectation(hist: &Histogram2d) -> Vec<f64> {
    hist.expected_counts(SAMPLES, 1, |_, _| f64::from(uniform_disk_pdf()) * PI)
}

fn polar_cells() -> Histogram2d {
    Histogram2d::new(41, 41, [0.0, 0.0], [1.0, 1.0])
}

#[test]
fn uniform_disc_is_uniform() {
    let shapes = DemoShapes::new();
    let hist = histogram(2, polar_cells(), |u| {
        area_polar(shapes.disc.sample_uniform(u))
    });
    assert_accepts("disc-uniform", &hist, &uniform_disc_expectation(&hist));
}

#[test]
fn concentric_disc_is_uniform() {
    let shapes = DemoShapes::new();
    let hist = histogram(3, polar_cells(), |u| {
        area_polar(shapes.disc.sample_concentric(u))
    });
    assert_accepts("disc-concentric", &hist, &uniform_disc_expectation(&hist));
}

#[test]
fn naive_disc_follows_its_own_density() {
    // In (r, t = φ/2π) the area element is dA = 2π·r dr dt: the naive density times 2πr is the
    // constant 1, which the midpoint rule integrates exactly.
    let shapes = DemoShapes::new();
    let hist = histogram(4, polar_cells(), |u| {
        let (s, t) = area_polar(shapes.disc.sample_naive(u));
        (s.sqrt(), t)
    });
    let expected = hist.expected_counts(SAMPLES, 1, |r, _| {
        f64::from(naive_disk_pdf(r as f32)) * 2.0 * PI * r
    });
    assert_accepts("disc-naive against 1/(2πr)", &hist, &expected);
}

#[test]
fn naive_disc_fails_uniformity() {
    let shapes = DemoShapes::new();
    let hist = histogram(5, polar_cells(), |u| {
        area_polar(shapes.disc.sample_naive(u))
    });
    let result = chi_square(
        "disc-naive against uniform",
        &hist,
        &uniform_disc_expectation(&hist),
    );
    assert!(
        result.p_value < alpha(),
        "disc-naive against uniform: χ² = {:.1} over {} degrees of freedom: expected p below \
         α' = {:.3e}, got p = {:.3e}",
        result.statistic,
        result.degrees_of_freedom,
        alpha(),
        result.p_value
    );
}

#[test]
fn sphere_is_uniform() {
    // dω = dz dφ = 2π dz dt: the density in (z, t) is 2π/(4π) = 1/2 on [−1, 1) × [0, 1).
    let hist = histogram(6, Histogram2d::new(41, 41, [-1.0, 0.0], [1.0, 1.0]), |u| {
        height_polar(sample_uniform_sphere(u))
    });
    let expected = hist.expected_counts(SAMPLES, 1, |_, _| {
        f64::from(uniform_sphere_pdf()) * 2.0 * PI
    });
    assert_accepts("sphere", &hist, &expected);
}

#[test]
fn hemisphere_is_uniform() {
    let hist = histogram(7, polar_cells(), |u| {
        height_polar(sample_uniform_hemisphere(u))
    });
    let expected = hist.expected_counts(SAMPLES, 1, |_, _| {
        f64::from(uniform_hemisphere_pdf()) * 2.0 * PI
    });
    assert_accepts("hemisphere", &hist, &expected);
}

#[test]
fn cosine_hemisphere_follows_cos_theta_over_pi() {
    // The density in (z, t) is 2π·z/π = 2z: linear, so the midpoint rule is exact.
    let hist = histogram(8, polar_cells(), |u| {
        height_polar(sample_cosine_hemisphere(u))
    });
    let expected = hist.expected_counts(SAMPLES, 1, |z, _| {
        f64::from(cosine_hemisphere_pdf(z as f32)) * 2.0 * PI
    });
    assert_accepts("hemisphere-cosine", &hist, &expected);
}
