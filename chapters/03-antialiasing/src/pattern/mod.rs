//! Where in its pixel each sample goes: the lecture's offset `(x + 0.5, y + 0.5) → (x + ξ1, y + ξ2)`
//! and four ways of choosing `(ξ1, ξ2)`.
//!
//! - [`Center`]: every sample at the pixel centre, the aliased image of one ray per pixel.
//! - [`Uniform`]: independent uniform offsets (Cook 1986, stochastic sampling).
//! - [`Stratified`]: one offset uniform in each cell of an `m × m` grid (jittered sampling;
//!   Shirley 1991 and Kollig & Keller 2002 on its convergence).
//! - [`Halton`]: the Halton points in bases 2 and 3, randomised per pixel by a Cranley–Patterson
//!   rotation (pbrt-v4, `HaltonSampler` with `RandomizeStrategy::PermuteDigits` is the cousin).
//! - [`Sobol`]: the first two dimensions of Sobol′, a (0, 2)-sequence stratified in strata of
//!   every aspect ratio, Owen-scrambled per pixel.
//!
//! Each pattern's offset is a pure function of canonical uniforms (`sample_*` below); the
//! [`PixelPattern`] impls only decide where the uniforms come from.

mod center;
mod halton;
mod sobol;
mod stratified;
mod uniform;

pub use center::Center;
pub use halton::{Halton, radical_inverse, sample_halton_rotated};
pub use sobol::{Sobol, sample_sobol_scrambled};
pub use stratified::{Stratified, sample_stratified};
pub use uniform::{Uniform, sample_uniform};

use clap::ValueEnum;
use drt_common::render::PixelPattern;
use drt_common::rng::StreamRng;
use glam::{UVec2, Vec2};

/// Why a pattern cannot be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PatternError {
    /// No samples at all.
    #[error("the number of samples per pixel must be at least 1")]
    NoSamples,
    /// A stratified grid needs a square sample count.
    #[error(
        "stratified sampling needs a square number of samples per pixel (1, 4, 9, 16, …), \
         not {spp}; the nearest are {below} and {above}"
    )]
    NotSquare {
        /// The count asked for.
        spp: u32,
        /// The nearest square below.
        below: u32,
        /// The nearest square above.
        above: u32,
    },
}

/// A pixel pattern, by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum PatternName {
    /// Every sample at the pixel centre: aliased.
    Center,
    /// Independent uniform offsets `(ξ1, ξ2)`.
    Uniform,
    /// One uniform offset per cell of an `m × m` grid, for `m²` samples (jittered).
    Stratified,
    /// Halton points in bases 2 and 3 with a random per-pixel rotation.
    Halton,
    /// The (0, 2)-sequence of Sobol′'s first two dimensions, Owen-scrambled per pixel.
    Sobol,
}

impl PatternName {
    /// Every pattern, from the crudest to the most even.
    pub const ALL: [Self; 5] = [
        Self::Center,
        Self::Uniform,
        Self::Stratified,
        Self::Halton,
        Self::Sobol,
    ];

    /// The name as the command line spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Center => "center",
            Self::Uniform => "uniform",
            Self::Stratified => "stratified",
            Self::Halton => "halton",
            Self::Sobol => "sobol",
        }
    }

    /// The pattern with `spp` samples per pixel; `seed` keys the Halton rotations and the Sobol′ scrambles.
    ///
    /// # Errors
    /// [`PatternError::NoSamples`] for `spp = 0`; [`PatternError::NotSquare`] for a stratified
    /// pattern whose `spp` is not a square.
    pub fn build(self, spp: u32, seed: u64) -> Result<AnyPattern, PatternError> {
        if spp == 0 {
            return Err(PatternError::NoSamples);
        }
        Ok(match self {
            Self::Center => AnyPattern::Center(Center::new(spp)),
            Self::Uniform => AnyPattern::Uniform(Uniform::new(spp)),
            Self::Stratified => AnyPattern::Stratified(Stratified::new(spp)?),
            Self::Halton => AnyPattern::Halton(Halton::new(spp, seed)),
            Self::Sobol => AnyPattern::Sobol(Sobol::new(spp, seed)),
        })
    }
}

impl std::fmt::Display for PatternName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Any of the chapter's patterns, chosen at run time (the command line, the experiment).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyPattern {
    /// See [`Center`].
    Center(Center),
    /// See [`Uniform`].
    Uniform(Uniform),
    /// See [`Stratified`].
    Stratified(Stratified),
    /// See [`Halton`].
    Halton(Halton),
    /// See [`Sobol`].
    Sobol(Sobol),
}

impl PixelPattern for AnyPattern {
    fn samples_per_pixel(&self) -> u32 {
        match self {
            Self::Center(p) => p.samples_per_pixel(),
            Self::Uniform(p) => p.samples_per_pixel(),
            Self::Stratified(p) => p.samples_per_pixel(),
            Self::Halton(p) => p.samples_per_pixel(),
            Self::Sobol(p) => p.samples_per_pixel(),
        }
    }

    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        match self {
            Self::Center(p) => p.offset(pixel, index, rng),
            Self::Uniform(p) => p.offset(pixel, index, rng),
            Self::Stratified(p) => p.offset(pixel, index, rng),
            Self::Halton(p) => p.offset(pixel, index, rng),
            Self::Sobol(p) => p.offset(pixel, index, rng),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_command_line_names() {
        assert_eq!(
            PatternName::value_variants(),
            &PatternName::ALL,
            "clap's variants against PatternName::ALL"
        );
        for p in PatternName::ALL {
            assert_eq!(
                PatternName::from_str(p.name(), false),
                Ok(p),
                "parsing {:?}",
                p.name()
            );
        }
    }

    #[test]
    fn zero_samples_and_non_square_stratified_are_errors() {
        assert_eq!(
            PatternName::Uniform.build(0, 1),
            Err(PatternError::NoSamples),
            "uniform pattern with 0 samples per pixel"
        );
        let err = PatternName::Stratified.build(10, 1).unwrap_err();
        assert_eq!(
            err,
            PatternError::NotSquare {
                spp: 10,
                below: 9,
                above: 16
            },
            "stratified pattern with 10 samples per pixel"
        );
        assert!(
            err.to_string().contains("square"),
            "expected the error to say \"square\", got \"{err}\""
        );
        assert!(
            PatternName::Stratified.build(16, 1).is_ok(),
            "stratified pattern with 16 samples per pixel: expected a pattern, got {:?}",
            PatternName::Stratified.build(16, 1).err()
        );
    }
}
