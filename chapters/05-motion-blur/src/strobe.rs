//! The lecture's segmented (strobed) motion blur: one constant time per image, several images
//! superimposed.
//!
//! Image `k` of `N` is rendered at the single instant `t0 + (t1 − t0)·ξ_k` of one constant
//! random `ξ_k`, drawn once for the image and shared by all of its rays, over an index built for
//! that instant alone (the lecture's "one index per frame"), with `spp/N` samples per pixel and a
//! seed of its own; the result is their average. Each image sees the scene at one uniformly
//! random instant, so the expected strobed image is the time average the shutter integrates:
//! unbiased, its error a variance that more images, or more renders averaged, lower. The
//! cost equals a render with a time per ray at `spp`, but one render samples the motion at `N`
//! instants only: a moving edge becomes `N` copies of itself, whatever `spp` is.
//!
//! A variant for comparison, [`StrobeInstants::Midpoint`], puts image `k` in the middle of its
//! `N`th of the shutter instead: evenly spread instants, the same in every render, and so a bias
//! (the staircase of copies) that no number of renders removes.

use ch03_antialiasing::scene_file::{FilmDescription, RenderOverrides, render_world};
use ch04_depth_of_field::scene_file::{dimensions, thin_lens};
use clap::ValueEnum;
use drt_common::accel::BvhLayout;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::rng::{UnitInterval, stream_rng};
use drt_common::world::Palette;
use rand_core::Rng;

use drt_common::scene::Tables;

use crate::camera::ShutterCamera;
use crate::shutter::Shutter;
use crate::tracer::Tracer;
use crate::world::MovingWorld;

/// How a strobed render chooses the instants of its images, by its scene-file name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, ValueEnum)]
pub enum StrobeInstants {
    /// The lecture's: one constant random ξ per image, shared by all of its rays; unbiased.
    #[default]
    Random,
    /// The middle of each image's `N`th of the shutter, `ξ = (k + ½)/N`: the same instants in
    /// every render, biased.
    Midpoint,
}

impl StrobeInstants {
    /// Both ways, the default first.
    pub const ALL: [Self; 2] = [Self::Random, Self::Midpoint];

    /// The name as a scene file spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Random => "random",
            Self::Midpoint => "midpoint",
        }
    }
}

/// The seed of image `image` of a strobed render of seed `seed`.
fn image_seed(seed: u64, image: u32) -> u64 {
    stream_rng(seed, &[u64::from(image)]).next_u64()
}

// ANCHOR: image_time
/// The lecture's constant ξ of image `image` of a strobed render of seed `seed`: one uniform
/// random number in `[0, 1)` for the image, whatever its rays.
#[must_use]
pub fn random_xi(seed: u64, image: u32) -> f32 {
    // SOLUTION: a strobed image's constant ξ: one uniform random number per image, not per ray
    // Image k draws its ξ once, from a stream of its own keyed by the render's seed and k.
    // The tests check that it is reproducible, differs between images and seeds, lies in
    // [0, 1), and that the images' instants average to the smooth ramp over many seeds.
    // DETAIL: the stream is stream_rng(seed, key) with the key [k, 1] (the image's seed has the
    // key [k]), and ξ its first unit_f32 (from UnitInterval).
    stream_rng(seed, &[u64::from(image), 1]).unit_f32()
    // END SOLUTION
}

/// The instant of image `image` of `images` in a strobed render of seed `seed`: the lecture's
/// `t = t0 + (t1 − t0)·ξ` of the image's constant ξ, as `instants` chooses it.
#[must_use]
pub fn image_time(
    shutter: &Shutter,
    instants: StrobeInstants,
    seed: u64,
    image: u32,
    images: u32,
) -> f32 {
    let xi = match instants {
        StrobeInstants::Random => random_xi(seed, image),
        StrobeInstants::Midpoint => (image as f32 + 0.5) / images as f32,
    };
    shutter.time(xi)
}
// ANCHOR_END: image_time

// ANCHOR: superimpose
/// Adds `image`, one of `images` superimposed, to `sum`: `1/N` of each of its pixels.
pub fn superimpose(sum: &mut LinearImage, image: &LinearImage, images: u32) {
    // SOLUTION: superimposing: the strobed result is the plain average of the N images
    // Each image adds 1/N of its value to every pixel, so after N images the sum is their mean.
    // The tests compare each pixel with the mean of the edge's coverage at the N instants.
    // DETAIL: the superimposed image is the average of the N images: add image/N, pixel by
    // pixel (sum.get, image.get, sum.set).
    let weight = 1.0 / images as f32;
    for y in 0..sum.height() {
        for x in 0..sum.width() {
            sum.set(x, y, sum.get(x, y) + weight * image.get(x, y));
        }
    }
    // END SOLUTION
}
// ANCHOR_END: superimpose

/// Renders the moving `world` of the scene whose tables are `tables` as `images` strobed images
/// superimposed over `shutter`, each at the instant `instants` choose for it and traced by
/// `tracer` with `spp/images` samples per pixel (which the caller has checked is whole).
///
/// # Errors
/// As a render of chapter 04's.
pub fn render_strobed<P: Palette, T: Tracer<P>>(
    tables: &Tables,
    world: &MovingWorld<P>,
    (shutter, instants): (Shutter, StrobeInstants),
    tracer: &T,
    images: u32,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    let film = tables.required::<FilmDescription>();
    let spp = film.spp_with(overrides);
    let seed = film.seed_with(overrides);
    let resolution = film.resolution_with(overrides);
    let mut sum = LinearImage::new(resolution.x, resolution.y);
    for image in 0..images {
        let frame_overrides = RenderOverrides {
            spp: Some(spp / images),
            seed: Some(image_seed(seed, image)),
            ..*overrides
        };
        // One index per frame: the moving shapes frozen at the image's instant.
        let time = image_time(&shutter, instants, seed, image, images);
        let frame = world.with_geometry(world.geometry().frame_at(time, BvhLayout::default()))?;
        let camera = |pinhole| {
            let lens = thin_lens(tables, pinhole)?;
            Ok(ShutterCamera::new(lens, Shutter::instant(time)?))
        };
        let rendered = render_world(
            tables,
            &frame_overrides,
            dimensions(tables),
            camera,
            &tracer.integrator(&frame),
            progress,
        )?;
        superimpose(&mut sum, &rendered, images);
    }
    Ok(sum)
}
