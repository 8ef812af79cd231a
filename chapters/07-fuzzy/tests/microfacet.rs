//! GGX with Smith's height-correlated masking-shadowing, sampled by its visible normals: the
//! formulas against their closed forms, the normalisations, the sampler against the BRDF it
//! claims to sample, the energy it loses, the match to the lecture's blur disc, and the hard
//! cases.

use ch07_fuzzy::microfacet::{Ggx, sample_reflection_about};
use drt_common::rng::{ONE_MINUS_EPSILON, UnitInterval, stream_rng};
use drt_common::stats::{ChiSquare, chi_square_test, sidak_alpha};
use glam::{Vec2, Vec3};
use std::f64::consts::{FRAC_PI_2, PI, SQRT_2, TAU};

fn ggx(alpha: f32) -> Ggx {
    Ggx::new(alpha).expect("a valid roughness")
}

/// What a χ² test at significance `alpha` expected and got: the statistic, the critical value it
/// must stay below, and the p-value.
fn chi_square_message(test: &ChiSquare, alpha: f64) -> String {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    let critical = ChiSquared::new(test.degrees_of_freedom as f64)
        .map_or(f64::NAN, |d| d.inverse_cdf(1.0 - alpha));
    format!(
        "χ² = {:.2} over {} degrees of freedom: expected below {critical:.2} (α = {alpha:.2e}), \
         got p = {:.2e} ({} cells pooled)",
        test.statistic, test.degrees_of_freedom, test.p_value, test.pooled_cells
    )
}

/// The unit direction at polar angle `theta` and azimuth `phi` (radians) about +z.
fn direction(theta: f64, phi: f64) -> Vec3 {
    let (sin_t, cos_t) = theta.sin_cos();
    let (sin_p, cos_p) = phi.sin_cos();
    Vec3::new((sin_t * cos_p) as f32, (sin_t * sin_p) as f32, cos_t as f32)
}

/// The outgoing direction at `degrees` from the normal, in the xz-plane.
fn outgoing(degrees: f64) -> Vec3 {
    direction(degrees.to_radians(), 0.0)
}

/// The half-vector at `(v, φ)` under the substitution `tan θ_h = α·tan(πv/2)`, `v ∈ [0, 1)`, and
/// the Jacobian `sin θ_h · dθ_h/dv` of `dω_h = J dv dφ`. The substitution follows GGX's own
/// scale: the cells crowd near the normal where a small α puts its peak, and for the exact `D`
/// the integrand `D cos θ_h J` is `sin(πv)/4`, smooth, so a midpoint rule in `v` is accurate at any
/// α (with N cells it is low by the factor `x/sin x − 1 ≈ π²/(24N²)`, `x = π/(2N)`).
fn half_vector(alpha: f64, v: f64, phi: f64) -> (Vec3, f64) {
    let t = (FRAC_PI_2 * v).tan();
    let theta = (alpha * t).atan();
    let dtheta_dv = alpha * FRAC_PI_2 * (1.0 + t * t) / (1.0 + alpha * alpha * t * t);
    (direction(theta, phi), theta.sin() * dtheta_dv)
}

/// Where a normal falls in the `(v, φ)` parametrisation of [`half_vector`]: `v ∈ [0, 1]`,
/// `φ ∈ [0, 2π)`.
fn half_vector_coordinates(alpha: f64, h: Vec3) -> (f64, f64) {
    let (x, y, z) = (f64::from(h.x), f64::from(h.y), f64::from(h.z));
    let tan_over_alpha = x.hypot(y) / (alpha * z);
    let phi = y.atan2(x).rem_euclid(TAU);
    (tan_over_alpha.atan() / FRAC_PI_2, phi)
}

/// The albedo `∫ reflected_cosine(wo, wi) dω_i` by the midpoint rule over `n × n` cells of
/// `(v, φ ∈ [0, π])` of the half-vector (doubled: `wo` is in the xz-plane, so the integrand is
/// even in φ), with `dω_i = 4 (wo·h) dω_h` for the `h` that face `wo` (each `wi` above the surface
/// is the reflection of exactly one of them).
fn albedo_quadrature(ggx: &Ggx, wo: Vec3, n: usize) -> f64 {
    let alpha = f64::from(ggx.alpha());
    let mut sum = 0.0;
    for i in 0..n {
        let v = (i as f64 + 0.5) / n as f64;
        for j in 0..n {
            let phi = (j as f64 + 0.5) / n as f64 * PI;
            let (h, jacobian) = half_vector(alpha, v, phi);
            let cos_oh = wo.dot(h);
            if cos_oh <= 0.0 {
                continue;
            }
            let wi = 2.0 * cos_oh * h - wo;
            sum += f64::from(ggx.reflected_cosine(wo, wi)) * 4.0 * f64::from(cos_oh) * jacobian;
        }
    }
    2.0 * sum * PI / (n * n) as f64
}

/// The albedo by quadrature and a bound on its error: the midpoint rule's error falls as the
/// square of the cell size (the integrand is continuous, with kinks where `wi` reaches the
/// horizon), so the error of the finer result is about a third of the change on halving the
/// cells; the whole change is taken as the bound, with a floor for the f32 evaluations.
fn albedo_with_error(ggx: &Ggx, wo: Vec3, n: usize) -> (f64, f64) {
    let (coarse, fine) = (
        albedo_quadrature(ggx, wo, n),
        albedo_quadrature(ggx, wo, 2 * n),
    );
    (fine, (fine - coarse).abs() + 1e-6)
}

/// The mean of the sampled weight over `n` samples, a sample below the surface counting 0, and
/// its standard error estimated from the same samples.
fn mean_weight(ggx: &Ggx, wo: Vec3, n: usize, seed: u64) -> (f64, f64) {
    let mut rng = stream_rng(seed, &[0]);
    let (mut sum, mut sum2) = (0.0, 0.0);
    for _ in 0..n {
        let w = ggx
            .sample_reflection(wo, rng.unit_pair())
            .map_or(0.0, |(_, w)| f64::from(w));
        sum += w;
        sum2 += w * w;
    }
    let mean = sum / n as f64;
    let variance = (sum2 / n as f64 - mean * mean).max(0.0) * n as f64 / (n - 1) as f64;
    (mean, (variance / n as f64).sqrt())
}

#[test]
fn d_and_lambda_are_the_closed_forms_of_ggx_and_smith() {
    // Walter et al. 2007: D = 1/(π α² cos⁴θ (1 + tan²θ/α²)²) and Λ = (√(1 + α² tan²θ) − 1)/2,
    // written here in their textbook form (the module uses forms stable at the extremes), in
    // f64: they must agree to f32 rounding, a relative 1e-5.
    for alpha in [0.05f32, 0.3, 1.0, 2.0] {
        let g = ggx(alpha);
        let a = f64::from(alpha);
        for degrees in [0.0f64, 10.0, 35.0, 60.0, 80.0, 89.0] {
            let w = direction(degrees.to_radians(), 0.7);
            let (cos, tan2) = (
                f64::from(w.z),
                f64::from(w.x * w.x + w.y * w.y) / f64::from(w.z * w.z),
            );
            let d = 1.0 / (PI * a * a * cos.powi(4) * (1.0 + tan2 / (a * a)).powi(2));
            let lambda = ((1.0 + a * a * tan2).sqrt() - 1.0) / 2.0;
            let close =
                |got: f32, want: f64| (f64::from(got) - want).abs() <= 1e-5 * want.max(1e-6);
            assert!(
                close(g.distribution(w), d),
                "α = {alpha}, {degrees}°: expected D = {d} ± {:.1e} (relative 1e-5), got {}",
                1e-5 * d.max(1e-6),
                g.distribution(w)
            );
            assert!(
                close(g.lambda(w), lambda),
                "α = {alpha}, {degrees}°: expected Λ = {lambda} ± {:.1e} (relative 1e-5), got {}",
                1e-5 * lambda.max(1e-6),
                g.lambda(w)
            );
            assert!(
                close(g.masking(w), 1.0 / (1.0 + lambda)),
                "α = {alpha}, {degrees}°: expected G1 = 1/(1 + Λ) = {} (relative 1e-5), got {}",
                1.0 / (1.0 + lambda),
                g.masking(w)
            );
        }
        // At the normal: D = 1/(πα²), nothing masked.
        assert!(
            (f64::from(g.distribution(Vec3::Z)) * PI * a * a - 1.0).abs() < 1e-6,
            "α = {alpha}: expected D·πα² = 1 ± 1e-6 at the normal, got {}",
            f64::from(g.distribution(Vec3::Z)) * PI * a * a
        );
        assert_eq!(
            (g.lambda(Vec3::Z), g.masking(Vec3::Z)),
            (0.0, 1.0),
            "α = {alpha}: (Λ, G1) at the normal"
        );
        // Below and in the surface: no normals, nothing seen.
        for below in [Vec3::X, Vec3::new(0.6, 0.0, -0.8), -Vec3::Z] {
            assert_eq!(
                (g.distribution(below), g.masking(below)),
                (0.0, 0.0),
                "α = {alpha}, {below}: (D, G1) in or below the surface"
            );
            assert_eq!(
                g.lambda(below),
                f32::MAX,
                "α = {alpha}, {below}: Λ at the grazing limit, saturated"
            );
        }
    }
}

#[test]
fn g2_is_height_correlated_and_the_brdf_is_reciprocal() {
    let g = ggx(0.6);
    let mut rng = stream_rng(11, &[0]);
    for _ in 0..1000 {
        let wo = direction((rng.unit_f64() * FRAC_PI_2).min(1.5), TAU * rng.unit_f64());
        let wi = direction((rng.unit_f64() * FRAC_PI_2).min(1.5), TAU * rng.unit_f64());
        let (lo, li) = (f64::from(g.lambda(wo)), f64::from(g.lambda(wi)));
        let g2 = f64::from(g.masking_shadowing(wo, wi));
        assert!(
            (g2 - 1.0 / (1.0 + lo + li)).abs() < 1e-6,
            "{wo} → {wi}: expected G2 = 1/(1 + Λo + Λi) = {} ± 1e-6, got {g2}",
            1.0 / (1.0 + lo + li)
        );
        // The separable product G1·G1 = 1/((1 + Λo)(1 + Λi)) is smaller by the factor
        // 1 + ΛoΛi/(1 + Λo + Λi): a code that used it would fail here.
        let separable = f64::from(g.masking(wo)) * f64::from(g.masking(wi));
        let factor = 1.0 + lo * li / (1.0 + lo + li);
        assert!(
            (g2 / separable - factor).abs() < 1e-5 * factor,
            "{wo} → {wi}: expected G2/(G1·G1) = {factor} ± {:.1e} (relative 1e-5), got {}",
            1e-5 * factor,
            g2 / separable
        );
        // f = reflected_cosine / cos θ_i is symmetric in its two directions.
        let f_oi = f64::from(g.reflected_cosine(wo, wi)) / f64::from(wi.z);
        let f_io = f64::from(g.reflected_cosine(wi, wo)) / f64::from(wo.z);
        assert!(
            (f_oi - f_io).abs() <= 1e-5 * f_oi.max(1e-12),
            "{wo} → {wi}: expected f(wo, wi) = f(wi, wo) = {f_io} ± {:.1e} (relative 1e-5), got \
             {f_oi}",
            1e-5 * f_oi.max(1e-12)
        );
    }
    // Nothing reflects into or from below the surface.
    let (up, down) = (outgoing(30.0), Vec3::new(0.5, 0.0, -0.866));
    assert_eq!(
        g.reflected_cosine(up, down),
        0.0,
        "the reflected cosine into the surface"
    );
    assert_eq!(
        g.reflected_cosine(down, up),
        0.0,
        "the reflected cosine from below the surface"
    );
    assert_eq!(
        g.reflected_cosine(up, Vec3::X),
        0.0,
        "the reflected cosine into the tangent plane"
    );
    assert_eq!(
        g.masking_shadowing(up, down),
        0.0,
        "G2 with wi below the surface"
    );
}

#[test]
fn d_is_normalised_over_the_projected_hemisphere() {
    // (a) Plainly, ∫ D cos θ dω = 2π ∫₀¹ D(μ) μ dμ by the midpoint rule in μ = cos θ (and in φ,
    // which D must not depend on). D(μ) peaks at μ = 1 with a width of about α²/2 in 1 − μ, so
    // the cells are made 1/100 of that width for α = 0.1 (20 000 cells); the midpoint rule's error
    // is then far below 1e-3 (the change on halving the cells, which bounds it, is printed).
    for alpha in [0.1f32, 0.3, 0.7] {
        let g = ggx(alpha);
        let integral = |cells: usize| {
            let (phis, mut sum) = (8, 0.0);
            for i in 0..cells {
                let mu = (i as f64 + 0.5) / cells as f64;
                for j in 0..phis {
                    let h = direction(mu.acos(), (j as f64 + 0.5) / phis as f64 * TAU);
                    sum += f64::from(g.distribution(h)) * mu;
                }
            }
            sum * TAU / (cells * phis) as f64
        };
        let (coarse, fine) = (integral(10_000), integral(20_000));
        eprintln!(
            "∫ D cos θ dω, α = {alpha}: {fine} (halving changed it by {:.1e})",
            fine - coarse
        );
        assert!(
            (fine - 1.0).abs() < 1e-3,
            "α = {alpha}: expected ∫ D cos θ dω = 1 ± 1e-3, got {fine}"
        );
    }
    // (b) With the substitution tan θ = α tan(πv/2), where the exact D makes the integrand
    // sin(πv)/4: 200 cells in v are low by π²/(24·200²) ≈ 1e-5, so 1e-4 leaves room only for
    // f32 rounding — and this reaches the near-singular α where (a) would need millions of cells.
    for alpha in [1e-3f32, 0.01, 0.1, 0.3, 0.7, 2.0] {
        let g = ggx(alpha);
        let (cells, phis) = (200, 8);
        let mut sum = 0.0;
        for i in 0..cells {
            let v = (i as f64 + 0.5) / cells as f64;
            for j in 0..phis {
                let (h, jacobian) =
                    half_vector(f64::from(alpha), v, (j as f64 + 0.5) / phis as f64 * TAU);
                sum += f64::from(g.distribution(h)) * f64::from(h.z) * jacobian;
            }
        }
        let integral = sum * TAU / (cells * phis) as f64;
        assert!(
            (integral - 1.0).abs() < 1e-4,
            "α = {alpha}: expected ∫ D cos θ dω = 1 ± 1e-4, got {integral}"
        );
    }
}

#[test]
fn the_mean_weight_is_the_albedo_of_the_brdf() {
    // E[G2/G1] under the visible normals equals ∫ D G2/(4 cos θo) dωi only if the sampler draws
    // the VNDF of this D and G1 and the weight uses this G2: |mean − quadrature| must be within 4
    // standard errors (estimated from the samples; a false failure has probability 6e-5 per case)
    // plus the quadrature's error bound.
    let n = 100_000;
    let cases = [
        (0.1f32, 0.0f64),
        (0.1, 80.0),
        (0.3, 45.0),
        (0.7, 0.0),
        (0.7, 80.0),
        (2.0, 60.0),
    ];
    for (k, &(alpha, degrees)) in cases.iter().enumerate() {
        let (g, wo) = (ggx(alpha), outgoing(degrees));
        let (albedo, quadrature_error) = albedo_with_error(&g, wo, 160);
        let (mean, se) = mean_weight(&g, wo, n, 100 + k as u64);
        eprintln!(
            "α = {alpha}, θo = {degrees}°: mean weight {mean:.5} ± {se:.1e}, quadrature {albedo:.5} ± {quadrature_error:.1e}"
        );
        assert!(
            (mean - albedo).abs() <= 4.0 * se + quadrature_error,
            "α = {alpha}, θo = {degrees}°: expected the albedo {albedo:.5} within 4 standard \
             errors plus the quadrature's error (± {:.2e}), got the mean weight {mean:.5} \
             (standard error {se:.1e}, quadrature error {quadrature_error:.1e})",
            4.0 * se + quadrature_error
        );
    }
}

#[test]
fn the_visible_normals_follow_their_density() {
    // χ² over 8 × 16 cells of (v, φ) — v a monotone function of cos θ_h, so these are bins in
    // (cos θ_h, φ_h) whose edges follow the lobe — against n times the integral of the density
    // G1(wo)·max(0, wo·h)·D(h)/cos θo over each cell (a 12 × 12 midpoint rule per cell), at the
    // 0.001 level shared among the cases by Šidák's correction.
    let (n, cells_v, cells_phi, sub) = (64_000usize, 8, 16, 12);
    let cases = [(0.3f32, 30.0f64), (0.8, 80.0), (2.0, 60.0)];
    let level = sidak_alpha(1e-3, cases.len() as u32);
    for (k, &(alpha, degrees)) in cases.iter().enumerate() {
        let (g, wo) = (ggx(alpha), outgoing(degrees));
        let a = f64::from(alpha);
        let density = |h: Vec3| {
            f64::from(g.masking(wo)) * f64::from(wo.dot(h)).max(0.0) * f64::from(g.distribution(h))
                / f64::from(wo.z)
        };
        // The probability of each cell, and their total at half the resolution: the total must
        // be 1, since G1(wo) ∫ max(0, wo·h) D(h) dω_h = cos θo is what makes Λ Smith's (the
        // projected area of the visible microfacets is that of the surface).
        let cell_probability = |iv: usize, ip: usize, m: usize| {
            let (dv, dphi) = (1.0 / cells_v as f64, TAU / cells_phi as f64);
            let mut sum = 0.0;
            for a_v in 0..m {
                for a_p in 0..m {
                    let v = (iv as f64 + (a_v as f64 + 0.5) / m as f64) * dv;
                    let phi = (ip as f64 + (a_p as f64 + 0.5) / m as f64) * dphi;
                    let (h, jacobian) = half_vector(a, v, phi);
                    sum += density(h) * jacobian;
                }
            }
            sum * dv * dphi / (m * m) as f64
        };
        let mut expected = Vec::with_capacity(cells_v * cells_phi);
        let (mut total, mut total_coarse) = (0.0, 0.0);
        for iv in 0..cells_v {
            for ip in 0..cells_phi {
                let p = cell_probability(iv, ip, sub);
                total += p;
                total_coarse += cell_probability(iv, ip, sub / 2);
                expected.push(p * n as f64);
            }
        }
        let bound = (total - total_coarse).abs() + 1e-6;
        assert!(
            (total - 1.0).abs() <= bound,
            "α = {alpha}, θo = {degrees}°: expected the VNDF to integrate to 1 ± {bound:.1e}, got \
             {total}"
        );

        let mut rng = stream_rng(200 + k as u64, &[0]);
        let mut counts = vec![0u64; cells_v * cells_phi];
        for _ in 0..n {
            let h = g.sample_visible_normal(wo, rng.unit_pair());
            let (v, phi) = half_vector_coordinates(a, h);
            let iv = ((v * cells_v as f64) as usize).min(cells_v - 1);
            let ip = ((phi / TAU * cells_phi as f64) as usize).min(cells_phi - 1);
            counts[iv * cells_phi + ip] += 1;
        }
        let test = chi_square_test(&counts, &expected).expect("a χ² test");
        eprintln!("α = {alpha}, θo = {degrees}°: VNDF total {total:.6} ± {bound:.1e}, {test:?}");
        assert!(
            test.accepts(level),
            "α = {alpha}, θo = {degrees}°: {}",
            chi_square_message(&test, level)
        );
    }
}

#[test]
fn energy_is_lost_at_high_roughness_and_returns_at_the_horizon() {
    // Every claim compares estimates through 4 standard errors estimated from the samples
    // (independent streams, combined in quadrature), so none can pass by a tolerance's grace.
    let n = 40_000;
    let estimate =
        |alpha: f32, degrees: f64, seed: u64| mean_weight(&ggx(alpha), outgoing(degrees), n, seed);
    let decreasing = |label: &str, estimates: &[(f64, f64)]| {
        for pair in estimates.windows(2) {
            let ((a, sa), (b, sb)) = (pair[0], pair[1]);
            assert!(
                a - b > 4.0 * sa.hypot(sb),
                "{label}: expected {a:.5} above {b:.5} by more than 4 combined standard errors \
                 ({:.2e}), got a difference of {:.2e}; all: {estimates:?}",
                4.0 * sa.hypot(sb),
                a - b
            );
        }
    };
    // Every weight is G2/G1 ∈ [0, 1], so the albedo is at most 1; as α → 0 the masking vanishes
    // and it approaches 1: at α = 1e-3 its lower 4-standard-error bound exceeds 0.999.
    for (k, degrees) in [0.0f64, 45.0, 80.0].into_iter().enumerate() {
        let (mean, se) = estimate(1e-3, degrees, 300 + k as u64);
        assert!(
            mean - 4.0 * se > 0.999 && mean <= 1.0,
            "α = 1e-3, θo = {degrees}°: expected an albedo of at most 1 and above 0.999 by 4 \
             standard errors, got {mean:.5} (standard error {se:.1e}, lower bound {:.5})",
            mean - 4.0 * se
        );
    }
    // It falls with α, here at normal incidence and at θo = 45°.
    for (k, degrees) in [0.0f64, 45.0].into_iter().enumerate() {
        let by_alpha: Vec<(f64, f64)> = [0.1f32, 0.3, 0.6, 1.0, 2.0]
            .iter()
            .enumerate()
            .map(|(j, &alpha)| estimate(alpha, degrees, 310 + 10 * k as u64 + j as u64))
            .collect();
        eprintln!("θo = {degrees}°, α = 0.1, 0.3, 0.6, 1, 2: {by_alpha:?}");
        decreasing(&format!("by α at θo = {degrees}°"), &by_alpha);
    }
    // At normal incidence with α = 1 the albedo has a closed form: Λ(θ) = (sec θ − 1)/2, wi is
    // at 2θ_h, so the weight is 1/(1 + Λ(2θ_h)) = 1 − tan²θ_h for θ_h < 45° (0 beyond), and with
    // u = tan²θ_h distributed as d(u/(1 + u)), E = ∫₀¹ (1 − u)/(1 + u)² du = 1 − ln 2.
    let (mean, se) = estimate(1.0, 0.0, 330);
    let exact = 1.0 - std::f64::consts::LN_2;
    assert!(
        (mean - exact).abs() <= 4.0 * se,
        "α = 1 at normal incidence: expected 1 − ln 2 = {exact:.5} within 4 standard errors \
         (± {:.5}), got {mean:.5} (standard error {se:.1e})",
        4.0 * se
    );
    // For a smooth surface it falls toward grazing, as more of the lobe is masked or cut off by
    // the horizon ...
    let by_angle: Vec<(f64, f64)> = [0.0f64, 45.0, 70.0, 80.0]
        .iter()
        .enumerate()
        .map(|(k, &degrees)| estimate(0.1, degrees, 340 + k as u64))
        .collect();
    eprintln!("α = 0.1, θo = 0, 45, 70, 80°: {by_angle:?}");
    decreasing("by θo at α = 0.1", &by_angle);
    // ... but at the horizon it returns to 1 at every roughness: seen from grazing, only the
    // highest microfacets are visible, a visible normal never reflects wo below the surface, and
    // the height-correlated weight (1 + Λo)/(1 + Λo + Λi) tends to 1 as Λo grows without bound.
    // (A separable G1(wo)·G1(wi) would leave the weight G1(wi) and fail this.) At 89.99°,
    // Λo ≈ α·tan θo/2 ≥ 286 for α ≥ 0.1, so the albedo is above 0.99.
    for (k, alpha) in [0.1f32, 0.5, 1.0, 2.0].into_iter().enumerate() {
        let (near, se_near) = estimate(alpha, 80.0, 350 + k as u64);
        let (far, se_far) = estimate(alpha, 89.99, 360 + k as u64);
        eprintln!("α = {alpha}: 80° {near:.5} ± {se_near:.1e}, 89.99° {far:.5} ± {se_far:.1e}");
        assert!(
            far - 4.0 * se_far > 0.99,
            "α = {alpha} at 89.99°: expected an albedo above 0.99 by 4 standard errors, got \
             {far:.5} (standard error {se_far:.1e}, lower bound {:.5})",
            far - 4.0 * se_far
        );
        assert!(
            far - near > 4.0 * se_near.hypot(se_far),
            "α = {alpha}: expected the albedo at 89.99°, {far:.5}, above that at 80°, {near:.5}, \
             by more than 4 combined standard errors ({:.2e}), got a difference of {:.2e}",
            4.0 * se_near.hypot(se_far),
            far - near
        );
    }
}

#[test]
fn the_matched_roughness_has_the_disc_s_median_angle() {
    let alpha = Ggx::matched_to_disc(0.2).expect("g > 0").alpha();
    let want = ((0.2f64 / SQRT_2).atan() / 2.0).tan();
    assert!(
        (f64::from(alpha) - want).abs() <= 1e-7 * want,
        "the α matched to g = 0.2: expected {want} ± {:.1e} (relative 1e-7), got {alpha}",
        1e-7 * want
    );
    // At normal incidence the mirror direction is +z; the fraction of reflected directions
    // within atan(g/√2) of it must be ½ within 4 binomial standard errors 4·√(¼/n). A sample
    // below the surface is farther than 90°, so it counts as outside.
    let n = 40_000;
    for (k, g) in [0.05f32, 0.2, 0.6, 1.5].into_iter().enumerate() {
        let ggx = Ggx::matched_to_disc(g).expect("g > 0");
        let median = (f64::from(g) / SQRT_2).atan();
        let mut rng = stream_rng(400 + k as u64, &[0]);
        let inside = (0..n)
            .filter(|_| {
                ggx.sample_reflection(Vec3::Z, rng.unit_pair())
                    .is_some_and(|(wi, _)| {
                        let wi = wi.as_dvec3();
                        wi.x.hypot(wi.y).atan2(wi.z) < median
                    })
            })
            .count();
        let fraction = inside as f64 / n as f64;
        assert!(
            (fraction - 0.5).abs() <= 4.0 * (0.25 / n as f64).sqrt(),
            "g = {g}: expected half the directions within the median angle, ± {:.4} (4 binomial \
             standard errors), got {fraction:.4}",
            4.0 * (0.25 / n as f64).sqrt()
        );
    }
    for g in [0.0f32, -0.1, f32::NAN, f32::INFINITY] {
        assert!(
            Ggx::matched_to_disc(g).is_none(),
            "g = {g}: expected no matched roughness, got α = {:?}",
            Ggx::matched_to_disc(g).map(|ggx| ggx.alpha())
        );
    }
    // However wide the disc, the matched lobe stays below α = 1 (a 45° median half-angle).
    assert!(
        Ggx::matched_to_disc(1e30).expect("g > 0").alpha() <= 1.0,
        "g = 1e30: expected a matched α of at most 1, got {}",
        Ggx::matched_to_disc(1e30).expect("g > 0").alpha()
    );
}

#[test]
fn hard_cases_stay_finite_unit_and_in_range() {
    for bad in [
        0.0f32,
        -0.0,
        -0.5,
        f32::NAN,
        f32::INFINITY,
        f32::NEG_INFINITY,
    ] {
        assert!(
            Ggx::new(bad).is_none(),
            "α = {bad}: expected no roughness, got α = {:?}",
            Ggx::new(bad).map(|g| g.alpha())
        );
    }
    assert_eq!(
        Ggx::new(0.25).map(|g| g.alpha()),
        Some(0.25),
        "the α of a roughness of 0.25"
    );
    let corners = [0.0f32, 0.5, ONE_MINUS_EPSILON];
    let xis: Vec<Vec2> = corners
        .iter()
        .flat_map(|&x| corners.iter().map(move |&y| Vec2::new(x, y)))
        .collect();
    let grazing = [
        Vec3::new(1.0, 0.0, 1e-6).normalize(),
        Vec3::new(0.0, -1.0, 1e-6).normalize(),
        Vec3::new(0.6, 0.8, 0.0),
        Vec3::new(0.6, 0.8, -0.0),
        Vec3::Z,
        outgoing(60.0),
    ];
    // The test's own extremes, and beyond them what f32 allows.
    for alpha in [1e-4f32, 0.5, 1.0, 2.0, 1e-30, 1e30] {
        let g = ggx(alpha);
        for &wo in &grazing {
            for v in [g.distribution(wo), g.lambda(wo), g.masking(wo)] {
                assert!(
                    v.is_finite() && v >= 0.0,
                    "α = {alpha}, {wo}: expected D, Λ and G1 finite and non-negative, got {v}"
                );
            }
            for &wi in &grazing {
                let f = g.reflected_cosine(wo, wi);
                let g2 = g.masking_shadowing(wo, wi);
                assert!(
                    f.is_finite() && f >= 0.0,
                    "α = {alpha}, {wo} → {wi}: expected a finite non-negative reflected cosine, \
                     got {f}"
                );
                assert!(
                    (0.0..=1.0).contains(&g2),
                    "α = {alpha}, {wo} → {wi}: expected G2 in [0, 1], got {g2}"
                );
            }
            for &xi in &xis {
                let h = g.sample_visible_normal(wo, xi);
                assert!(
                    h.is_finite() && h.z >= 0.0 && (h.length() - 1.0).abs() < 1e-6,
                    "α = {alpha}, {wo}, ξ {xi}: expected a finite unit normal (length 1 ± 1e-6) \
                     above the surface, got {h} of length {}",
                    h.length()
                );
                match g.sample_reflection(wo, xi) {
                    Some((wi, w)) => {
                        assert!(
                            wo.z > 0.0,
                            "α = {alpha}, ξ {xi}: expected no sample for wo = {wo} in or below \
                             the surface, got {wi} with weight {w}"
                        );
                        assert!(
                            wi.is_finite() && wi.z > 0.0 && (wi.length() - 1.0).abs() < 1e-6,
                            "α = {alpha}, {wo}, ξ {xi}: expected a finite unit direction (length \
                             1 ± 1e-6) above the surface, got {wi} of length {}",
                            wi.length()
                        );
                        assert!(
                            (0.0..=1.0).contains(&w),
                            "α = {alpha}, {wo}, ξ {xi}: expected a weight in [0, 1], got {w}"
                        );
                    }
                    // A near-mirror reflects every wo that is not grazing.
                    None => assert!(
                        wo.z <= 0.0 || alpha > 1e-4 || wo.z < 1e-3,
                        "α = {alpha}, {wo}, ξ {xi}: expected a sample of a near-mirror for a wo \
                         that is not grazing, got none"
                    ),
                }
            }
        }
    }
    // At z = 1e-6 a nearly smooth surface still reflects, close to the mirror direction
    // (−1, 0, 1e-6): the microfacet normals tilt by a few α, so wi rises by a few 2α at most;
    // and the weight is the G2/G1 of the directions it returns.
    let (g, wo) = (ggx(1e-4), grazing[0]);
    let (wi, w) = g
        .sample_reflection(wo, Vec2::splat(0.5))
        .expect("the mirror direction is above the surface");
    assert!(
        wi.z > 0.0 && (wi - Vec3::new(-wo.x, -wo.y, wo.z)).length() < 1e-3,
        "expected a direction above the surface within 1e-3 of the mirror direction {}, got {wi} \
         at {:.1e}",
        Vec3::new(-wo.x, -wo.y, wo.z),
        (wi - Vec3::new(-wo.x, -wo.y, wo.z)).length()
    );
    let ratio = g.masking_shadowing(wo, wi) / g.masking(wo);
    assert!(
        (w - ratio).abs() < 1e-5,
        "expected the weight G2/G1 = {ratio} ± 1e-5, got {w}"
    );
}

#[test]
fn sampling_about_a_tilted_normal_is_the_local_sampling_rotated() {
    let g = ggx(0.4);
    let normal = Vec3::new(0.3, -0.5, 0.8).normalize();
    let (s, t) = normal.any_orthonormal_pair();
    let to_world = |v: Vec3| v.x * s + v.y * t + v.z * normal;
    let mut rng = stream_rng(500, &[0]);
    let (mut some, mut none) = (0, 0);
    for _ in 0..20_000 {
        let local_wo = direction(rng.unit_f64().acos(), TAU * rng.unit_f64());
        let (wo, xi) = (to_world(local_wo).normalize(), rng.unit_pair());
        let local = g.sample_reflection(Vec3::new(wo.dot(s), wo.dot(t), wo.dot(normal)), xi);
        match (sample_reflection_about(&g, normal, wo, xi), local) {
            (Some((wi, w)), Some((local_wi, local_w))) => {
                some += 1;
                assert!(
                    (wi - to_world(local_wi)).length() < 1e-6 && w == local_w,
                    "{wo}, ξ {xi}: expected the local sample rotated, {} (± 1e-6) with weight \
                     {local_w}, got {wi} with weight {w}",
                    to_world(local_wi)
                );
                assert!(
                    wi.dot(normal) > 0.0 && (wi.length() - 1.0).abs() < 1e-5,
                    "{wo}, ξ {xi}: expected a unit direction (length 1 ± 1e-5) above the tilted \
                     surface, got {wi}, cos {} and length {}",
                    wi.dot(normal),
                    wi.length()
                );
            }
            (None, None) => none += 1,
            (world, local) => panic!(
                "{wo}, ξ {xi}: expected a sample from both or from neither, got world {world:?}, \
                 local {local:?}"
            ),
        }
    }
    assert!(
        some > 0 && none > 0,
        "expected some samples and some below the surface, got {some} samples and {none} below"
    );
    // From the wrong side of the surface, nothing.
    assert!(
        sample_reflection_about(&g, normal, -normal, Vec2::splat(0.3)).is_none(),
        "from the wrong side: expected no sample, got {:?}",
        sample_reflection_about(&g, normal, -normal, Vec2::splat(0.3))
    );
}
