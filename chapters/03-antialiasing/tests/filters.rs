//! The filters: zero past the radius, symmetric in both axes, integrals that match a numerical
//! integral, the negative lobes of Mitchell and Lanczos (and of no other filter), and Mitchell's
//! published values.

use ch03_antialiasing::filter::{FilterIntegral, FilterName, Mitchell, Separable};
use drt_common::render::Filter;
use glam::Vec2;

#[test]
fn every_filter_is_zero_past_its_radius() {
    for name in FilterName::ALL {
        let f = name.build();
        let r = f.radius();
        for t in [1.0001_f32, 1.01, 1.5, 3.0] {
            for p in [
                Vec2::new(r.x * t, 0.0),
                Vec2::new(0.0, -r.y * t),
                Vec2::new(-r.x * t, r.y * 0.5),
                r * t,
            ] {
                assert_eq!(f.evaluate(p), 0.0, "{name} at {p}, past its radius {r}");
            }
        }
        assert!(
            f.evaluate(Vec2::ZERO) > 0.0,
            "{name} at the centre: expected a positive weight, got {}",
            f.evaluate(Vec2::ZERO)
        );
    }
}

#[test]
fn every_filter_is_symmetric_in_both_axes() {
    for name in FilterName::ALL {
        let f = name.build();
        let r = f.radius();
        for i in 0..23 {
            for j in 0..19 {
                let p = Vec2::new(i as f32 / 22.0 * r.x, j as f32 / 18.0 * r.y) * 1.05;
                let v = f.evaluate(p);
                for q in [Vec2::new(-p.x, p.y), Vec2::new(p.x, -p.y), -p] {
                    assert_eq!(f.evaluate(q), v, "{name}: f({q}) against f({p})");
                }
            }
        }
    }
}

/// A filter that says it has no negative lobes has none: the film then keeps no `|f|` sums, and
/// a negative weight would go unguarded. One that says it has them shows one.
#[test]
fn every_filter_says_truly_whether_it_has_negative_lobes() {
    for name in FilterName::ALL {
        let f = name.build();
        let r = f.radius();
        let steps = 400;
        let lowest = (0..=steps)
            .flat_map(|i| (0..=steps).map(move |j| (i, j)))
            .map(|(i, j)| {
                let p = Vec2::new(i as f32, j as f32) / steps as f32 * r * 1.1;
                let w = f.axis_weights(p);
                w.min_element().min(w.x * w.y)
            })
            .fold(f32::INFINITY, f32::min);
        assert_eq!(
            lowest < 0.0,
            f.has_negative_lobes(),
            "{name}: whether the lowest weight, {lowest}, is negative against \
             has_negative_lobes()"
        );
    }
}

#[test]
fn integral_matches_a_numerical_integral() {
    // The midpoint rule on a 600 × 600 grid over the support. Every filter is piecewise smooth
    // with at most a jump at the radius (the box): the rule's error is below 1e-4 relative, and
    // f32 evaluation adds about 1e-6.
    for name in FilterName::ALL {
        let f = name.build();
        let r = f.radius();
        let n = 600;
        let cell = Vec2::new(2.0 * r.x / n as f32, 2.0 * r.y / n as f32);
        let mut sum = 0.0_f64;
        for j in 0..n {
            for i in 0..n {
                let p = -r + (Vec2::new(i as f32, j as f32) + 0.5) * cell;
                sum += f64::from(f.evaluate(p));
            }
        }
        let numerical = sum * f64::from(cell.x) * f64::from(cell.y);
        let exact = f.integral();
        let relative = (numerical - exact).abs() / exact.abs();
        assert!(
            relative < 1e-4,
            "{name}: integral(): expected the midpoint rule's {numerical} within 1e-4 relative, \
             got {exact} (relative error {relative:.1e})"
        );
    }
}

#[test]
fn mitchell_and_lanczos_go_negative_between_one_and_two_pixels() {
    // Their negative lobes are what sharpens an edge; and why the film guards Σ f.
    for name in [FilterName::Mitchell, FilterName::Lanczos] {
        let f = name.build();
        let lowest = (0..100)
            .map(|i| f.evaluate(Vec2::new(1.0 + i as f32 / 100.0, 0.0)))
            .fold(f32::INFINITY, f32::min);
        assert!(
            lowest < -0.01,
            "{name}: lowest value on (1, 2): expected below −0.01, got {lowest}"
        );
    }
    for name in [FilterName::Box, FilterName::Tent, FilterName::Gaussian] {
        let f = name.build();
        let r = f.radius();
        for i in 0..=50 {
            for j in 0..=50 {
                let p = Vec2::new(i as f32, j as f32) / 50.0 * r;
                assert!(
                    f.evaluate(p) >= 0.0,
                    "{name} at {p}: expected a weight ≥ 0, got {}",
                    f.evaluate(p)
                );
            }
        }
    }
}

#[test]
fn mitchell_matches_the_published_polynomial() {
    // B = C = 1/3: k(0) = (6 − 2B)/6 = 8/9; k(1) = (6 − 2B + (12 − 9B − 6C) + (−18 + 12B + 6C))/6
    // = B/6 = 1/18, where both pieces meet; k(2) = 0.
    let m = Mitchell::default();
    assert!(
        (m.kernel(0.0) - 8.0 / 9.0).abs() < 1e-6,
        "k(0): expected 8/9 ± 1e-6, got {}",
        m.kernel(0.0)
    );
    assert!(
        (m.kernel(1.0) - 1.0 / 18.0).abs() < 1e-6,
        "k(1): expected 1/18 ± 1e-6, got {}",
        m.kernel(1.0)
    );
    assert!(
        (m.kernel(0.999_99) - 1.0 / 18.0).abs() < 1e-4,
        "k(0.99999): expected 1/18 ± 1e-4, where the pieces meet, got {}",
        m.kernel(0.999_99)
    );
    assert_eq!(m.kernel(2.0), 0.0, "k(2)");
    // k(1.5) = (−(7/3)·3.375 + 12·2.25 − 20·1.5 + 32/3)/6 = −5/144.
    assert!(
        (m.kernel(1.5) + 5.0 / 144.0).abs() < 1e-6,
        "k(1.5): expected −5/144 ± 1e-6, got {}",
        m.kernel(1.5)
    );
    // B = 1, C = 0 is the cubic B-spline: k(0) = 2/3.
    assert!(
        (Mitchell::new(1.0, 0.0).kernel(0.0) - 2.0 / 3.0).abs() < 1e-6,
        "k(0) of the cubic B-spline (B = 1, C = 0): expected 2/3 ± 1e-6, got {}",
        Mitchell::new(1.0, 0.0).kernel(0.0)
    );
    let f = FilterName::Mitchell.build();
    assert!(
        (f.evaluate(Vec2::ZERO) - 64.0 / 81.0).abs() < 1e-6,
        "Mitchell filter at the centre: expected k(0)² = 64/81 ± 1e-6, got {}",
        f.evaluate(Vec2::ZERO)
    );
}

#[test]
fn box_and_tent_take_their_textbook_values() {
    let b = FilterName::Box.build();
    assert_eq!(
        b.evaluate(Vec2::new(0.49, -0.3)),
        1.0,
        "box at (0.49, −0.3)"
    );
    assert_eq!(b.evaluate(Vec2::new(0.51, 0.0)), 0.0, "box at (0.51, 0)");
    let t = FilterName::Tent.build();
    assert!(
        (t.evaluate(Vec2::new(0.5, 0.25)) - 0.5 * 0.75).abs() < 1e-7,
        "tent at (0.5, 0.25): expected 0.5 · 0.75 ± 1e-7, got {}",
        t.evaluate(Vec2::new(0.5, 0.25))
    );
    let g = FilterName::Gaussian.build();
    // e^{-1/2} − e^{-9/2} at one σ on one axis, times 1 − e^{-9/2} on the other.
    let floor = (-4.5_f32).exp();
    let want = ((-0.5_f32).exp() - floor) * (1.0 - floor);
    assert!(
        (g.evaluate(Vec2::new(0.5, 0.0)) - want).abs() < 1e-6,
        "Gaussian at (0.5, 0): expected {want} ± 1e-6, got {}",
        g.evaluate(Vec2::new(0.5, 0.0))
    );
    let l = FilterName::Lanczos.build();
    assert!(
        (l.evaluate(Vec2::ZERO) - 1.0).abs() < 1e-7,
        "Lanczos at the centre: expected 1 ± 1e-7, got {}",
        l.evaluate(Vec2::ZERO)
    );
    // Lanczos is zero at every nonzero integer inside its radius (the sinc's zeros).
    for k in [1.0, 2.0] {
        assert!(
            l.evaluate(Vec2::new(k, 0.0)).abs() < 1e-6,
            "Lanczos at ({k}, 0): expected 0 ± 1e-6, got {}",
            l.evaluate(Vec2::new(k, 0.0))
        );
    }
}
