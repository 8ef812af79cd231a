//! The Lanczos filter: the ideal low-pass `sinc(x) = sin(πx)/(πx)` windowed by a sinc `τ` times
//! as wide, `f₁(x) = sinc(x)·sinc(x/τ)` for `|x| < τ` (Duchon 1979; pbrt-v4's
//! `LanczosSincFilter`). The sinc's lobes alternate in sign: the first negative one lies at
//! `1 < |x| < 2`.

use std::f32::consts::PI;

use drt_common::render::Filter;
use glam::Vec2;

use super::{FilterIntegral, Separable, product_of_axes};

/// The separable Lanczos filter with window width `tau` (also its radius).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lanczos {
    tau: f32,
}

impl Lanczos {
    /// The filter with `tau` lobes on each side (positive); its radius is `tau`.
    #[must_use]
    pub fn new(tau: f32) -> Self {
        Self { tau }
    }

    /// `sinc(x)·sinc(x/τ)` for `|x| < τ`, 0 beyond.
    #[must_use]
    pub fn kernel(&self, x: f32) -> f32 {
        // SOLUTION: Lanczos: the sinc windowed by a sinc τ times as wide, zero outside |x| < τ
        // f(x) = sinc(x)·sinc(x/τ) with sinc(x) = sin(πx)/(πx), whose value at 0 is the limit 1.
        // The tests check f(0) = 1, the zeros at x = 1 and 2, and exactly 0 past τ.
        // DETAIL: 0 for |x| ≥ τ; otherwise sinc(x)·sinc(x / self.tau) with the `sinc` helper,
        // which handles x = 0 (where sin(πx)/(πx) is 0/0 but the limit is 1).
        if x.abs() >= self.tau {
            0.0
        } else {
            sinc(x) * sinc(x / self.tau)
        }
        // END SOLUTION
    }
}

impl Default for Lanczos {
    /// τ = 3.
    fn default() -> Self {
        Self::new(3.0)
    }
}

/// `sin(πx)/(πx)`, and 1 near 0 (where 1 − (πx)²/6 is already exact in f32).
#[must_use]
fn sinc(x: f32) -> f32 {
    let px = PI * x;
    if px.abs() < 1e-4 { 1.0 } else { px.sin() / px }
}

impl Filter for Lanczos {
    fn radius(&self) -> Vec2 {
        Vec2::splat(self.tau)
    }

    fn evaluate(&self, offset: Vec2) -> f32 {
        product_of_axes(self, offset)
    }
}

impl Separable for Lanczos {
    fn axis_weights(&self, offset: Vec2) -> Vec2 {
        Vec2::new(self.kernel(offset.x), self.kernel(offset.y))
    }

    fn has_negative_lobes(&self) -> bool {
        true
    }
}

impl FilterIntegral for Lanczos {
    /// The square of the 1-D integral, which has no elementary closed form (it needs the sine
    /// integral): composite Simpson's rule over 2048 panels in f64, accurate to about 1e-12.
    fn integral(&self) -> f64 {
        let tau = f64::from(self.tau);
        let sinc = |x: f64| {
            let px = std::f64::consts::PI * x;
            if px.abs() < 1e-8 { 1.0 } else { px.sin() / px }
        };
        let f = |x: f64| sinc(x) * sinc(x / tau);
        let panels = 2048;
        let h = 2.0 * tau / f64::from(panels);
        let mut sum = f(-tau) + f(tau);
        for i in 1..panels {
            let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += weight * f(-tau + f64::from(i) * h);
        }
        let axis = sum * h / 3.0;
        axis * axis
    }
}
