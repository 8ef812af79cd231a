//! Jittered sampling: the pixel cut into an `m × m` grid of strata, one uniform sample in each.
//!
//! Each stratum's sample is still uniform within it, so the estimate stays unbiased, but no
//! two samples can clump: for a pixel crossed by an edge only the `O(m)` strata that the edge
//! crosses contribute variance, and the error falls as `O(n^-3/4)` instead of `O(n^-1/2)` for
//! `n = m²` samples (Shirley 1991; Kollig & Keller 2002).

use drt_common::render::PixelPattern;
use drt_common::rng::{ONE_MINUS_EPSILON, StreamRng, UnitInterval};
use glam::{UVec2, Vec2};

use super::PatternError;

// ANCHOR: stratified
/// The offset of the sample in stratum `cell` (column, row) of an `m × m` grid, at `u` within
/// the stratum: `(cell + u) / m`, clamped below 1.
///
/// `cell` must lie in `[0, m)²` and `m ≥ 1`. The clamp matters: `(m − 1 + (1 − 2⁻²⁴)) / m` rounds
/// to exactly 1 in f32 for many `m`, which would put the sample in the next pixel.
#[must_use]
#[inline]
pub fn sample_stratified(cell: UVec2, m: u32, u: Vec2) -> Vec2 {
    // SOLUTION: jittered sampling: a uniform point inside stratum (i, j) of the m × m grid
    // Stratum (i, j) is [i/m, (i + 1)/m) × [j/m, (j + 1)/m); place ξ inside it, one sample each.
    // In f32, (m − 1 + ξ)/m can round to 1 for ξ next to 1: the tests want every offset below 1.
    // DETAIL: scale the stratum's corner plus u by 1/m, i.e. (cell.as_vec2() + u) / m, and
    // clamp each coordinate to ONE_MINUS_EPSILON: f32 rounding can reach 1.0 in the last stratum.
    ((cell.as_vec2() + u) / m as f32).min(Vec2::splat(ONE_MINUS_EPSILON))
    // END SOLUTION
}
// ANCHOR_END: stratified

/// `m²` samples per pixel, sample `i` in stratum `(i mod m, i div m)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stratified {
    side: u32,
}

impl Stratified {
    /// The jittered pattern with `spp = m²` samples per pixel.
    ///
    /// # Errors
    /// [`PatternError::NoSamples`] for 0, [`PatternError::NotSquare`] (naming the nearest
    /// squares) when `spp` is not a square.
    pub fn new(spp: u32) -> Result<Self, PatternError> {
        if spp == 0 {
            return Err(PatternError::NoSamples);
        }
        let side = spp.isqrt();
        if side * side != spp {
            return Err(PatternError::NotSquare {
                spp,
                below: side * side,
                above: (side + 1) * (side + 1),
            });
        }
        Ok(Self { side })
    }

    /// The grid's side `m`.
    #[must_use]
    pub fn side(&self) -> u32 {
        self.side
    }
}

impl PixelPattern for Stratified {
    fn samples_per_pixel(&self) -> u32 {
        self.side * self.side
    }

    fn offset(&self, _pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        let cell = UVec2::new(index % self.side, index / self.side);
        sample_stratified(cell, self.side, rng.unit_pair())
    }
}
