//! The extreme uniforms ξ = 0 and ξ = 1 − 2⁻²⁴ (the largest f32 below 1, the largest value
//! `drt_common::rng` ever returns) keep every sampler on its shape, finite, and every density
//! free of NaN.

use ch02_sampling::ShapeName;
use ch02_sampling::demo::{DEMO_CORNERS, DemoPoint, DemoShapes};
use ch02_sampling::shapes::{
    ONE_MINUS_EPSILON, cosine_hemisphere_pdf, naive_disk_pdf, sample_uniform_disk_concentric,
};
use glam::Vec2;

/// The rounding of f32 at the scale of the demo shapes (coordinates up to 3): a few ulps.
const TOLERANCE: f64 = 8.0 * f32::EPSILON as f64;

/// ξ ∈ {0, 1/2, 1 − 2⁻²⁴} in both coordinates.
fn extreme_uniforms() -> Vec<Vec2> {
    let values = [0.0, 0.5, ONE_MINUS_EPSILON];
    values
        .iter()
        .flat_map(|&a| values.iter().map(move |&b| Vec2::new(a, b)))
        .collect()
}

/// `(p − a) × (b − a)` in f64: which side of the line a → b the point lies on.
fn side(a: Vec2, b: Vec2, p: Vec2) -> f64 {
    let (ax, ay) = (f64::from(a.x), f64::from(a.y));
    let (bx, by) = (f64::from(b.x), f64::from(b.y));
    let (px, py) = (f64::from(p.x), f64::from(p.y));
    (bx - ax) * (py - ay) - (by - ay) * (px - ax)
}

/// Whether `p` is inside the counter-clockwise convex polygon, up to [`TOLERANCE`].
fn inside_convex(polygon: &[Vec2], p: Vec2) -> bool {
    (0..polygon.len()).all(|i| side(polygon[i], polygon[(i + 1) % polygon.len()], p) >= -TOLERANCE)
}

fn on_shape(shape: ShapeName, point: DemoPoint) -> bool {
    let [p0, p1, p2] = DEMO_CORNERS;
    match (shape, point) {
        (ShapeName::Parallelogram, DemoPoint::Plane(p)) => {
            inside_convex(&[p0, p1, p1 + p2 - p0, p2], p)
        }
        (ShapeName::Triangle, DemoPoint::Plane(p)) => inside_convex(&[p0, p1, p2], p),
        (_, DemoPoint::Plane(p)) => f64::from(p.length()) <= 1.0 + TOLERANCE,
        (ShapeName::Sphere, DemoPoint::Direction(w)) => (w.length() - 1.0).abs() < 1e-6,
        (_, DemoPoint::Direction(w)) => (w.length() - 1.0).abs() < 1e-6 && w.z >= 0.0,
    }
}

#[test]
fn extreme_uniforms_stay_on_every_shape_and_finite() {
    let shapes = DemoShapes::new();
    for shape in ShapeName::ALL {
        for u in extreme_uniforms() {
            let point = shapes.sample(shape, u);
            assert!(
                point.to_vec3().is_finite(),
                "{shape}: sample at {u}: expected a finite point, got {point:?}"
            );
            assert!(
                on_shape(shape, point),
                "{shape}: sample at {u}: expected a point on the shape (up to {TOLERANCE:.1e}, \
                 or a unit direction ± 1e-6), got {point:?}, which leaves it"
            );
        }
    }
}

#[test]
fn densities_at_the_extremes_are_never_nan() {
    let shapes = DemoShapes::new();
    for u in extreme_uniforms() {
        let naive = shapes.disc.sample_naive(u);
        let pdf = shapes.disc.naive_pdf(naive);
        assert!(
            !pdf.is_nan() && pdf > 0.0,
            "naive pdf at {naive}, the sample at {u}: expected a positive number, got {pdf}"
        );
        let w = ch02_sampling::shapes::sample_cosine_hemisphere(u);
        let pdf = cosine_hemisphere_pdf(w.z);
        assert!(
            pdf.is_finite() && pdf >= 0.0,
            "cosine pdf at {w}, the sample at {u}: expected a finite number ≥ 0, got {pdf}"
        );
    }
    // The naive density diverges at the centre: +∞, not NaN.
    assert_eq!(
        naive_disk_pdf(0.0),
        f32::INFINITY,
        "naive_disk_pdf at r = 0"
    );
    assert_eq!(
        shapes.disc.naive_pdf(Vec2::ZERO),
        f32::INFINITY,
        "naive pdf of the demo disc at (0, 0)"
    );
    for pdf in [
        shapes.parallelogram.pdf(),
        shapes.triangle.pdf(),
        shapes.disc.pdf(),
    ] {
        assert!(
            pdf.is_finite() && pdf > 0.0,
            "pdf of a demo shape (parallelogram, triangle, disc): expected a finite positive \
             number, got {pdf}"
        );
    }
}

#[test]
fn concentric_centre_is_exactly_the_origin() {
    assert_eq!(
        sample_uniform_disk_concentric(Vec2::splat(0.5)),
        Vec2::ZERO,
        "sample at the centre of the square (0.5, 0.5)"
    );
    // One step off the centre in either axis stays finite and next to it.
    for u in [
        Vec2::new(0.5 + f32::EPSILON, 0.5),
        Vec2::new(0.5, 0.5 - f32::EPSILON / 2.0),
    ] {
        let p = sample_uniform_disk_concentric(u);
        assert!(
            p.is_finite() && p.length() < 1e-6,
            "sample at {u}, one step off the centre: expected a finite point within 1e-6 of the \
             origin, got {p} (radius {})",
            p.length()
        );
    }
}
