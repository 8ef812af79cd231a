//! The speed-against-error experiment shows what the lecture predicts: the uniform samplers'
//! RMSE falls as n^(−1/2), the naive disc's stops at its bias π/6.

use std::f64::consts::PI;

use ch02_sampling::experiment::{NAIVE_DISC_EXPECTATION, Plan, Strategy, description, measure};
use drt_common::cli::Progress;
use drt_common::experiment::Measurement;
use drt_common::stats::log_log_slope;

/// A smaller plan than the report's, to keep the test fast: 32 seeds, n = 2⁴ … 2¹².
fn plan() -> Plan {
    Plan {
        seed: 2,
        repetitions: 32,
        exponents: 4..=12,
    }
}

fn rows_of(rows: &[Measurement], strategy: Strategy) -> Vec<&Measurement> {
    rows.iter()
        .filter(|m| m.strategy == strategy.shape().name())
        .collect()
}

#[test]
fn naive_disc_error_floors_at_its_bias_while_uniform_discs_converge() {
    let plan = plan();
    let rows = measure(&plan, &Progress::hidden());
    assert_eq!(
        rows.len(),
        Strategy::ALL.len() * 9,
        "rows: one per strategy and sample count"
    );
    assert!(
        rows.iter().all(|m| m.seconds > 0.0 && m.rmse.is_finite()),
        "expected every row to have a positive time and a finite RMSE, got {:?}",
        rows.iter()
            .find(|m| !(m.seconds > 0.0 && m.rmse.is_finite()))
    );

    let bias = (NAIVE_DISC_EXPECTATION - PI / 2.0).abs();
    let largest = |s: Strategy| *rows_of(&rows, s).last().expect("rows for every strategy");
    let naive = largest(Strategy::DiscNaive);
    // MSE = bias² + Var/n with Var = π²·Var(ξ²) = π²·4/45; over 32 seeds the measured RMSE
    // lies within a few tenths of a percent of it, so 3 % is a wide margin.
    let predicted = (bias * bias + PI * PI * 4.0 / 45.0 / naive.n as f64).sqrt();
    assert!(
        (naive.rmse / predicted - 1.0).abs() < 0.03,
        "naive disc RMSE at n = {}: expected {predicted:.5} ± 3 %, got {:.5}",
        naive.n,
        naive.rmse
    );
    assert!(
        naive.rmse > bias / 2.0,
        "naive disc RMSE at n = {}: expected above half its bias, {:.5}, got {:.5}",
        naive.n,
        bias / 2.0,
        naive.rmse
    );

    for s in [Strategy::DiscUniform, Strategy::DiscConcentric] {
        let m = largest(s);
        // σ = π·√Var(r²) = π/√12 for r² uniform; an RMSE over 32 seeds has a relative spread
        // of about 1/√64 = 12.5 %, so ±50 % is four of them.
        let predicted = PI / 12f64.sqrt() / (m.n as f64).sqrt();
        assert!(
            (m.rmse / predicted - 1.0).abs() < 0.5,
            "{s:?}: RMSE at n = {}: expected {predicted:.5} ± 50 %, got {:.5}",
            m.n,
            m.rmse
        );
        assert!(
            m.rmse < bias / 20.0,
            "{s:?}: RMSE at n = {}: expected below 1/20 of the naive disc's bias, {:.5}, got {:.5}",
            m.n,
            bias / 20.0,
            m.rmse
        );
    }
}

#[test]
fn unbiased_strategies_fall_as_inverse_square_root_and_the_naive_one_is_flat() {
    let rows = measure(&plan(), &Progress::hidden());
    let slope = |s: Strategy| {
        let points: Vec<(f64, f64)> = rows_of(&rows, s)
            .iter()
            .map(|m| (m.n as f64, m.rmse))
            .collect();
        log_log_slope(&points).expect("nine sample counts")
    };
    // Each RMSE has a relative spread of about 12.5 %; over nine counts 2⁴ … 2¹² the fitted
    // slope's standard error is about 0.125/√(Σ(ln n − mean)²) ≈ 0.03, so ±0.15 is five of them.
    for s in [
        Strategy::Parallelogram,
        Strategy::Triangle,
        Strategy::DiscUniform,
        Strategy::DiscConcentric,
    ] {
        let k = slope(s);
        assert!(
            (k + 0.5).abs() < 0.15,
            "{s:?}: log-log slope of RMSE against n: expected −0.5 ± 0.15, got {k:.3}"
        );
    }
    let k = slope(Strategy::DiscNaive);
    assert!(
        k > -0.1,
        "naive disc: log-log slope of RMSE against n: expected above −0.1 (a floor), got {k:.3}"
    );
}

#[test]
fn description_names_the_integral_and_the_seeds() {
    let text = description(&plan());
    for needle in ["x² + y²", "π/2", "π/3", "32 independent seeds", "2^12"] {
        assert!(
            text.contains(needle),
            "description: expected it to contain {needle:?}, got: {text}"
        );
    }
}

/// The indicator of a shape in the plane.
type Region = fn(f64, f64) -> bool;

#[test]
fn exact_integrals_match_a_fine_midpoint_rule() {
    // An independent check of the closed forms 6, 4/3 and π/2: integrate x² + y² over the
    // indicator of each shape on a 2000 × 2000 grid of its bounding box.
    let inside: [(Strategy, [f64; 4], Region); 3] = [
        (Strategy::Parallelogram, [0.0, 3.0, 0.0, 1.0], |x, y| {
            y <= x && x <= 2.0 + y
        }),
        (Strategy::Triangle, [0.0, 2.0, 0.0, 1.0], |x, y| {
            y <= x && y <= 2.0 - x
        }),
        (Strategy::DiscUniform, [-1.0, 1.0, -1.0, 1.0], |x, y| {
            x * x + y * y <= 1.0
        }),
    ];
    let k = 2000;
    for (strategy, [x0, x1, y0, y1], contains) in inside {
        let (w, h) = ((x1 - x0) / k as f64, (y1 - y0) / k as f64);
        let mut sum = 0.0;
        for j in 0..k {
            for i in 0..k {
                let (x, y) = (x0 + (i as f64 + 0.5) * w, y0 + (j as f64 + 0.5) * h);
                if contains(x, y) {
                    sum += (x * x + y * y) * w * h;
                }
            }
        }
        // The grid cuts the boundary: the error is about perimeter × cell size × max f.
        assert!(
            (sum - strategy.exact()).abs() < 0.01,
            "{strategy:?}: ∫ x² + y² dA by the midpoint rule: expected the closed form {} ± 0.01, \
             got {sum}",
            strategy.exact()
        );
    }
}
