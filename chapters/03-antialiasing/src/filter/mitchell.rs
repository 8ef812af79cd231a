//! Mitchell and Netravali's cubic filter (SIGGRAPH 1988), a family of piecewise cubics with
//! parameters B and C; B = C = 1/3 is the authors' recommended compromise between blurring,
//! ringing and anisotropy. Its negative lobes between 1 and 2 sharpen edges.

use drt_common::render::Filter;
use glam::Vec2;

use super::{FilterIntegral, Separable, product_of_axes};

/// The separable Mitchell–Netravali filter, radius 2 pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mitchell {
    b: f32,
    c: f32,
}

impl Mitchell {
    /// The filter with parameters `b` and `c` (the paper's B and C).
    #[must_use]
    pub fn new(b: f32, c: f32) -> Self {
        Self { b, c }
    }

    // ANCHOR: kernel
    /// The published 1-D polynomial `k(x)` (Mitchell & Netravali 1988, eq. 8), zero for |x| ≥ 2:
    ///
    /// ```text
    /// 6·k(x) = (12 − 9B − 6C)|x|³ + (−18 + 12B + 6C)|x|² + (6 − 2B)               |x| < 1
    /// 6·k(x) = (−B − 6C)|x|³ + (6B + 30C)|x|² + (−12B − 48C)|x| + (8B + 24C)      1 ≤ |x| < 2
    /// ```
    #[must_use]
    pub fn kernel(&self, x: f32) -> f32 {
        // SOLUTION: Mitchell–Netravali: two cubic pieces in |x|, meeting at 1, zero from 2 on
        // k(x) as in the doc comment above, the paper's eq. 8 divided by 6; it is even in x.
        // The tests check k(0) = 8/9, k(1) = 1/18 from both sides, k(1.5) = −5/144 and k(2) = 0.
        // DETAIL: the two cubics above in |x|, each divided by 6, and 0 from |x| = 2 on.
        let (b, c) = (self.b, self.c);
        let x = x.abs();
        let value = if x < 1.0 {
            (12.0 - 9.0 * b - 6.0 * c) * x * x * x
                + (-18.0 + 12.0 * b + 6.0 * c) * x * x
                + (6.0 - 2.0 * b)
        } else if x < 2.0 {
            (-b - 6.0 * c) * x * x * x
                + (6.0 * b + 30.0 * c) * x * x
                + (-12.0 * b - 48.0 * c) * x
                + (8.0 * b + 24.0 * c)
        } else {
            0.0
        };
        value / 6.0
        // END SOLUTION
    }
    // ANCHOR_END: kernel
}

impl Default for Mitchell {
    /// B = C = 1/3.
    fn default() -> Self {
        Self::new(1.0 / 3.0, 1.0 / 3.0)
    }
}

impl Filter for Mitchell {
    fn radius(&self) -> Vec2 {
        Vec2::splat(2.0)
    }

    fn evaluate(&self, offset: Vec2) -> f32 {
        product_of_axes(self, offset)
    }
}

impl Separable for Mitchell {
    fn axis_weights(&self, offset: Vec2) -> Vec2 {
        Vec2::new(self.kernel(offset.x), self.kernel(offset.y))
    }

    fn has_negative_lobes(&self) -> bool {
        true
    }
}

impl FilterIntegral for Mitchell {
    /// 1 for every B and C: the cubics sum to 1 over the integer shifts, so each axis integrates
    /// to 1 (the paper's condition for reproducing a constant).
    fn integral(&self) -> f64 {
        1.0
    }
}
