//! The random numbers of a pixel's samples, dimension by dimension.
//!
//! Each camera sample estimates an integral over several dimensions at once: the pixel's area
//! (2-D), and, where the scene has the feature that needs it, the lens (2-D), the shutter time
//! (1-D) and whatever the integrator draws (a light sample, a perturbation, a roulette choice).
//! A [`Sampler`] hands them out in a fixed order, as pbrt-v4's `Sampler` does (Pharr, Jakob &
//! Humphreys, *Physically Based Rendering*, 4th ed., ch. 8): first the pixel offset, from a
//! [`PixelPattern`] (chapter 03's patterns), then the further dimensions one request at a time,
//! through the [`SampleStream`] of the sample, each from the sampler's [`Dimensions`]:
//!
//! - [`Dimensions::Independent`]: ξ straight from the pixel's stream.
//! - [`Dimensions::Stratified`]: `n` strata per dimension (an `m × m` grid for a 2-D one), one
//!   uniform point in each, and the strata of every dimension of every pixel shuffled by a
//!   permutation of their own, so that stratum `i` of the lens does not go with stratum `i` of the
//!   pixel (Cook, Porter & Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984).
//! - [`Dimensions::Correlated`]: the same strata without the shuffle: sample `i` takes stratum
//!   `i` in every dimension. The artefact that the shuffle removes, for figures and tests.
//! - [`Dimensions::Sobol`]: the first two dimensions of Owen-scrambled Sobol′ for each request,
//!   with the sample indices shuffled per pixel and dimension (pbrt-v4's `PaddedSobolSampler`):
//!   a (0, 2)-net in every 2-D dimension at power-of-two counts, decorrelated across dimensions.
//!
//! A dimension is drawn only when a feature asks for it, so a pinhole camera over a static scene
//! draws exactly what the pattern alone drew.

mod permutation;
mod sobol;

use clap::ValueEnum;
use glam::{UVec2, Vec2};

pub use permutation::permutation_element;
pub use sobol::{owen_scramble, sobol_0, sobol_1};

use crate::render::PixelPattern;
use crate::rng::{ONE_MINUS_EPSILON, StreamRng, UnitInterval, stream_key, unit_f32_from_u32};

/// How a sampler draws the dimensions after the pixel's.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum Dimensions {
    /// Independent uniforms from the pixel's stream.
    Independent,
    /// Jittered strata, shuffled per pixel and dimension (needs a square count).
    Stratified,
    /// Jittered strata, stratum `i` for sample `i` in every dimension (needs a square count).
    Correlated,
    /// Owen-scrambled Sobol′ with the indices shuffled per pixel and dimension.
    Sobol,
}

impl Dimensions {
    /// Every strategy, from the most random to the most even.
    pub const ALL: [Self; 4] = [
        Self::Independent,
        Self::Correlated,
        Self::Stratified,
        Self::Sobol,
    ];

    /// The name as the command line spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Independent => "independent",
            Self::Stratified => "stratified",
            Self::Correlated => "correlated",
            Self::Sobol => "sobol",
        }
    }
}

impl std::fmt::Display for Dimensions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a sampler cannot be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SamplerError {
    /// Stratified 2-D dimensions need an `m × m` grid.
    #[error(
        "{dimensions} samples need a square number of samples per pixel (1, 4, 9, 16, …) for \
         their 2-D strata, not {spp}; the nearest are {below} and {above}"
    )]
    NotSquare {
        /// The strategy asked for.
        dimensions: Dimensions,
        /// The count asked for.
        spp: u32,
        /// The nearest square below.
        below: u32,
        /// The nearest square above.
        above: u32,
    },
}

/// A pixel pattern for the pixel's offset, and a strategy for every dimension after it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampler<P> {
    pattern: P,
    dimensions: Dimensions,
}

impl<P: PixelPattern> Sampler<P> {
    /// `pattern` for the pixel, `dimensions` for the rest.
    ///
    /// # Errors
    /// [`SamplerError::NotSquare`] when stratified dimensions are asked for with a count that
    /// is not a square.
    pub fn new(pattern: P, dimensions: Dimensions) -> Result<Self, SamplerError> {
        let spp = pattern.samples_per_pixel();
        let side = spp.isqrt();
        let stratified = matches!(dimensions, Dimensions::Stratified | Dimensions::Correlated);
        if stratified && side * side != spp {
            return Err(SamplerError::NotSquare {
                dimensions,
                spp,
                below: side * side,
                above: (side + 1) * (side + 1),
            });
        }
        Ok(Self {
            pattern,
            dimensions,
        })
    }

    /// `pattern` for the pixel, independent uniforms for the rest: the sampler of a scene that
    /// needs no dimension but the pixel's.
    #[must_use]
    pub fn independent(pattern: P) -> Self {
        Self {
            pattern,
            dimensions: Dimensions::Independent,
        }
    }

    /// How many samples each pixel takes.
    #[must_use]
    pub fn samples_per_pixel(&self) -> u32 {
        self.pattern.samples_per_pixel()
    }

    /// The samples of `pixel` in a render of `seed`, which keys the shuffles and scrambles:
    /// the per-pixel set-up, done once for all of the pixel's samples. The strata and shuffles
    /// span the pixel's own count, [`PixelPattern::samples_in`].
    #[must_use]
    pub fn for_pixel(&self, pixel: UVec2, seed: u64) -> PixelSampler<'_, P> {
        let spp = self.pattern.samples_in(pixel);
        PixelSampler {
            sampler: self,
            pixel,
            key: stream_key(seed, &[u64::from(pixel.x), u64::from(pixel.y)]),
            spp,
            side: spp.isqrt().max(1),
        }
    }
}

/// A [`Sampler`] at one pixel.
#[derive(Debug, Clone, Copy)]
pub struct PixelSampler<'s, P> {
    sampler: &'s Sampler<P>,
    pixel: UVec2,
    key: u64,
    /// The pixel's samples.
    spp: u32,
    /// The side `m` of the 2-D strata, `m² = spp` (1 when unused).
    side: u32,
}

impl<P: PixelPattern> PixelSampler<'_, P> {
    /// How many samples the pixel takes.
    #[must_use]
    pub fn samples(&self) -> u32 {
        self.spp
    }

    /// Sample `index` of the pixel: its offset in the pixel, from the pattern, and the stream of
    /// its further dimensions. `rng` is the pixel's stream.
    pub fn start<'a>(&self, index: u32, rng: &'a mut StreamRng) -> (Vec2, SampleStream<'a>) {
        let sampler = self.sampler;
        let offset = sampler.pattern.offset(self.pixel, index, rng);
        let stream = SampleStream {
            rng,
            dimensions: sampler.dimensions,
            spp: self.spp,
            side: self.side,
            key: self.key,
            index,
            dimension: 1,
        };
        (offset, stream)
    }
}

/// The dimensions after the pixel's of one sample, handed out in the order they are asked for.
///
/// Dimension 0 is the pixel's; each call of [`next_1d`](Self::next_1d) or
/// [`next_2d`](Self::next_2d) takes the next one. [`rng`](Self::rng) gives the pixel's stream
/// itself, for draws that no strategy should stratify.
#[derive(Debug)]
pub struct SampleStream<'a> {
    rng: &'a mut StreamRng,
    dimensions: Dimensions,
    spp: u32,
    side: u32,
    key: u64,
    index: u32,
    dimension: u32,
}

impl<'a> SampleStream<'a> {
    /// A stream of independent uniforms from `rng`, for an integrator called outside the render
    /// loop (tests, single rays).
    #[must_use]
    pub fn independent(rng: &'a mut StreamRng) -> Self {
        Self {
            rng,
            dimensions: Dimensions::Independent,
            spp: 1,
            side: 1,
            key: 0,
            index: 0,
            dimension: 1,
        }
    }

    /// The pixel's stream, for draws outside the sampled dimensions.
    pub fn rng(&mut self) -> &mut StreamRng {
        self.rng
    }

    /// How many dimensions have been handed out, the pixel's included.
    #[must_use]
    pub fn dimension(&self) -> u32 {
        self.dimension
    }

    /// Goes on from dimension `dimension`, skipping those before it; a dimension already handed
    /// out is never handed out again, so an earlier `dimension` changes nothing. A consumer that
    /// draws a varying number of dimensions (a path's vertex, say) starts each part of its work
    /// at a fixed dimension this way, so that a dimension means the same draw in every sample of
    /// the pixel (pbrt-v4's `Sampler::StartPixelSample` takes the dimension to start from).
    pub fn skip_to(&mut self, dimension: u32) {
        self.dimension = self.dimension.max(dimension);
    }

    /// The number of the dimension handed out next, and its key (what shuffles its strata and
    /// scrambles its points), computed only for the strategies that use one.
    fn take_dimension(&mut self) -> u64 {
        let dimension = self.dimension;
        self.dimension += 1;
        match self.dimensions {
            Dimensions::Independent | Dimensions::Correlated => 0,
            Dimensions::Stratified | Dimensions::Sobol => {
                stream_key(self.key, &[u64::from(dimension)])
            }
        }
    }

    /// The next dimension as one ξ in `[0, 1)`.
    pub fn next_1d(&mut self) -> f32 {
        let key = self.take_dimension();
        let n = self.spp;
        let stratum =
            |index: u32, jitter: f32| ((index as f32 + jitter) / n as f32).min(ONE_MINUS_EPSILON);
        match self.dimensions {
            Dimensions::Independent => self.rng.unit_f32(),
            Dimensions::Correlated => stratum(self.index, self.rng.unit_f32()),
            Dimensions::Stratified => {
                let shuffled = permutation_element(self.index, n, key as u32);
                stratum(shuffled, self.rng.unit_f32())
            }
            Dimensions::Sobol => {
                let shuffled = permutation_element(self.index, n, key as u32);
                unit_f32_from_u32(owen_scramble(sobol_0(shuffled), (key >> 32) as u32))
            }
        }
    }

    /// The next dimension as a pair of ξ in `[0, 1)²`.
    pub fn next_2d(&mut self) -> Vec2 {
        let key = self.take_dimension();
        let m = self.side;
        let cell = |stratum: u32, jitter: Vec2| {
            let cell = UVec2::new(stratum % m, stratum / m).as_vec2();
            ((cell + jitter) / m as f32).min(Vec2::splat(ONE_MINUS_EPSILON))
        };
        match self.dimensions {
            Dimensions::Independent => self.rng.unit_pair(),
            Dimensions::Correlated => cell(self.index, self.rng.unit_pair()),
            Dimensions::Stratified => {
                let shuffled = permutation_element(self.index, self.spp, key as u32);
                cell(shuffled, self.rng.unit_pair())
            }
            Dimensions::Sobol => {
                let shuffled = permutation_element(self.index, self.spp, key as u32);
                let (x, y) = (sobol_0(shuffled), sobol_1(shuffled));
                let seed_y = stream_key(key, &[1]) as u32;
                Vec2::new(
                    unit_f32_from_u32(owen_scramble(x, (key >> 32) as u32)),
                    unit_f32_from_u32(owen_scramble(y, seed_y)),
                )
            }
        }
    }
}
