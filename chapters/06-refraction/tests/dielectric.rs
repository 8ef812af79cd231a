//! The dielectric's split of a ray: hard cases and the weights of the chosen ray.

use ch06_refraction::choice::RayChoice;
use ch06_refraction::dielectric::{Dielectric, FresnelModel, MAX_ETA};
use drt_common::geometry::Hit;
use glam::{Vec2, Vec3};

fn hit() -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::ZERO,
        geometric_normal: Vec3::Y,
        shading_normal: Vec3::Y,
        uv: Vec2::ZERO,
        primitive: 0,
        material: 0,
    }
}

fn glass() -> Dielectric {
    Dielectric::new(1.5, FresnelModel::Exact).expect("glass")
}

/// Where a ray of [`arriving`] comes from, for a failure message.
fn side(up: bool) -> &'static str {
    if up { "from above" } else { "from below" }
}

/// A unit direction at `cos_i` to the normal, arriving from above (`up`) or from below.
fn arriving(cos_i: f32, up: bool) -> Vec3 {
    let sin_i = (1.0 - cos_i * cos_i).max(0.0).sqrt();
    Vec3::new(sin_i, if up { -cos_i } else { cos_i }, 0.0)
}

#[test]
fn indices_outside_the_supported_range_are_refused() {
    let below = (1.0 / MAX_ETA).next_down();
    let above = MAX_ETA.next_up();
    for eta in [
        0.0,
        -1.5,
        1e-22,
        below,
        above,
        1e30,
        f32::NAN,
        f32::INFINITY,
    ] {
        assert!(
            Dielectric::new(eta, FresnelModel::Exact).is_err(),
            "η = {eta}: expected a refusal, got {:?}",
            Dielectric::new(eta, FresnelModel::Exact)
        );
    }
    for eta in [1.0 / MAX_ETA, 0.7, 1.0, 4.0, MAX_ETA] {
        assert!(
            Dielectric::new(eta, FresnelModel::Schlick).is_ok(),
            "η = {eta}: expected a dielectric, got {:?}",
            Dielectric::new(eta, FresnelModel::Schlick)
        );
    }
}

#[test]
fn normal_incidence_splits_four_percent_off_glass_and_goes_straight_on() {
    let split = glass().split(&hit(), -Vec3::Y);
    assert!(
        (split.reflectance - 0.04).abs() < 1e-6,
        "the reflectance at normal incidence: expected 0.04 ± 1e-6, got {}",
        split.reflectance
    );
    assert_eq!(
        split.reflected,
        Vec3::Y,
        "the reflected direction at normal incidence"
    );
    assert_eq!(
        split.refracted,
        Some(-Vec3::Y),
        "the refracted direction at normal incidence"
    );
}

#[test]
fn grazing_incidence_reflects_nearly_everything_and_stays_finite() {
    for cos_i in [1e-3, 1e-6, 0.0] {
        for up in [true, false] {
            let split = glass().split(&hit(), arriving(cos_i, up));
            assert!(
                split.reflected.is_finite() && split.reflectance.is_finite(),
                "cos θ_i = {cos_i}, {}: expected a finite reflected ray and reflectance, got \
                 {} and {}",
                side(up),
                split.reflected,
                split.reflectance
            );
            assert!(
                split.reflectance > 0.99,
                "cos θ_i = {cos_i}, {}: the reflectance: expected above 0.99, got {}",
                side(up),
                split.reflectance
            );
            if let Some(t) = split.refracted {
                assert!(
                    t.is_finite(),
                    "cos θ_i = {cos_i}, {}: expected a finite refracted ray, got {t}",
                    side(up)
                );
            }
        }
    }
}

#[test]
fn leaving_past_the_critical_angle_reflects_totally_under_either_choice() {
    // From inside glass at 60° (past the critical 41.8°): no refracted ray, R = 1.
    let d = arriving(0.5, false);
    let split = glass().split(&hit(), d);
    assert_eq!(
        (split.refracted, split.reflectance),
        (None, 1.0),
        "(refracted ray, reflectance) leaving glass at 60°"
    );
    for xi in [0.0, 0.3, 0.99] {
        let (direction, weight) = glass()
            .sample(&hit(), d, RayChoice::Fresnel, xi)
            .expect("reflected");
        assert_eq!(
            (direction, weight),
            (split.reflected, 1.0),
            "the Fresnel choice at ξ = {xi} past the critical angle: (direction, weight)"
        );
    }
    // The lecture's choice reflects with weight 2 half of the time and ends the path otherwise.
    let reflected = glass().sample(&hit(), d, RayChoice::Half, 0.2);
    assert_eq!(
        reflected,
        Some((split.reflected, 2.0)),
        "the lecture's choice at ξ = 0.2 past the critical angle: (direction, weight)"
    );
    assert_eq!(
        glass().sample(&hit(), d, RayChoice::Half, 0.7),
        None,
        "the lecture's choice at ξ = 0.7 past the critical angle, expected to end the path"
    );
}

#[test]
fn index_one_is_invisible_and_below_one_reflects_totally_when_entering() {
    let air = Dielectric::new(1.0, FresnelModel::Exact).expect("η = 1");
    for cos_i in [1.0, 0.7, 0.2] {
        let d = arriving(cos_i, true);
        let split = air.split(&hit(), d);
        assert!(
            split.reflectance < 1e-12,
            "η = 1, cos θ_i = {cos_i}: the reflectance: expected below 1e-12, got {}",
            split.reflectance
        );
        let t = split.refracted.expect("straight through");
        assert!(
            (t - d).length() < 1e-6,
            "η = 1, cos θ_i = {cos_i}: the refracted ray: expected d = {d} within 1e-6, got {t}"
        );
    }
    // η < 1 (a bubble seen as its own medium): entering it past the critical angle reflects.
    let bubble = Dielectric::new(1.0 / 1.5, FresnelModel::Exact).expect("η < 1");
    let split = bubble.split(&hit(), arriving(0.5, true));
    assert_eq!(
        (split.refracted, split.reflectance),
        (None, 1.0),
        "(refracted ray, reflectance) entering η = 1/1.5 at 60°"
    );
}

#[test]
fn schlicks_reflectance_differs_from_the_exact_one_by_at_most_its_measured_error() {
    let schlick = Dielectric::new(1.5, FresnelModel::Schlick).expect("glass");
    for k in 0..=100 {
        for up in [true, false] {
            let d = arriving(k as f32 / 100.0, up);
            let (a, b) = (glass().split(&hit(), d), schlick.split(&hit(), d));
            assert_eq!(
                a.refracted,
                b.refracted,
                "cos θ_i = {}, {}: the refracted ray, exact (left) and Schlick (right)",
                k as f32 / 100.0,
                side(up)
            );
            assert!(
                (a.reflectance - b.reflectance).abs() < 0.036,
                "cos θ_i = {}, {}: Schlick's reflectance: expected the exact {} ± 0.036, \
                 got {}",
                k as f32 / 100.0,
                side(up),
                a.reflectance,
                b.reflectance
            );
        }
    }
}
