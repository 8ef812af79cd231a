//! Every density integrates to 1 over its shape, computed in a parametrisation other than the
//! one the χ² tests bin in, so that a density wrong by a constant or a Jacobian shows here too.

use std::f64::consts::PI;

use ch02_sampling::demo::DemoShapes;
use ch02_sampling::shapes::{
    cosine_hemisphere_pdf, naive_disk_pdf, uniform_disk_pdf, uniform_hemisphere_pdf,
    uniform_sphere_pdf,
};

/// The midpoint rule over `[a, b]` with `k` intervals.
fn midpoint(a: f64, b: f64, k: usize, f: impl Fn(f64) -> f64) -> f64 {
    let h = (b - a) / k as f64;
    (0..k).map(|i| f(a + (i as f64 + 0.5) * h) * h).sum()
}

#[test]
fn disc_densities_integrate_to_one_over_a_cartesian_grid() {
    // Cell centres of a k × k grid over [−1, 1]² with cells of side h = 2/k, the density where
    // the centre is inside the disc. Cells cut by the rim err by at most the rim's length times
    // the cell size times the density, 2π · h · (1/π) = 2h; the naive density's singular cells
    // at the centre hold its share of r < h, which is h. With k = 2000 (h = 0.001) both stay
    // within 0.005.
    let k = 2000;
    let h = 2.0 / k as f64;
    let (mut naive, mut uniform) = (0.0, 0.0);
    for j in 0..k {
        for i in 0..k {
            let (x, y) = (-1.0 + (i as f64 + 0.5) * h, -1.0 + (j as f64 + 0.5) * h);
            let r = (x * x + y * y).sqrt();
            if r <= 1.0 {
                naive += f64::from(naive_disk_pdf(r as f32)) * h * h;
                uniform += f64::from(uniform_disk_pdf()) * h * h;
            }
        }
    }
    assert!(
        (naive - 1.0).abs() < 0.005,
        "∫ naive pdf dA: expected 1 ± 0.005, got {naive}"
    );
    assert!(
        (uniform - 1.0).abs() < 0.005,
        "∫ uniform pdf dA: expected 1 ± 0.005, got {uniform}"
    );
}

#[test]
fn direction_densities_integrate_to_one_over_theta_and_phi() {
    // dω = sin θ dθ dφ; none of the densities depends on φ, which contributes 2π. The midpoint
    // rule's error for these smooth integrands is O(h²) ≈ 1e-6 with 1000 intervals.
    let sphere = 2.0 * PI * midpoint(0.0, PI, 1000, |t| f64::from(uniform_sphere_pdf()) * t.sin());
    let half = PI / 2.0;
    let hemisphere = 2.0
        * PI
        * midpoint(0.0, half, 1000, |t| {
            f64::from(uniform_hemisphere_pdf()) * t.sin()
        });
    let cosine = 2.0
        * PI
        * midpoint(0.0, half, 1000, |t| {
            f64::from(cosine_hemisphere_pdf(t.cos() as f32)) * t.sin()
        });
    // Below the horizon the cosine density must be zero, so the lower hemisphere adds nothing.
    let below = midpoint(half, PI, 1000, |t| {
        f64::from(cosine_hemisphere_pdf(t.cos() as f32)) * t.sin()
    });
    for (name, total) in [
        ("sphere", sphere),
        ("hemisphere", hemisphere),
        ("cosine hemisphere", cosine),
    ] {
        assert!(
            (total - 1.0).abs() < 1e-5,
            "∫ {name} pdf dω: expected 1 ± 1e-5, got {total}"
        );
    }
    assert_eq!(below, 0.0, "∫ cosine pdf dω below the horizon");
}

#[test]
fn constant_densities_are_the_reciprocal_areas() {
    let shapes = DemoShapes::new();
    assert_eq!(
        shapes.parallelogram.pdf() * shapes.parallelogram.area(),
        1.0,
        "parallelogram pdf × area"
    );
    assert_eq!(
        shapes.triangle.pdf() * shapes.triangle.area(),
        1.0,
        "triangle pdf × area"
    );
    assert!(
        (shapes.disc.pdf() * shapes.disc.area() - 1.0).abs() < 1e-6,
        "disc pdf × area: expected 1 ± 1e-6, got {}",
        shapes.disc.pdf() * shapes.disc.area()
    );
}
