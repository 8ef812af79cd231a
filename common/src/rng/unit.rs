//! Raw random bits to floats in `[0, 1)`.
//!
//! `(u as f32) * 2^-32` is the tempting conversion, and it is wrong: f32 keeps 24 bits of
//! mantissa, so every input above `2^32 - 2^7` rounds to exactly 1.0 and a sampler fed ξ = 1
//! leaves its shape. Keeping only as many bits as the float can hold makes every result exact.

use rand_core::Rng;

/// The largest f32 below 1, `1 − 2⁻²⁴`: the largest ξ that [`unit_f32_from_u32`] returns, and so
/// the largest a sampler ever receives (pbrt-v4's `OneMinusEpsilon`).
pub const ONE_MINUS_EPSILON: f32 = 1.0 - f32::EPSILON / 2.0;

const TWO_POW_MINUS_24: f32 = 1.0 / (1u32 << 24) as f32;
const TWO_POW_MINUS_32: f64 = 1.0 / (1u64 << 32) as f64;
const TWO_POW_MINUS_53: f64 = 1.0 / (1u64 << 53) as f64;

// ANCHOR: unit
/// The top 24 bits of `u` as an f32 in `[0, 1)`; the largest result is `1 − 2^-24`.
#[must_use]
#[inline]
pub fn unit_f32_from_u32(u: u32) -> f32 {
    (u >> 8) as f32 * TWO_POW_MINUS_24
}

/// All 32 bits of `u` as an f64 in `[0, 1)`, exactly (f64 holds 53 bits).
#[must_use]
#[inline]
pub fn unit_f64_from_u32(u: u32) -> f64 {
    f64::from(u) * TWO_POW_MINUS_32
}
// ANCHOR_END: unit

/// The top 53 bits of `u` as an f64 in `[0, 1)`; the largest result is `1 − 2^-53`.
#[must_use]
#[inline]
pub fn unit_f64_from_u64(u: u64) -> f64 {
    (u >> 11) as f64 * TWO_POW_MINUS_53
}

/// Canonical uniforms ξ ∈ `[0, 1)` from any generator of rand's `Rng` trait.
pub trait UnitInterval: Rng {
    /// One ξ as f32, from the generator's next 32 bits.
    #[inline]
    fn unit_f32(&mut self) -> f32 {
        unit_f32_from_u32(self.next_u32())
    }

    /// One ξ as f64, from the generator's next 32 bits (so that 32-bit generators are compared
    /// on the bits they actually produce).
    #[inline]
    fn unit_f64(&mut self) -> f64 {
        unit_f64_from_u32(self.next_u32())
    }

    /// Two ξ as f32: the canonical input of a 2-D sampler.
    #[inline]
    fn unit_pair(&mut self) -> glam::Vec2 {
        let x = self.unit_f32();
        glam::Vec2::new(x, self.unit_f32())
    }
}

impl<R: Rng + ?Sized> UnitInterval for R {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn largest_inputs_stay_below_one() {
        assert!(unit_f32_from_u32(u32::MAX) < 1.0);
        assert_eq!(unit_f32_from_u32(u32::MAX), ONE_MINUS_EPSILON);
        assert!(unit_f64_from_u32(u32::MAX) < 1.0);
        assert!(unit_f64_from_u64(u64::MAX) < 1.0);
        assert_eq!(unit_f64_from_u64(u64::MAX), 1.0 - f64::EPSILON / 2.0);
    }

    #[test]
    fn naive_conversion_would_reach_one() {
        // The reason the functions above exist: the obvious f32 conversion returns 1.0.
        assert_eq!(u32::MAX as f32 * (1.0 / 4_294_967_296.0_f32), 1.0);
    }

    #[test]
    fn zero_maps_to_zero_and_steps_are_exact() {
        assert_eq!(unit_f32_from_u32(0), 0.0);
        assert_eq!(unit_f32_from_u32(1 << 8), TWO_POW_MINUS_24);
        assert_eq!(unit_f64_from_u32(1), TWO_POW_MINUS_32);
        assert_eq!(unit_f64_from_u64(1 << 11), TWO_POW_MINUS_53);
    }

    #[test]
    fn results_are_monotone_in_the_bits() {
        let inputs = [0u32, 255, 256, 1 << 31, u32::MAX - 256, u32::MAX];
        for pair in inputs.windows(2) {
            assert!(unit_f32_from_u32(pair[0]) <= unit_f32_from_u32(pair[1]));
            assert!(unit_f64_from_u32(pair[0]) < unit_f64_from_u32(pair[1]));
        }
    }
}
