//! The weight a sample has in the pixels around it.

use glam::Vec2;

/// A pixel reconstruction filter `f(x, y)`: the weight of a sample at `offset` (in pixels) from a
/// pixel's centre in the lecture's weighted average `L = Σ f·L / Σ f`.
///
/// A filter is zero outside `[−radius, radius]²`; the renderer adds each sample to every pixel
/// whose centre lies within that square. Weights may be negative (Mitchell–Netravali, Lanczos).
pub trait Filter: Sync {
    /// The half-width of the filter's support in pixels, per axis (`0.5` for a box over one
    /// pixel).
    fn radius(&self) -> Vec2;

    /// The weight of a sample at `offset` from the pixel centre; zero outside the radius.
    fn evaluate(&self, offset: Vec2) -> f32;
}
