//! The L2-star discrepancy of a point set in the unit square, by Warnock's formula (Warnock,
//! "Computational investigations of low-discrepancy point sets", 1972):
//!
//! `T² = 1/9 − (1/2N)·Σ_i (1 − x_i²)(1 − y_i²) + (1/N²)·Σ_i Σ_j (1 − max(x_i, x_j))(1 − max(y_i, y_j))`,
//!
//! the mean over all boxes `[0, x) × [0, y)` of the squared difference between the fraction of
//! points inside and the box's area. For N independent uniform points its expectation is
//! `E[T²] = (1/4 − 1/9)/N = 5/(36N)`: random points improve as `1/√N`, no faster.

// ANCHOR: warnock
/// The L2-star discrepancy `T` of `points` in `[0, 1)²` (the square root of Warnock's `T²`);
/// `O(N²)` time. Zero points give `1/3`, the discrepancy of the empty set.
#[must_use]
pub fn l2_star_discrepancy(points: &[[f64; 2]]) -> f64 {
    // SOLUTION: Warnock's formula: T² as a sum over the points and a sum over pairs, then T = √T²
    // T² as in the module docs; the pair sum takes all ordered pairs, each point with itself too.
    // No points give 1/3; rounding can push T² below 0. The tests check against exact integration.
    // DETAIL: T² = 1/9 − (1/2N) Σ_i (1 − x_i²)(1 − y_i²) + (1/N²) Σ_i Σ_j (1 − max x)(1 − max y),
    // the double sum over ALL ordered pairs, i = j included. Guard N = 0 (T² = 1/9) and clamp
    // T² at zero before the square root (rounding can make it slightly negative).
    if points.is_empty() {
        return 1.0 / 3.0;
    }
    let n = points.len() as f64;
    let single: f64 = points
        .iter()
        .map(|p| (1.0 - p[0] * p[0]) * (1.0 - p[1] * p[1]))
        .sum();
    let mut double = 0.0;
    for (i, p) in points.iter().enumerate() {
        double += (1.0 - p[0]) * (1.0 - p[1]);
        for q in &points[i + 1..] {
            double += 2.0 * (1.0 - p[0].max(q[0])) * (1.0 - p[1].max(q[1]));
        }
    }
    let squared = 1.0 / 9.0 - single / (2.0 * n) + double / (n * n);
    squared.max(0.0).sqrt()
    // END SOLUTION
}
// ANCHOR_END: warnock

/// The root-mean-square L2-star discrepancy of `n` independent uniform points, `√(5/(36n))`:
/// the guide line that a pseudo-random generator should follow.
#[must_use]
pub fn random_l2_star_discrepancy(n: usize) -> f64 {
    (5.0 / (36.0 * n as f64)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::Mt19937;
    use drt_common::rng::UnitInterval;

    /// `∫∫ (count(x, y)/N − xy)² dx dy` integrated exactly: the count is constant on the cells
    /// between the points' coordinates, where the integrand is a polynomial.
    fn exact_l2_star(points: &[[f64; 2]]) -> f64 {
        let n = points.len() as f64;
        let mut xs: Vec<f64> = points.iter().map(|p| p[0]).chain([0.0, 1.0]).collect();
        let mut ys: Vec<f64> = points.iter().map(|p| p[1]).chain([0.0, 1.0]).collect();
        xs.sort_by(f64::total_cmp);
        ys.sort_by(f64::total_cmp);
        let mut total = 0.0;
        for x in xs.windows(2) {
            for y in ys.windows(2) {
                let (a, b, c, d) = (x[0], x[1], y[0], y[1]);
                let inside = points.iter().filter(|p| p[0] <= a && p[1] <= c).count();
                let q = inside as f64 / n;
                total += q * q * (b - a) * (d - c)
                    - 2.0 * q * (b * b - a * a) / 2.0 * (d * d - c * c) / 2.0
                    + (b.powi(3) - a.powi(3)) / 3.0 * (d.powi(3) - c.powi(3)) / 3.0;
            }
        }
        total.sqrt()
    }

    #[test]
    fn warnock_matches_exact_integration() {
        let mut rng = Mt19937::new(7);
        for n in [1, 2, 5, 17] {
            let points: Vec<[f64; 2]> = (0..n).map(|_| [rng.unit_f64(), rng.unit_f64()]).collect();
            let (warnock, exact) = (l2_star_discrepancy(&points), exact_l2_star(&points));
            assert!(
                (warnock - exact).abs() < 1e-12,
                "n = {n}: Warnock's formula: expected {exact} (exact integration) ± 1e-12, got \
                 {warnock}"
            );
        }
    }

    #[test]
    fn a_point_at_the_origin_has_the_closed_form() {
        // One point at 0 lies in every box: T² = ∫∫ (1 − xy)² = 1 − 1/2 + 1/9.
        let t = l2_star_discrepancy(&[[0.0, 0.0]]);
        assert!(
            (t - (1.0 - 0.5 + 1.0 / 9.0_f64).sqrt()).abs() < 1e-15,
            "one point at the origin: expected T = √(1 − 1/2 + 1/9) = {} ± 1e-15, got {t}",
            (1.0 - 0.5 + 1.0 / 9.0_f64).sqrt()
        );
        assert!(
            (l2_star_discrepancy(&[]) - 1.0 / 3.0).abs() < 1e-15,
            "no points: expected T = 1/3 ± 1e-15, got {}",
            l2_star_discrepancy(&[])
        );
    }

    #[test]
    fn mersenne_twister_pairs_are_no_worse_than_random_points() {
        // Markov's inequality: P(T² ≥ 100·E[T²]) ≤ 1/100, so at α = 0.01 a generator whose pairs
        // behave like random points passes T < 10·√E[T²].
        let mut rng = Mt19937::new(Mt19937::DEFAULT_SEED);
        let points: Vec<[f64; 2]> = (0..4096)
            .map(|_| [rng.unit_f64(), rng.unit_f64()])
            .collect();
        let t = l2_star_discrepancy(&points);
        assert!(
            t < 10.0 * random_l2_star_discrepancy(4096),
            "4096 MT19937 pairs: expected T below {:.5} (10 × the RMS of random points, α = 0.01), \
             got {t:.5}",
            10.0 * random_l2_star_discrepancy(4096)
        );
    }
}
