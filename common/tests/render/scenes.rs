//! The scene side of the test renders: a camera, pixel patterns and integrators small enough
//! to check by hand.

use drt_common::camera::{Camera, CameraSample};
use drt_common::cli::Progress;
use drt_common::geometry::Ray;
use drt_common::glam::{UVec2, Vec2, Vec3};
use drt_common::render::{
    Film, Integrator, PixelPattern, RenderError, RenderSettings, RenderStats, render,
};
use drt_common::rng::{StreamRng, UnitInterval};
use drt_common::sampler::{SampleStream, Sampler};

/// Rays from the film point `(x, y, 0)` straight down −z, so the integrator sees where on the
/// film each sample landed.
pub struct Orthographic;

impl Camera for Orthographic {
    fn generate_ray(&self, sample: &CameraSample) -> Ray {
        assert_eq!(
            sample.lens,
            Vec2::splat(0.5),
            "a camera without a lens gets the lens centre"
        );
        assert_eq!(sample.time, 0.0, "a camera without a shutter gets time 0");
        Ray::new(sample.film.extend(0.0), Vec3::NEG_Z)
    }
}

/// `spp` uniform random offsets per pixel, from the pixel's stream.
pub struct UniformPattern {
    pub spp: u32,
}

impl PixelPattern for UniformPattern {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn offset(&self, _pixel: UVec2, _index: u32, rng: &mut StreamRng) -> Vec2 {
        rng.unit_pair()
    }
}

/// Uniform offsets, `spp` of them in the pixels of even columns and four times as many in the
/// others: a pattern that spends more on some pixels.
pub struct UnevenPattern {
    pub spp: u32,
}

impl PixelPattern for UnevenPattern {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn samples_in(&self, pixel: UVec2) -> u32 {
        if pixel.x.is_multiple_of(2) {
            self.spp
        } else {
            4 * self.spp
        }
    }

    fn offset(&self, _pixel: UVec2, _index: u32, rng: &mut StreamRng) -> Vec2 {
        rng.unit_pair()
    }
}

/// `spp` samples at the pixel centre.
pub struct CentrePattern {
    pub spp: u32,
}

impl PixelPattern for CentrePattern {
    fn samples_per_pixel(&self) -> u32 {
        self.spp
    }

    fn offset(&self, _pixel: UVec2, _index: u32, _rng: &mut StreamRng) -> Vec2 {
        Vec2::splat(0.5)
    }
}

/// Radiance `(x, y, 1)` at film point `(x, y)`: a pixel's exact value is known.
pub struct FilmPosition;

impl Integrator for FilmPosition {
    fn radiance(&self, ray: &Ray, _samples: &mut SampleStream<'_>) -> Vec3 {
        ray.origin.truncate().extend(1.0)
    }
}

/// Radiance from the sample's stream, drawing a varying number of uniforms (a Russian roulette
/// of continuation probability 1/2), so any mix-up of streams or of their order shows.
pub struct Roulette;

impl Integrator for Roulette {
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        let rng = samples.rng();
        let mut sum = Vec3::new(rng.unit_f32(), 0.01 * ray.origin.x, 0.01 * ray.origin.y);
        while rng.unit_f32() < 0.5 {
            sum.y += rng.unit_f32();
        }
        sum
    }
}

/// Radiance 1, except NaN in column 2, +∞ in pixel (3, 1) and −∞ in the first half of pixel
/// (4, 0).
pub struct Broken;

impl Broken {
    /// The samples it spoils in an image of `height` rows at `spp` samples per pixel, with
    /// `left_half` of pixel (4, 0)'s samples in its left half.
    pub fn spoiled(height: u32, spp: u32, left_half: u32) -> u64 {
        u64::from(height * spp + spp + left_half)
    }
}

impl Integrator for Broken {
    fn radiance(&self, ray: &Ray, _samples: &mut SampleStream<'_>) -> Vec3 {
        let film = ray.origin.truncate();
        match film.as_uvec2().to_array() {
            [2, _] => Vec3::new(1.0, f32::NAN, 1.0),
            [3, 1] => Vec3::splat(f32::INFINITY),
            [4, 0] if film.x < 4.5 => Vec3::new(f32::NEG_INFINITY, 1.0, 1.0),
            _ => Vec3::ONE,
        }
    }
}

/// Renders with the test camera and a hidden progress bar.
pub fn run(
    pattern: &impl PixelPattern,
    film: &mut impl Film,
    integrator: &impl Integrator,
    settings: &RenderSettings,
) -> Result<RenderStats, RenderError> {
    render(
        &Orthographic,
        &Sampler::independent(pattern),
        film,
        integrator,
        settings,
        &Progress::hidden(),
    )
}
