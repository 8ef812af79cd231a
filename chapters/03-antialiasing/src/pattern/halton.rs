//! The Halton points in bases 2 and 3 (Halton 1960), randomised per pixel by a Cranley–Patterson
//! rotation (Cranley & Patterson 1976): every point is shifted by the same random vector, modulo
//! 1, which keeps the set's evenness and makes the estimate unbiased.
//!
//! The rotation must be the same for every sample of a pixel, but the pixel's stream is shared
//! with the integrator and advances sample by sample. So the rotation comes from a stream of its
//! own keyed by the pattern's seed and the pixel, `stream_rng(seed, [x, y])`, which any thread
//! rebuilds identically.

use drt_common::render::PixelPattern;
use drt_common::rng::{ONE_MINUS_EPSILON, StreamRng, UnitInterval, stream_rng};
use glam::{UVec2, Vec2};

// ANCHOR: radical_inverse
/// The radical inverse of `index` in `base`: its digits mirrored about the point,
/// `Σ d_k·base^(−k−1)` for `index = Σ d_k·base^k` (so `1 → 1/2`, `2 → 1/4`, `3 → 3/4` in base 2).
///
/// `base` must be at least 2. The result lies in `[0, 1)`, clamped below 1.
#[must_use]
#[inline]
pub fn radical_inverse(base: u32, index: u32) -> f32 {
    // SOLUTION: the radical inverse: the index's digits in its base, mirrored about the point
    // Φ_b(Σ d_k·b^k) = Σ d_k·b^(−k−1); in base 2, 1000 = 1111101000₂ becomes 95/1024 exactly.
    // Keep the sum exact (integers, f64) and the f32 result below 1: base 2 is compared exactly.
    // DETAIL: peel the digits off with % base and / base; each one goes one place further
    // right: accumulate reversed = reversed·base + digit and inv_base_n *= 1/base, then return
    // reversed·inv_base_n in f64, clamped to ONE_MINUS_EPSILON (f32 rounding may reach 1).
    let inv_base = 1.0 / f64::from(base);
    let (mut reversed, mut inv_base_n, mut rest) = (0u64, 1.0_f64, index);
    while rest > 0 {
        let digit = rest % base;
        reversed = reversed * u64::from(base) + u64::from(digit);
        inv_base_n *= inv_base;
        rest /= base;
    }
    ((reversed as f64 * inv_base_n) as f32).min(ONE_MINUS_EPSILON)
    // END SOLUTION
}
// ANCHOR_END: radical_inverse

// ANCHOR: halton
/// Halton point `index` in bases (2, 3), rotated by `shift ∈ [0, 1)²` modulo 1.
#[must_use]
#[inline]
pub fn sample_halton_rotated(index: u32, shift: Vec2) -> Vec2 {
    // SOLUTION: a Halton point in bases 2 and 3, shifted by a Cranley–Patterson rotation modulo 1
    // (Φ₂(i), Φ₃(i)) + δ modulo 1, per axis; in f32 a fractional part can round up to 1 itself.
    // The tests check point 1 is (½, ⅓), its shift by ¾ wraps, and offsets stay in [0, 1)².
    // DETAIL: the point is (radical_inverse(2, index), radical_inverse(3, index)); add shift
    // and wrap each coordinate by subtracting 1 when it reaches 1 (not fract(), whose result can
    // round to 1.0 for inputs just below an integer), then clamp to ONE_MINUS_EPSILON.
    let p = Vec2::new(radical_inverse(2, index), radical_inverse(3, index)) + shift;
    let wrap = |x: f32| if x >= 1.0 { x - 1.0 } else { x };
    Vec2::new(wrap(p.x), wrap(p.y)).min(Vec2::splat(ONE_MINUS_EPSILON))
    // END SOLUTION
}
// ANCHOR_END: halton

/// The first `spp` Halton points per pixel, rotated by a per-pixel random shift.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Halton {
    spp: u32,
    seed: u64,
}

impl Halton {
    /// The Halton pattern with `spp` samples per pixel, its rotations keyed by `seed`.
    #[must_use]
    pub fn new(spp: u32, seed: u64) -> Self {
        Self { spp, seed }
    }

    /// The rotation of `pixel`: the first pair of the stream `stream_rng(seed, [x, y])`.
    #[must_use]
    pub fn shift(&self, pixel: UVec2) -> Vec2 {
        stream_rng(self.seed, &[u64::from(pixel.x), u64::from(pixel.y)]).unit_pair()
    }
}

impl PixelPattern for Halton {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn offset(&self, pixel: UVec2, index: u32, _rng: &mut StreamRng) -> Vec2 {
        sample_halton_rotated(index, self.shift(pixel))
    }
}
