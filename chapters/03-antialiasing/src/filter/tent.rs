//! The tent filter: `f(x, y) = max(0, 1 − |x|/r_x)·max(0, 1 − |y|/r_y)`, the bilinear hat.

use drt_common::render::Filter;
use glam::Vec2;

use super::{FilterIntegral, Separable, product_of_axes};

/// The separable tent of half-width `radius`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tent {
    radius: Vec2,
}

impl Tent {
    /// The tent of half-width `radius` per axis (both positive).
    #[must_use]
    pub fn new(radius: Vec2) -> Self {
        Self { radius }
    }
}

impl Default for Tent {
    /// Radius 1: each sample reaches the centres of its pixel's neighbours, with weight 0 there.
    fn default() -> Self {
        Self::new(Vec2::ONE)
    }
}

impl Filter for Tent {
    fn radius(&self) -> Vec2 {
        self.radius
    }

    fn evaluate(&self, offset: Vec2) -> f32 {
        product_of_axes(self, offset)
    }
}

impl Separable for Tent {
    fn axis_weights(&self, offset: Vec2) -> Vec2 {
        // SOLUTION: the tent filter: a hat on each axis, 1 at the centre and 0 at the radius
        // f(x) = max(0, 1 − |x|/r) per axis; the tests want exactly 0 past r, never negative,
        // and f = 0.5·0.75 at (0.5, 0.25) for r = 1.
        // DETAIL: the 1-D hat max(0, 1 − |x|/r) on both axes at once: (Vec2::ONE −
        // offset.abs() / self.radius).max(Vec2::ZERO).
        (Vec2::ONE - offset.abs() / self.radius).max(Vec2::ZERO)
        // END SOLUTION
    }

    fn has_negative_lobes(&self) -> bool {
        false
    }
}

impl FilterIntegral for Tent {
    fn integral(&self) -> f64 {
        f64::from(self.radius.x) * f64::from(self.radius.y)
    }
}
