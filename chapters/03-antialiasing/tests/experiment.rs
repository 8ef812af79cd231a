//! The accuracy experiment: the renders converge to the exact coverage, and stratified offsets
//! beat uniform ones by a factor that the exact moments of both estimators guarantee.

use ch03_antialiasing::experiment::{
    Plan, edge_mse, edge_mse_moments, edge_reference, measure, render_seed,
};
use ch03_antialiasing::pattern::PatternName;
use drt_common::cli::Progress;
use drt_common::experiment::convergence_slope;
use glam::UVec2;

/// The one-sided normal quantile of α = 0.001: the measured MSE, a sum over hundreds of
/// independent pixels, lies beyond `mean ± Z·σ` with probability about 0.1 % on each side.
const Z: f64 = 3.09;

/// The pooled MSE of `repetitions` renders.
fn pooled_mse(pattern: PatternName, spp: u32, resolution: UVec2, repetitions: u64) -> f64 {
    let reference = edge_reference(resolution);
    (0..repetitions)
        .map(|rep| {
            let seed = render_seed(5, pattern, spp, rep);
            edge_mse(pattern, spp, seed, resolution, &reference).unwrap()
        })
        .sum::<f64>()
        / repetitions as f64
}

/// Asserts that stratified beats uniform at `spp` by at least the factor that holds unless
/// either MSE strays more than Z standard deviations (its exact ones) towards the other, and
/// returns (that guaranteed factor, the measured factor) in MSE.
fn stratified_beats_uniform(spp: u32, resolution: UVec2, repetitions: u64) -> (f64, f64) {
    let (mu_u, var_u) =
        edge_mse_moments(PatternName::Uniform, spp, resolution, repetitions).unwrap();
    let (mu_s, var_s) =
        edge_mse_moments(PatternName::Stratified, spp, resolution, repetitions).unwrap();
    let guaranteed = (mu_u - Z * var_u.sqrt()) / (mu_s + Z * var_s.sqrt());
    let uniform = pooled_mse(PatternName::Uniform, spp, resolution, repetitions);
    let stratified = pooled_mse(PatternName::Stratified, spp, resolution, repetitions);
    // Each measurement within its own band first: the moments describe the renders.
    assert!(
        (uniform - mu_u).abs() <= Z * var_u.sqrt(),
        "{spp} spp: uniform MSE: expected {mu_u:.4e} within {Z} standard deviations (± {:.4e}), \
         got {uniform:.4e}",
        Z * var_u.sqrt()
    );
    assert!(
        (stratified - mu_s).abs() <= Z * var_s.sqrt(),
        "{spp} spp: stratified MSE: expected {mu_s:.4e} within {Z} standard deviations (± \
         {:.4e}), got {stratified:.4e}",
        Z * var_s.sqrt()
    );
    let measured = uniform / stratified;
    assert!(
        measured >= guaranteed,
        "{spp} spp: MSE of uniform over stratified: expected at least the guaranteed \
         {guaranteed:.3}, got {measured:.3}"
    );
    (guaranteed, measured)
}

#[test]
fn stratified_beats_uniform_by_a_clear_factor_at_16_spp() {
    let (guaranteed, measured) = stratified_beats_uniform(16, UVec2::splat(64), 4);
    // The exact MSEs, c(1 − c)/n against Σ c_s(1 − c_s)/n² over the ~1.3·√n crossed strata,
    // differ by 4.0 here (about √n); the Z-bands leave a factor above 2 in MSE (1.4 in RMSE).
    assert!(
        guaranteed > 2.0,
        "16 spp: guaranteed MSE factor: expected above 2, got {guaranteed:.3}"
    );
    assert!(
        measured > 2.0,
        "16 spp: measured MSE factor: expected above 2, got {measured:.3}"
    );
}

#[test]
fn stratified_beats_uniform_by_a_growing_factor_at_256_spp() {
    // The exact MSEs differ by 16.0; the Z-bands leave more than 8 (2.8 in RMSE).
    let (guaranteed, measured) = stratified_beats_uniform(256, UVec2::splat(64), 4);
    assert!(
        guaranteed > 8.0,
        "256 spp: guaranteed MSE factor: expected above 8, got {guaranteed:.3}"
    );
    assert!(
        measured > 8.0,
        "256 spp: measured MSE factor: expected above 8, got {measured:.3}"
    );
}

#[test]
fn measured_slopes_are_those_of_the_theory() {
    let plan = Plan {
        seed: 7,
        repetitions: 2,
        size: 32,
        spps: vec![4, 16, 64, 256],
        filters: Vec::new(),
        ..Plan::default()
    };
    let rows = measure(&plan, &Progress::hidden()).unwrap();
    let slope = |name: &str| convergence_slope(&rows, name).unwrap();
    // Uniform: −1/2; stratified: −3/4; the centre never moves (bias, not noise).
    assert!(
        (slope("uniform") + 0.5).abs() < 0.15,
        "uniform: convergence slope: expected −0.5 ± 0.15, got {:.3}",
        slope("uniform")
    );
    assert!(
        slope("stratified") < -0.65,
        "stratified: convergence slope: expected below −0.65, got {:.3}",
        slope("stratified")
    );
    assert!(
        slope("center").abs() < 1e-9,
        "center: convergence slope: expected 0 ± 1e-9 (a bias, not noise), got {}",
        slope("center")
    );
    assert!(
        slope("halton") < -0.6,
        "halton: convergence slope: expected below −0.6, got {:.3}",
        slope("halton")
    );
    let centre = rows.iter().find(|m| m.strategy == "center").unwrap();
    assert!(
        centre.rmse > 0.05,
        "center: RMSE: expected above 0.05 (one ray per pixel leaves the edge aliased), got {}",
        centre.rmse
    );
}
