//! Multiple importance sampling (Veach and Guibas, "Optimally Combining Sampling Techniques for
//! Monte Carlo Rendering", SIGGRAPH 1995): the light arriving at a surface from a light source
//! can be found by two strategies, a point drawn on the light and a direction drawn from the
//! surface's lobe. Each alone is poor somewhere: the light's point where the lobe is narrow (a
//! glossy metal under a large light), the lobe's direction where the light is small. Weighing
//! every sample by `w_s(x) = (n_s p_s(x))^β / Σ_t (n_t p_t(x))^β`, over the strategies `t` that
//! could have drawn the same path `x`, `n_t` samples each, keeps the sum unbiased — the weights
//! of any `x` sum to 1 — and gives each path mostly to the strategy that draws it best.
//!
//! β = 2 is Veach's power heuristic; β = 1 would be the balance heuristic. A delta light is
//! found by its light sample alone, and a delta lobe by its own ray alone: no other strategy can
//! draw their paths, so their weight is 1 and they are never weighed here.

// ANCHOR: power_heuristic
/// The power heuristic's weight (β = 2) of a sample drawn by the strategy that takes `n_f`
/// samples of density `f_density`, against one that takes `n_g` of density `g_density` and
/// could have drawn the same direction: `(n_f·f)² / ((n_f·f)² + (n_g·g)²)`, in `[0, 1]`.
///
/// 1 when `g` could not have drawn it (`g_density = 0`) and 0 when `f` could not; 0 when
/// neither could. Never NaN, even when a density is infinite or the squares overflow.
#[must_use]
pub fn power_heuristic(n_f: u32, f_density: f32, n_g: u32, g_density: f32) -> f32 {
    // SOLUTION: the power heuristic (β = 2): (n_f·f)² / ((n_f·f)² + (n_g·g)²)
    // Weighed in f64, so that neither square overflows nor underflows, and an infinite density
    // (a light seen exactly edge-on) gives the other strategy 0, never NaN.
    // DETAIL: f = n_f·f_density and g = n_g·g_density as f64; f² / (f² + g²), with 0 when both are
    // 0 and 1 when f is infinite (∞/∞ is NaN).
    let f = f64::from(n_f) * f64::from(f_density);
    let g = f64::from(n_g) * f64::from(g_density);
    if f.is_infinite() {
        return 1.0;
    }
    let (f2, g2) = (f * f, g * g);
    if f2 + g2 > 0.0 {
        (f2 / (f2 + g2)) as f32
    } else {
        0.0
    }
    // END SOLUTION
}
// ANCHOR_END: power_heuristic

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_of_the_two_strategies_sum_to_one() {
        for (f, g) in [
            (1.0, 1.0),
            (0.3, 7.0),
            (1e-30, 1e30),
            (1e30, 1e-30),
            (5.0, 0.0),
        ] {
            let sum = power_heuristic(1, f, 4, g) + power_heuristic(4, g, 1, f);
            assert!((sum - 1.0).abs() <= 2.0 * f32::EPSILON, "{f}, {g}: {sum}");
        }
    }

    #[test]
    fn a_strategy_that_cannot_draw_the_path_gets_nothing() {
        assert_eq!(power_heuristic(1, 0.0, 1, 3.0), 0.0, "f cannot draw it");
        assert_eq!(power_heuristic(1, 3.0, 1, 0.0), 1.0, "g cannot draw it");
        assert_eq!(power_heuristic(1, 0.0, 1, 0.0), 0.0, "neither can");
        assert_eq!(power_heuristic(1, f32::INFINITY, 1, 3.0), 1.0, "f infinite");
        assert_eq!(power_heuristic(1, 3.0, 1, f32::INFINITY), 0.0, "g infinite");
    }

    #[test]
    fn equal_densities_share_by_the_square_of_the_counts() {
        // (4·1)² / ((4·1)² + (1·1)²) = 16/17.
        assert!((power_heuristic(4, 1.0, 1, 1.0) - 16.0 / 17.0).abs() <= f32::EPSILON);
    }
}
