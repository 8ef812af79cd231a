//! The converged images the filter rows are measured against: the quadrature gives the exact
//! coverage for the box, the exact 1/2 that symmetry demands of an edge through a pixel centre,
//! and complementary values for complementary half-planes; and renders do converge to it.

use ch03_antialiasing::coverage::HalfPlane;
use ch03_antialiasing::experiment::filtered_reference::{
    filtered_coverage, filtered_edge_reference,
};
use ch03_antialiasing::experiment::{Plan, edge_reference, measure};
use ch03_antialiasing::filter::FilterName;
use ch03_antialiasing::pattern::PatternName;
use drt_common::cli::Progress;
use drt_common::experiment::convergence_slope;
use glam::{DVec2, UVec2};

/// The kernels are evaluated in f32, so the quadratures of two regions meet at nodes whose
/// offsets are rounded to f32: about 1e-7 relative, well within this.
const F32_KERNEL: f64 = 1e-6;

#[test]
fn the_box_reference_is_the_exact_covered_fraction() {
    let resolution = UVec2::splat(24);
    let exact = edge_reference(resolution);
    let by_quadrature = filtered_edge_reference(&FilterName::Box.build(), resolution);
    for (i, (q, e)) in by_quadrature.iter().zip(&exact).enumerate() {
        assert!(
            (q - e).abs() < 1e-9,
            "pixel {i}: box reference by quadrature: expected the exact coverage {e} ± 1e-9, \
             got {q}"
        );
    }
}

#[test]
fn an_edge_through_the_pixel_centre_gives_one_half_under_every_filter() {
    // Every filter is point-symmetric about the centre, and the support lies inside the image.
    let resolution = UVec2::splat(16);
    let centre = DVec2::new(8.5, 7.5);
    for filter in FilterName::ALL {
        for degrees in [0.0, 20.0, 45.0, 71.0, 90.0, 133.0] {
            let edge = HalfPlane::through(centre, DVec2::from_angle(f64::to_radians(degrees)));
            let v = filtered_coverage(&filter.build(), &edge, resolution, 8, 7);
            assert!(
                (v - 0.5).abs() < F32_KERNEL,
                "{filter}: edge through the pixel centre at {degrees}°: expected 0.5 ± \
                 {F32_KERNEL:e}, got {v}"
            );
        }
    }
}

#[test]
fn complementary_half_planes_sum_to_one_even_at_the_border() {
    let resolution = UVec2::new(12, 9);
    let edge = HalfPlane::through(DVec2::new(1.3, 2.9), DVec2::from_angle(0.7));
    for filter in FilterName::ALL {
        let filter = filter.build();
        for (x, y) in [(0, 0), (1, 3), (5, 4), (11, 8)] {
            let inside = filtered_coverage(&filter, &edge, resolution, x, y);
            let outside = filtered_coverage(&filter, &edge.complement(), resolution, x, y);
            assert!(
                (inside + outside - 1.0).abs() < F32_KERNEL,
                "{filter:?} at pixel ({x}, {y}): expected complementary coverages to sum to 1 ± \
                 {F32_KERNEL:e}, got {inside} + {outside} = {}",
                inside + outside
            );
        }
    }
}

#[test]
fn filter_rows_converge_to_their_references_at_the_patterns_rates() {
    // Against a wrong reference the RMSE would level off at the difference (slope → 0).
    let plan = Plan {
        seed: 11,
        spps: vec![4, 16, 64, 256],
        filters: vec![FilterName::Tent, FilterName::Mitchell, FilterName::Lanczos],
        filter_patterns: vec![PatternName::Uniform, PatternName::Stratified],
        filter_size: 32,
        filter_repetitions: 2,
        ..Plan::default()
    };
    let rows = measure(&plan, &Progress::hidden()).unwrap();
    let slope = |name: &str| convergence_slope(&rows, name).unwrap();
    for filter in ["tent", "mitchell", "lanczos"] {
        let uniform = slope(&format!("uniform+{filter}"));
        let stratified = slope(&format!("stratified+{filter}"));
        assert!(
            (uniform + 0.5).abs() < 0.15,
            "uniform+{filter}: convergence slope: expected −0.5 ± 0.15, got {uniform:.3}"
        );
        assert!(
            stratified < -0.65,
            "stratified+{filter}: convergence slope: expected below −0.65, got {stratified:.3}"
        );
    }
}
