//! Exact coverage of a pixel by a half-plane: 1/2 through the centre at any angle, symmetric
//! cases, complements that sum to 1, and values checked against geometry by hand.

use ch03_antialiasing::coverage::{HalfPlane, clip_square, pixel_coverage, polygon_area};
use glam::DVec2;

const CENTRE: DVec2 = DVec2::new(3.5, 7.5);

#[test]
fn an_edge_through_the_centre_covers_half_at_any_angle() {
    for i in 0..360 {
        let normal = DVec2::from_angle(f64::from(i).to_radians() + 0.013);
        let h = HalfPlane::through(CENTRE, normal);
        let c = pixel_coverage(&h, 3, 7);
        assert!((c - 0.5).abs() < 1e-12, "{i}°: {c}");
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
        assert!((sum - 1.0).abs() < 1e-12, "{i}: {sum}");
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
        assert!((a - b).abs() < 1e-12, "{i}: {a} {b}");
    }
}

#[test]
fn coverage_matches_hand_computed_shapes() {
    // A vertical edge x ≤ 3.25 leaves a quarter of pixel (3, 7).
    assert!(
        (pixel_coverage(&HalfPlane::through(DVec2::new(3.25, 0.0), DVec2::X), 3, 7) - 0.25).abs()
            < 1e-12
    );
    // The line x + y = 10.5 through (3, 7.5) and (3.5, 7) leaves the corner triangle of legs
    // 1/2: an eighth of the pixel.
    let h = HalfPlane {
        normal: DVec2::ONE,
        offset: 10.5,
    };
    assert!((pixel_coverage(&h, 3, 7) - 0.125).abs() < 1e-12);
    // Far away on either side: all or nothing.
    assert_eq!(
        pixel_coverage(&HalfPlane::through(DVec2::splat(100.0), DVec2::X), 3, 7),
        1.0
    );
    assert_eq!(
        pixel_coverage(&HalfPlane::through(DVec2::splat(-100.0), DVec2::X), 3, 7),
        0.0
    );
    // A line that only touches a corner keeps that corner and adds no crossing point.
    let through_corner = HalfPlane {
        normal: DVec2::ONE,
        offset: 10.0,
    };
    let polygon = clip_square(&through_corner, DVec2::new(3.0, 7.0), 1.0);
    assert_eq!(polygon, [DVec2::new(3.0, 7.0)]);
    assert_eq!(polygon_area(&polygon), 0.0);
}
