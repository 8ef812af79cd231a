//! The choice of ray and Russian roulette: unbiased in expectation, and the Fresnel-weighted
//! choice reflects a fraction `R` of the time.

use ch06_refraction::choice::{Branch, RayChoice, choose};
use ch06_refraction::interface::Interface;
use ch06_refraction::roulette::survive;
use drt_common::geometry::Hit;
use drt_common::rng::{UnitInterval, stream_rng};
use glam::{Vec2, Vec3};
use statrs::distribution::{Binomial, DiscreteCDF};

/// The mean weight of each branch over `n` stratified uniforms: the midpoint of each of `n`
/// strata, so the expectation over ξ is exact up to one stratum.
fn mean_weights(choice: RayChoice, reflectance: f32, n: u32) -> (f64, f64) {
    let (mut reflected, mut refracted) = (0.0, 0.0);
    for k in 0..n {
        let xi = (k as f32 + 0.5) / n as f32;
        match choose(choice, reflectance, xi) {
            (Branch::Reflect, w) => reflected += f64::from(w),
            (Branch::Refract, w) => refracted += f64::from(w),
        }
    }
    (reflected / f64::from(n), refracted / f64::from(n))
}

#[test]
fn both_choices_carry_r_and_one_minus_r_in_expectation() {
    // With 10⁴ strata the expectation is exact to within one stratum's weight, 2/10⁴.
    for choice in [RayChoice::Half, RayChoice::Fresnel] {
        for reflectance in [0.0, 0.04, 0.25, 0.5, 0.9, 1.0] {
            let (reflected, refracted) = mean_weights(choice, reflectance, 10_000);
            let r = f64::from(reflectance);
            assert!(
                (reflected - r).abs() <= 2e-4,
                "{choice:?}, R = {r}: the reflected branch's mean weight: expected {r} ± 2e-4, \
                 got {reflected}"
            );
            assert!(
                (refracted - (1.0 - r)).abs() <= 2e-4,
                "{choice:?}, R = {r}: the refracted branch's mean weight: expected 1 − R = {} \
                 ± 2e-4, got {refracted}",
                1.0 - r
            );
        }
    }
}

#[test]
fn the_lectures_choice_weighs_by_two_and_the_fresnel_choice_by_one() {
    assert_eq!(
        choose(RayChoice::Half, 0.3, 0.2),
        (Branch::Reflect, 0.6),
        "the lecture's choice at R = 0.3, ξ = 0.2: (branch, weight)"
    );
    assert_eq!(
        choose(RayChoice::Half, 0.3, 0.7),
        (Branch::Refract, 1.4),
        "the lecture's choice at R = 0.3, ξ = 0.7: (branch, weight)"
    );
    assert_eq!(
        choose(RayChoice::Fresnel, 0.3, 0.2),
        (Branch::Reflect, 1.0),
        "the Fresnel choice at R = 0.3, ξ = 0.2: (branch, weight)"
    );
    assert_eq!(
        choose(RayChoice::Fresnel, 0.3, 0.3),
        (Branch::Refract, 1.0),
        "the Fresnel choice at R = 0.3, ξ = 0.3: (branch, weight)"
    );
    // Total internal reflection (R = 1) always reflects, for any ξ < 1.
    let last = drt_common::rng::ONE_MINUS_EPSILON;
    assert_eq!(
        choose(RayChoice::Fresnel, 1.0, last),
        (Branch::Reflect, 1.0),
        "the Fresnel choice at R = 1, ξ = 1 − 2⁻²⁴: (branch, weight)"
    );
}

#[test]
fn the_fresnel_choice_reflects_a_fraction_r_of_the_time() {
    // Binomial: the count of reflections among n independent uniforms lies inside the two-sided
    // 0.001 interval of Binomial(n, R).
    let n = 100_000u64;
    for (seed, reflectance) in [(1u64, 0.04f32), (2, 0.3), (3, 0.9)] {
        let mut rng = stream_rng(seed, &[0]);
        let reflected = (0..n)
            .filter(|_| {
                choose(RayChoice::Fresnel, reflectance, rng.unit_f32()).0 == Branch::Reflect
            })
            .count() as u64;
        let binomial = Binomial::new(f64::from(reflectance), n).expect("a binomial");
        let (below, above) = (
            binomial.cdf(reflected),
            binomial.sf(reflected.saturating_sub(1)),
        );
        assert!(
            below > 5e-4 && above > 5e-4,
            "R = {reflectance}: reflections: expected both tails of Binomial({n}, R) above 5e-4 \
             (two-sided α = 0.001), got {reflected} of {n}, P(X ≤ {reflected}) = {below:.2e}, \
             P(X ≥ {reflected}) = {above:.2e}"
        );
    }
}

#[test]
fn roulette_keeps_the_expectation_and_never_cuts_clear_glass() {
    for throughput in [
        Vec3::splat(0.05),
        Vec3::new(0.2, 0.5, 0.1),
        Vec3::splat(0.9),
    ] {
        let n = 10_000;
        let kept: f64 = (0..n)
            .filter_map(|k| survive(throughput, (k as f32 + 0.5) / n as f32))
            .map(f64::from)
            .sum();
        // E[1{survive}/q] = 1, exact to within one stratum: (1/q)/n.
        let q = f64::from(throughput.max_element());
        assert!(
            (kept / f64::from(n) - 1.0).abs() <= 1.0 / (q * f64::from(n)) + 1e-6,
            "throughput {throughput}: the mean of 1{{survive}}/q: expected 1 ± {:.2e}, got {}",
            1.0 / (q * f64::from(n)) + 1e-6,
            kept / f64::from(n)
        );
    }
    assert_eq!(
        survive(Vec3::ONE, drt_common::rng::ONE_MINUS_EPSILON),
        Some(1.0),
        "roulette of throughput 1 at ξ = 1 − 2⁻²⁴"
    );
    assert_eq!(
        survive(Vec3::new(1.5, 0.2, 0.2), 0.99),
        Some(1.0),
        "roulette of throughput (1.5, 0.2, 0.2) at ξ = 0.99"
    );
    assert_eq!(
        survive(Vec3::ZERO, 0.0),
        None,
        "roulette of throughput 0 at ξ = 0"
    );
}

fn hit_with_normal(n: Vec3) -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::ZERO,
        geometric_normal: n,
        shading_normal: n,
        uv: Vec2::ZERO,
        primitive: 0,
        material: 0,
    }
}

#[test]
fn a_ray_from_outside_enters_and_one_from_inside_leaves_with_the_inverted_ratio() {
    let hit = hit_with_normal(Vec3::Z);
    let entering = Interface::at(&hit, Vec3::new(0.3, 0.0, -1.0), 1.5);
    assert!(
        entering.entering,
        "a ray against the normal: expected it to enter, got {entering:?}"
    );
    assert_eq!(
        (entering.normal, entering.eta_ratio()),
        (Vec3::Z, 1.0 / 1.5),
        "(normal, η ratio) entering glass of index 1.5"
    );
    let leaving = Interface::at(&hit, Vec3::new(0.3, 0.0, 1.0), 1.5);
    assert!(
        !leaving.entering,
        "a ray along the normal: expected it to leave, got {leaving:?}"
    );
    assert_eq!(
        (leaving.normal, leaving.eta_ratio()),
        (-Vec3::Z, 1.5),
        "(normal, η ratio) leaving glass of index 1.5"
    );
    // The normal the ray sees always faces it, and cos θ_i is in [0, 1].
    for d in [Vec3::new(0.3, 0.0, -1.0), Vec3::new(0.3, 0.0, 1.0)] {
        let interface = Interface::at(&hit, d, 1.5);
        assert!(
            interface.normal.dot(d) < 0.0,
            "d = {d}: expected a normal facing the ray (n·d below 0), got n·d = {}",
            interface.normal.dot(d)
        );
        let cos = interface.cos_incident(d.normalize());
        assert!(
            (0.0..=1.0).contains(&cos),
            "d = {d}: expected cos θ_i in [0, 1], got {cos}"
        );
    }
    // Grazing exactly: a leaving ray, with cos θ_i = 0.
    let grazing = Interface::at(&hit, Vec3::X, 1.5);
    assert!(
        !grazing.entering && grazing.cos_incident(Vec3::X) == 0.0,
        "a grazing ray: expected it to leave with cos θ_i = 0, got {grazing:?} with cos θ_i = {}",
        grazing.cos_incident(Vec3::X)
    );
}
