//! The box filter: weight 1 over a square. With radius 1/2 it is the lecture's plain average
//! `L = Σ L(ξ_i) / n`, and a pixel's value is the mean of its own samples.

use drt_common::render::Filter;
use glam::Vec2;

use super::{FilterIntegral, Separable, product_of_axes};

/// Weight 1 for `|x| ≤ r_x` and `|y| ≤ r_y`, 0 beyond.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxFilter {
    radius: Vec2,
}

impl BoxFilter {
    /// The box of half-width `radius` per axis (both positive).
    #[must_use]
    pub fn new(radius: Vec2) -> Self {
        Self { radius }
    }
}

impl Default for BoxFilter {
    /// The box over exactly one pixel, radius 1/2.
    fn default() -> Self {
        Self::new(Vec2::splat(0.5))
    }
}

impl Filter for BoxFilter {
    fn radius(&self) -> Vec2 {
        self.radius
    }

    fn evaluate(&self, offset: Vec2) -> f32 {
        product_of_axes(self, offset)
    }
}

impl Separable for BoxFilter {
    // ANCHOR: evaluate
    fn axis_weights(&self, offset: Vec2) -> Vec2 {
        // SOLUTION: the box filter: weight 1 within the radius on each axis, 0 beyond
        // f(x) = 1 for |x| ≤ r, else 0, per axis; at r = ½ the tests want 0.49 in, 0.51 out.
        // DETAIL: per axis, 1 where |x| ≤ r (compare offset.abs() with self.radius) and 0
        // beyond: Vec2::select picks per component.
        Vec2::select(offset.abs().cmple(self.radius), Vec2::ONE, Vec2::ZERO)
        // END SOLUTION
    }
    // ANCHOR_END: evaluate

    fn has_negative_lobes(&self) -> bool {
        false
    }
}

impl FilterIntegral for BoxFilter {
    fn integral(&self) -> f64 {
        4.0 * f64::from(self.radius.x) * f64::from(self.radius.y)
    }
}
