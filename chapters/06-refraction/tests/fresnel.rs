//! The Fresnel equations and Snell's law against their closed forms.

use ch06_refraction::fresnel::{fresnel_exact, fresnel_schlick};
use ch06_refraction::refraction::refract;
use glam::Vec3;

/// The interfaces tested: into glass and water, out of them, and a large ratio.
const INTERFACES: [(f32, f32); 5] = [
    (1.0, 1.5),
    (1.5, 1.0),
    (1.0, 1.333),
    (1.333, 1.0),
    (1.0, 2.4),
];

/// The transmittance from the transmission amplitudes `t_s`, `t_p` and the change of beam
/// cross-section `η_t cos θ_t / (η_i cos θ_i)`: computed independently of the reflectance.
fn transmittance(cos_i: f64, eta_i: f64, eta_t: f64) -> f64 {
    let sin2_t = (eta_i / eta_t).powi(2) * (1.0 - cos_i * cos_i);
    if sin2_t >= 1.0 {
        return 0.0;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    let t_s = 2.0 * eta_i * cos_i / (eta_i * cos_i + eta_t * cos_t);
    let t_p = 2.0 * eta_i * cos_i / (eta_t * cos_i + eta_i * cos_t);
    (eta_t * cos_t) / (eta_i * cos_i) * 0.5 * (t_s * t_s + t_p * t_p)
}

#[test]
fn reflectance_and_transmittance_add_up_to_one_at_every_angle() {
    for (eta_i, eta_t) in INTERFACES {
        for k in 1..=1000 {
            let cos_i = k as f32 / 1000.0;
            let r = f64::from(fresnel_exact(cos_i, eta_i, eta_t));
            let t = transmittance(f64::from(cos_i), f64::from(eta_i), f64::from(eta_t));
            assert!(
                (r + t - 1.0).abs() < 1e-5,
                "{eta_i} → {eta_t} at cos θ_i = {cos_i}: R + T: expected 1 ± 1e-5, got {}",
                r + t
            );
            assert!(
                (0.0..=1.0).contains(&r),
                "{eta_i} → {eta_t} at cos θ_i = {cos_i}: expected R in [0, 1], got {r}"
            );
        }
    }
}

#[test]
fn at_normal_incidence_the_reflectance_is_the_squared_index_contrast() {
    for (eta_i, eta_t) in INTERFACES {
        let expected = ((eta_i - eta_t) / (eta_i + eta_t)).powi(2);
        assert!(
            (fresnel_exact(1.0, eta_i, eta_t) - expected).abs() < 1e-7,
            "{eta_i} → {eta_t}: the exact R at normal incidence: expected {expected} ± 1e-7, \
             got {}",
            fresnel_exact(1.0, eta_i, eta_t)
        );
        assert!(
            (fresnel_schlick(1.0, eta_i, eta_t) - expected).abs() < 1e-7,
            "{eta_i} → {eta_t}: Schlick's R at normal incidence: expected {expected} ± 1e-7, \
             got {}",
            fresnel_schlick(1.0, eta_i, eta_t)
        );
    }
    assert!(
        (fresnel_exact(1.0, 1.0, 1.5) - 0.04).abs() < 1e-7,
        "1 → 1.5: R at normal incidence: expected 0.04 ± 1e-7, got {}",
        fresnel_exact(1.0, 1.0, 1.5)
    );
}

#[test]
fn at_brewsters_angle_only_the_s_polarisation_is_reflected() {
    // tan θ_B = η_t/η_i; there r_p = 0, so R = r_s²/2 with r_s = cos 2θ_B (for θ_i + θ_t = 90°).
    for (eta_i, eta_t) in INTERFACES {
        let theta_b = (eta_t / eta_i).atan();
        let r = fresnel_exact(theta_b.cos(), eta_i, eta_t);
        let r_s = (2.0 * theta_b).cos();
        assert!(
            (r - r_s * r_s / 2.0).abs() < 1e-6,
            "{eta_i} → {eta_t}: R at Brewster's angle: expected r_s²/2 = {} ± 1e-6, got {r}",
            r_s * r_s / 2.0
        );
        // …and it is the minimum of R_p: slightly off it, R is larger.
        for offset in [-0.02, 0.02] {
            let nearby = fresnel_exact((theta_b + offset).cos(), eta_i, eta_t);
            let rs = {
                let cos_i = (theta_b + offset).cos();
                let sin_t = eta_i / eta_t * (theta_b + offset).sin();
                let cos_t = (1.0 - sin_t * sin_t).sqrt();
                (eta_i * cos_i - eta_t * cos_t) / (eta_i * cos_i + eta_t * cos_t)
            };
            assert!(
                nearby > rs * rs / 2.0,
                "{eta_i} → {eta_t}, {offset:+} rad from θ_B: expected R above r_s²/2 = {}, got \
                 {nearby}",
                rs * rs / 2.0
            );
        }
    }
}

#[test]
fn at_and_past_the_critical_angle_everything_is_reflected_and_nothing_refracts() {
    for (eta_i, eta_t) in [(1.5f32, 1.0f32), (1.333, 1.0), (2.4, 1.0)] {
        let sin_c = eta_t / eta_i;
        let cos_c = (1.0 - sin_c * sin_c).sqrt();
        for cos_i in [cos_c, cos_c * 0.999, cos_c * 0.5, 1e-6, 0.0] {
            assert_eq!(
                fresnel_exact(cos_i, eta_i, eta_t),
                1.0,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: the exact R past the critical angle"
            );
            assert_eq!(
                fresnel_schlick(cos_i, eta_i, eta_t),
                1.0,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: Schlick's R past the critical angle"
            );
            let d = Vec3::new((1.0 - cos_i * cos_i).sqrt(), -cos_i, 0.0);
            assert_eq!(
                refract(d, Vec3::Y, eta_i / eta_t),
                None,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: the refracted ray past the critical angle"
            );
        }
        // Just inside the critical angle there is a transmitted ray, finite and grazing.
        let cos_i = cos_c * 1.01;
        let d = Vec3::new((1.0 - cos_i * cos_i).sqrt(), -cos_i, 0.0);
        let t = refract(d, Vec3::Y, eta_i / eta_t).expect("a transmitted ray");
        assert!(
            t.is_finite() && t.y < 0.0,
            "{eta_i} → {eta_t} just inside the critical angle: expected a finite ray below the \
             surface, got {t}"
        );
        assert!(
            fresnel_exact(cos_i, eta_i, eta_t) < 1.0,
            "{eta_i} → {eta_t} just inside the critical angle: expected R below 1, got {}",
            fresnel_exact(cos_i, eta_i, eta_t)
        );
    }
}

#[test]
fn the_refracted_ray_obeys_snell_in_the_plane_of_incidence_and_refracting_back_returns() {
    for (eta_i, eta_t) in INTERFACES {
        for k in 0..64 {
            let phi = k as f32 * 0.37;
            let cos_i = 0.02 + 0.98 * k as f32 / 63.0;
            let sin_i = (1.0 - cos_i * cos_i).sqrt();
            let n = Vec3::new(0.3, 0.9, -0.3).normalize();
            let (a, b) = n.any_orthonormal_pair();
            let d = (sin_i * (phi.cos() * a + phi.sin() * b) - cos_i * n).normalize();
            let Some(t) = refract(d, n, eta_i / eta_t) else {
                assert!(
                    eta_i > eta_t,
                    "{eta_i} → {eta_t}, cos θ_i = {cos_i}: no refracted ray, expected only when \
                     leaving a denser medium"
                );
                continue;
            };
            assert!(
                (t.length() - 1.0).abs() < 1e-5,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: |t|: expected 1 ± 1e-5, got {}",
                t.length()
            );
            assert!(
                t.dot(n) < 0.0,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: t·n: expected below 0 (beyond the \
                 surface), got {}",
                t.dot(n)
            );
            assert!(
                t.dot(d.cross(n)).abs() < 1e-5,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: t·(d × n): expected 0 ± 1e-5 (in the plane \
                 of incidence), got {}",
                t.dot(d.cross(n))
            );
            let sin_t = t.cross(n).length();
            let sin_i = d.cross(n).length();
            assert!(
                (eta_i * sin_i - eta_t * sin_t).abs() < 1e-5,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: Snell's η_i sin θ_i − η_t sin θ_t: \
                 expected 0 ± 1e-5, got {}",
                eta_i * sin_i - eta_t * sin_t
            );
            let back = refract(-t, -n, eta_t / eta_i).expect("the way back is open");
            // Near the critical angle f32 loses digits: cos θ_t is the root of a small difference.
            assert!(
                (back + d).length() < 1e-4,
                "{eta_i} → {eta_t}, cos θ_i = {cos_i}: refracted back: expected −d = {} within \
                 1e-4, got {back} ({:.2e} away)",
                -d,
                (back + d).length()
            );
        }
    }
}

#[test]
fn schlicks_largest_error_is_small_only_with_the_larger_angle() {
    // Over 10⁴ angles: entering glass the error peaks at 0.036 (near grazing); leaving it,
    // Schlick with the transmitted angle is exactly as close (R is the same at θ_i and θ_t),
    // while the incident angle would be off by far more near the critical angle.
    let worst = |eta_i: f32, eta_t: f32, schlick: &dyn Fn(f32) -> f32| {
        (0..=10_000)
            .map(|k| k as f32 / 10_000.0)
            .map(|cos| (schlick(cos) - fresnel_exact(cos, eta_i, eta_t)).abs())
            .fold(0.0f32, f32::max)
    };
    let entering = worst(1.0, 1.5, &|c| fresnel_schlick(c, 1.0, 1.5));
    let leaving = worst(1.5, 1.0, &|c| fresnel_schlick(c, 1.5, 1.0));
    let r0 = 0.04f32;
    let naive = worst(1.5, 1.0, &|c| r0 + (1.0 - r0) * (1.0 - c).powi(5));
    assert!(
        entering < 0.036 && leaving < 0.036,
        "Schlick's largest error: expected below 0.036 entering and leaving glass, got \
         {entering} and {leaving}"
    );
    assert!(
        (entering - leaving).abs() < 1e-4,
        "Schlick's largest error: expected the same entering and leaving glass ± 1e-4, got \
         {entering} and {leaving}"
    );
    assert!(
        naive > 0.5,
        "Schlick with the incident angle leaving glass: expected a largest error above 0.5, \
         got {naive}"
    );
}
