//! Summary figures of a set of estimates.

/// The arithmetic mean; NaN for no values.
#[must_use]
pub fn mean(values: &[f64]) -> f64 {
    values.iter().sum::<f64>() / values.len() as f64
}

/// The unbiased sample variance (divides by n − 1); NaN for fewer than two values.
#[must_use]
pub fn variance(values: &[f64]) -> f64 {
    if values.len() < 2 {
        return f64::NAN;
    }
    let m = mean(values);
    values.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (values.len() - 1) as f64
}

/// Root-mean-square error of `estimates` against the exact value; NaN for no estimates.
#[must_use]
pub fn rmse(estimates: &[f64], exact: f64) -> f64 {
    let mse = estimates
        .iter()
        .map(|e| (e - exact) * (e - exact))
        .sum::<f64>()
        / estimates.len() as f64;
    mse.sqrt()
}

/// Monte Carlo efficiency `1 / (MSE × seconds)` (pbrt): higher is better. Infinite when the
/// estimate is exact or takes no measurable time.
#[must_use]
pub fn efficiency(mse: f64, seconds: f64) -> f64 {
    1.0 / (mse * seconds)
}

/// The least-squares slope of `log y` against `log x` over the points with positive coordinates;
/// `None` with fewer than two such points or when all x are equal.
///
/// RMSE against sample count has slope −1/2 for an unbiased Monte Carlo estimator and about −3/4
/// for jittered sampling of an edge; a slope near 0 at large n is an error floor (bias).
#[must_use]
pub fn log_log_slope(points: &[(f64, f64)]) -> Option<f64> {
    let logs: Vec<(f64, f64)> = points
        .iter()
        .filter(|(x, y)| *x > 0.0 && *y > 0.0)
        .map(|(x, y)| (x.ln(), y.ln()))
        .collect();
    if logs.len() < 2 {
        return None;
    }
    let n = logs.len() as f64;
    let mx = logs.iter().map(|p| p.0).sum::<f64>() / n;
    let my = logs.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = logs.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = logs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summary_of_known_values() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(mean(&v), 2.5);
        assert!((variance(&v) - 5.0 / 3.0).abs() < 1e-15);
        assert!((rmse(&v, 2.5) - 1.25_f64.sqrt()).abs() < 1e-15);
        assert_eq!(rmse(&[3.0, 3.0], 3.0), 0.0);
    }

    #[test]
    fn efficiency_halves_when_time_doubles() {
        assert_eq!(efficiency(0.01, 2.0), efficiency(0.01, 1.0) / 2.0);
        assert!(efficiency(0.0, 1.0).is_infinite());
    }

    #[test]
    fn slope_of_inverse_square_root_is_minus_half() {
        let pts: Vec<(f64, f64)> = [1.0, 10.0, 100.0, 1000.0]
            .iter()
            .map(|&n: &f64| (n, 3.0 / n.sqrt()))
            .collect();
        assert!((log_log_slope(&pts).unwrap() + 0.5).abs() < 1e-12);
        assert_eq!(log_log_slope(&[(1.0, 1.0)]), None);
        assert_eq!(log_log_slope(&[(2.0, 1.0), (2.0, 3.0)]), None);
    }
}
