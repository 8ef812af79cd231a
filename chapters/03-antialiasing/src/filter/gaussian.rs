//! The truncated Gaussian: `g(x) = exp(−x²/2σ²) − exp(−r²/2σ²)` per axis, lowered by its value
//! at the radius so that it reaches 0 there instead of stopping with a jump (pbrt-v4).

use drt_common::render::Filter;
use glam::Vec2;

use super::{FilterIntegral, Separable, product_of_axes};

/// The separable truncated Gaussian of standard deviation `sigma` and half-width `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gaussian {
    radius: Vec2,
    sigma: f32,
    /// `exp(−r²/2σ²)` per axis, the value the curve is lowered by.
    floor: Vec2,
}

impl Gaussian {
    /// The Gaussian of standard deviation `sigma` truncated at `radius` (all positive).
    #[must_use]
    pub fn new(radius: Vec2, sigma: f32) -> Self {
        let floor = Vec2::new(gaussian(radius.x, sigma), gaussian(radius.y, sigma));
        Self {
            radius,
            sigma,
            floor,
        }
    }

    /// Its standard deviation σ.
    #[must_use]
    pub fn sigma(&self) -> f32 {
        self.sigma
    }
}

impl Default for Gaussian {
    /// σ = 1/2, radius 3/2 (three standard deviations), pbrt-v4's default.
    fn default() -> Self {
        Self::new(Vec2::splat(1.5), 0.5)
    }
}

/// `exp(−x²/2σ²)`, unnormalised.
#[must_use]
fn gaussian(x: f32, sigma: f32) -> f32 {
    (-x * x / (2.0 * sigma * sigma)).exp()
}

impl Filter for Gaussian {
    fn radius(&self) -> Vec2 {
        self.radius
    }

    fn evaluate(&self, offset: Vec2) -> f32 {
        product_of_axes(self, offset)
    }
}

impl Separable for Gaussian {
    fn axis_weights(&self, offset: Vec2) -> Vec2 {
        // SOLUTION: the truncated Gaussian: lowered by its value at the radius, to end at 0
        // f(x) = exp(−x²/2σ²) − exp(−r²/2σ²) per axis, and never below 0 past r.
        // The tests check exactly 0 past the radius and the value at one σ on one axis.
        // DETAIL: per axis, gaussian(x, self.sigma) − self.floor, clamped at 0 so that it is 0
        // past the radius.
        let g = Vec2::new(
            gaussian(offset.x, self.sigma),
            gaussian(offset.y, self.sigma),
        );
        (g - self.floor).max(Vec2::ZERO)
        // END SOLUTION
    }

    fn has_negative_lobes(&self) -> bool {
        false
    }
}

impl FilterIntegral for Gaussian {
    fn integral(&self) -> f64 {
        // ∫_{−r}^{r} (e^{−x²/2σ²} − e^{−r²/2σ²}) dx = σ√(2π)·erf(r/(σ√2)) − 2r·e^{−r²/2σ²}.
        let sigma = f64::from(self.sigma);
        let axis = |r: f32, floor: f32| {
            let r = f64::from(r);
            sigma * (2.0 * std::f64::consts::PI).sqrt() * erf(r / (sigma * 2f64.sqrt()))
                - 2.0 * r * f64::from(floor)
        };
        axis(self.radius.x, self.floor.x) * axis(self.radius.y, self.floor.y)
    }
}

/// The error function `erf(x) = (2/√π)·∫₀ˣ e^{−t²} dt`, by its Taylor series below |x| = 3 and
/// by the continued fraction of `erfc` above (both accurate to about 1e-13 in f64).
#[must_use]
pub fn erf(x: f64) -> f64 {
    let a = x.abs();
    let value = if a < 3.0 {
        // Σ (−1)ⁿ x^(2n+1) / (n!·(2n+1)), terms until they no longer matter.
        let (mut term, mut sum, mut n) = (a, a, 0.0_f64);
        while term.abs() > 1e-17 * sum.abs() {
            n += 1.0;
            term *= -a * a / n;
            sum += term / (2.0 * n + 1.0);
        }
        sum * 2.0 / std::f64::consts::PI.sqrt()
    } else {
        // erfc(a) = e^{−a²}/√π · 1/(a + (1/2)/(a + 1/(a + (3/2)/(a + …)))), evaluated backwards.
        let mut fraction = a;
        for k in (1..=60).rev() {
            fraction = a + f64::from(k) / 2.0 / fraction;
        }
        1.0 - (-a * a).exp() / std::f64::consts::PI.sqrt() / fraction
    };
    value.copysign(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn erf_matches_tabulated_values() {
        // Abramowitz & Stegun, table 7.1.
        for (x, expected) in [
            (0.0, 0.0),
            (0.5, 0.520_499_877_8),
            (1.0, 0.842_700_792_9),
            (2.0, 0.995_322_265_0),
            (3.5, 0.999_999_256_9),
        ] {
            assert!(
                (erf(x) - expected).abs() < 1e-9,
                "erf({x}): expected {expected} ± 1e-9, got {}",
                erf(x)
            );
            assert!(
                (erf(-x) + expected).abs() < 1e-9,
                "erf(−{x}): expected −{expected} ± 1e-9, got {}",
                erf(-x)
            );
        }
    }
}
