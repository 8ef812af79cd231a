//! Exact coverage of a pixel by a half-plane: 1/2 through the centre at any angle, symmetric
//! cases, complements that sum to 1, and values checked against geometry by hand.

use ch03_antialiasing::coverage::{
    HalfPlane, clip_square, disc_square_coverage, pixel_coverage, polygon_area,
};
use glam::DVec2;
use std::f64::consts::PI;

const CENTRE: DVec2 = DVec2::new(3.5, 7.5);

#[test]
fn an_edge_through_the_centre_covers_half_at_any_angle() {
    for i in 0..360 {
        let normal = DVec2::from_angle(f64::from(i).to_radians() + 0.013);
        let h = HalfPlane::through(CENTRE, normal);
        let c = pixel_coverage(&h, 3, 7);
        assert!(
            (c - 0.5).abs() < 1e-12,
            "edge through the centre at about {i}°: expected coverage 0.5 ± 1e-12, got {c}"
        );
    }
}

#[test]
fn complementary_half_planes_sum_to_one() {
    for i in 0..97 {
        let t = f64::from(i);
        let normal = DVec2::from_angle(t * 0.37);
        let point = CENTRE + DVec2::new((t * 0.19).sin(), (t * 0.23).cos()) * 0.8;
        let h = HalfPlane::through(point, normal);
        let sum = pixel_coverage(&h, 3, 7) + pixel_coverage(&h.complement(), 3, 7);
        assert!(
            (sum - 1.0).abs() < 1e-12,
            "half-plane {i} and its complement: expected coverages summing to 1 ± 1e-12, got {sum}"
        );
    }
}

#[test]
fn symmetric_edges_cover_symmetric_fractions() {
    // Mirroring the edge through the pixel centre swaps covered and uncovered parts.
    for i in 0..50 {
        let t = f64::from(i);
        let normal = DVec2::from_angle(t * 0.71);
        let shift = DVec2::new((t * 0.3).sin(), (t * 0.5).cos()) * 0.4;
        let a = pixel_coverage(&HalfPlane::through(CENTRE + shift, normal), 3, 7);
        let b = pixel_coverage(&HalfPlane::through(CENTRE - shift, -normal), 3, 7);
        assert!(
            (a - b).abs() < 1e-12,
            "edge {i} and its mirror through the centre: expected equal coverages ± 1e-12, got \
             {a} and {b}"
        );
    }
}

#[test]
fn coverage_matches_hand_computed_shapes() {
    // A vertical edge x ≤ 3.25 leaves a quarter of pixel (3, 7).
    assert!(
        (pixel_coverage(&HalfPlane::through(DVec2::new(3.25, 0.0), DVec2::X), 3, 7) - 0.25).abs()
            < 1e-12,
        "vertical edge at x = 3.25 over pixel (3, 7): expected coverage 0.25 ± 1e-12, got {}",
        pixel_coverage(&HalfPlane::through(DVec2::new(3.25, 0.0), DVec2::X), 3, 7)
    );
    // The line x + y = 10.5 through (3, 7.5) and (3.5, 7) leaves the corner triangle of legs
    // 1/2: an eighth of the pixel.
    let h = HalfPlane {
        normal: DVec2::ONE,
        offset: 10.5,
    };
    assert!(
        (pixel_coverage(&h, 3, 7) - 0.125).abs() < 1e-12,
        "line x + y = 10.5 over pixel (3, 7): expected the corner triangle, 0.125 ± 1e-12, got {}",
        pixel_coverage(&h, 3, 7)
    );
    // Far away on either side: all or nothing.
    assert_eq!(
        pixel_coverage(&HalfPlane::through(DVec2::splat(100.0), DVec2::X), 3, 7),
        1.0,
        "coverage of pixel (3, 7) by an edge at x = 100"
    );
    assert_eq!(
        pixel_coverage(&HalfPlane::through(DVec2::splat(-100.0), DVec2::X), 3, 7),
        0.0,
        "coverage of pixel (3, 7) by an edge at x = −100"
    );
    // A line that only touches a corner keeps that corner and adds no crossing point.
    let through_corner = HalfPlane {
        normal: DVec2::ONE,
        offset: 10.0,
    };
    let polygon = clip_square(&through_corner, DVec2::new(3.0, 7.0), 1.0);
    assert_eq!(
        polygon,
        [DVec2::new(3.0, 7.0)],
        "pixel (3, 7) clipped by a line through its corner"
    );
    assert_eq!(polygon_area(&polygon), 0.0, "area of a one-point polygon");
    // A diagonal through two opposite corners keeps them once each: an edge that ends on the
    // line (or starts on it) adds no crossing, which would repeat its corner.
    let diagonal = HalfPlane {
        normal: DVec2::new(1.0, -1.0),
        offset: -4.0,
    };
    let polygon = clip_square(&diagonal, DVec2::new(3.0, 7.0), 1.0);
    assert_eq!(
        polygon,
        [
            DVec2::new(3.0, 7.0),
            DVec2::new(4.0, 8.0),
            DVec2::new(3.0, 8.0)
        ],
        "pixel (3, 7) clipped by its diagonal through (3, 7) and (4, 8)"
    );
}

#[test]
fn disc_coverage_matches_the_areas_of_simple_cases() {
    let pixel = DVec2::new(3.0, 7.0);
    // Wholly inside: πR².
    let inside = disc_square_coverage(CENTRE, 0.3, pixel, 1.0);
    assert!(
        (inside - PI * 0.09).abs() < 1e-12,
        "disc of radius 0.3 inside the pixel: expected πR² = {} ± 1e-12, got {inside}",
        PI * 0.09
    );
    // The inscribed disc: π/4.
    let inscribed = disc_square_coverage(CENTRE, 0.5, pixel, 1.0);
    assert!(
        (inscribed - PI / 4.0).abs() < 1e-12,
        "inscribed disc: expected π/4 = {} ± 1e-12, got {inscribed}",
        PI / 4.0
    );
    // Centred on a corner: a quarter disc.
    let quarter = disc_square_coverage(pixel, 0.8, pixel, 1.0);
    assert!(
        (quarter - PI * 0.64 / 4.0).abs() < 1e-12,
        "disc of radius 0.8 about a corner: expected a quarter disc, {} ± 1e-12, got {quarter}",
        PI * 0.64 / 4.0
    );
    // Large enough to cover the pixel, or far away, or of radius 0.
    assert_eq!(
        disc_square_coverage(CENTRE, 0.75, pixel, 1.0),
        1.0,
        "coverage by a disc of radius 0.75 about the centre, past the corners"
    );
    assert_eq!(
        disc_square_coverage(DVec2::splat(50.0), 2.0, pixel, 1.0),
        0.0,
        "coverage by a disc far away"
    );
    assert_eq!(
        disc_square_coverage(CENTRE, 0.0, pixel, 1.0),
        0.0,
        "coverage by a disc of radius 0"
    );
    // Centred on an edge's midpoint with radius 1/2: half the inscribed disc.
    let half = disc_square_coverage(DVec2::new(3.5, 7.0), 0.5, pixel, 1.0);
    assert!(
        (half - PI / 8.0).abs() < 1e-12,
        "disc of radius 0.5 about an edge's midpoint: expected π/8 = {} ± 1e-12, got {half}",
        PI / 8.0
    );
}

#[test]
fn disc_coverage_over_a_grid_of_pixels_sums_to_the_disc_area() {
    // A disc off the grid's symmetry, radius 3.3, over the 10 × 10 pixels around it.
    let centre = DVec2::new(5.17, 4.91);
    let radius = 3.3;
    let mut total = 0.0;
    for y in 0..10 {
        for x in 0..10 {
            let c =
                disc_square_coverage(centre, radius, DVec2::new(f64::from(x), f64::from(y)), 1.0);
            assert!(
                (0.0..=1.0).contains(&c),
                "pixel ({x}, {y}): expected a coverage in [0, 1], got {c}"
            );
            total += c;
        }
    }
    assert!(
        (total - PI * radius * radius).abs() < 1e-9,
        "coverages of the 10 × 10 pixels: expected the disc's area πR² = {} ± 1e-9, got {total}",
        PI * radius * radius
    );
}

#[test]
fn disc_coverage_agrees_with_a_fine_midpoint_count() {
    // A disc cutting the pixel through two sides: count the cells of an n × n grid whose centres
    // lie inside. Only cells that the circle crosses can be miscounted; its four monotone quarter
    // arcs cross at most 2R/h + 1 cells each (h = 1/n), so the error is at most
    // (8R·n + 4)/n² ≈ 2.8e-3 for R = 0.7, n = 2000.
    let pixel = DVec2::new(3.0, 7.0);
    let centre = DVec2::new(3.9, 8.2);
    let radius = 0.7;
    let n = 2000;
    let mut inside = 0u64;
    for j in 0..n {
        for i in 0..n {
            let p = pixel + (DVec2::new(f64::from(i), f64::from(j)) + 0.5) / f64::from(n);
            if p.distance_squared(centre) <= radius * radius {
                inside += 1;
            }
        }
    }
    let counted = inside as f64 / f64::from(n * n);
    let exact = disc_square_coverage(centre, radius, pixel, 1.0);
    assert!(
        (counted - exact).abs() <= (8.0 * radius * f64::from(n) + 4.0) / f64::from(n * n),
        "disc over pixel (3, 7): expected the {n} × {n} count to be within {:.2e} of the exact \
         coverage {exact}, got {counted}",
        (8.0 * radius * f64::from(n) + 4.0) / f64::from(n * n)
    );
}
