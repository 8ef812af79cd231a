//! The box filter: weight 1 over a square. With radius 1/2 it is the lecture's plain average
//! `L = Σ L(ξ_i) / n`, and a pixel's value is the mean of its own samples.

use drt_common::render::Filter;
use glam::Vec2;

use super::FilterIntegral;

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

    // ANCHOR: evaluate
    fn evaluate(&self, offset: Vec2) -> f32 {
        // SOLUTION: 1 inside the square |x| ≤ r_x, |y| ≤ r_y (compare offset.abs() with
        // self.radius, both axes), 0 outside.
        if offset.abs().cmple(self.radius).all() {
            1.0
        } else {
            0.0
        }
        // END SOLUTION
    }
    // ANCHOR_END: evaluate
}

impl FilterIntegral for BoxFilter {
    fn integral(&self) -> f64 {
        4.0 * f64::from(self.radius.x) * f64::from(self.radius.y)
    }
}
