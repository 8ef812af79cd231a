//! The lecture's segmented (strobed) motion blur: one constant time per image, several images
//! superimposed.
//!
//! Image `k` of `N` is rendered at the single instant `t0 + (t1 − t0)·(k + ½)/N`, the middle of
//! its `N`th of the shutter, over an index built for that instant alone (the lecture's "one
//! index per frame"), with `spp/N` samples per pixel and a seed of its own; the result is their
//! average. The cost equals a render with a time per ray at `spp`, but the motion is sampled at
//! `N` instants only: a moving edge becomes `N` copies of itself, whatever `spp` is.

use ch03_antialiasing::scene_file::{FilmDescription, RenderOverrides, render_world};
use ch04_depth_of_field::scene_file::{dimensions, thin_lens};
use drt_common::accel::BvhLayout;
use drt_common::cli::Progress;
use drt_common::light::Light;
use drt_common::material::Material;
use drt_common::output::LinearImage;
use drt_common::rng::stream_rng;
use rand_core::Rng;

use drt_common::scene::Tables;

use crate::camera::ShutterCamera;
use crate::shutter::Shutter;
use crate::tracer::Tracer;
use crate::world::MovingWorld;

/// The seed of image `image` of a strobed render of seed `seed`.
fn image_seed(seed: u64, image: u32) -> u64 {
    stream_rng(seed, &[u64::from(image)]).next_u64()
}

// ANCHOR: image_time
/// The instant of image `image` of `images`: the middle of its share of the shutter.
#[must_use]
pub fn image_time(shutter: &Shutter, image: u32, images: u32) -> f32 {
    // SOLUTION: a strobed image's instant: the middle of its 1/N share of the shutter
    // Image k of N takes one constant ξ = (k + ½)/N, through the lecture's t = t0 + (t1 − t0)·ξ.
    // The tests expect a moving edge at four such instants: four half-covered pixels.
    // DETAIL: image k's constant ξ is (k + ½)/N, and its instant the shutter's time of that ξ.
    shutter.time((image as f32 + 0.5) / images as f32)
    // END SOLUTION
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
/// superimposed over `shutter`, each traced by `tracer` with `spp/images` samples per pixel
/// (which the caller has checked is whole).
///
/// # Errors
/// As a render of chapter 04's.
pub fn render_strobed<M: Material + Clone, L: Light + Clone, T: Tracer<M, L>>(
    tables: &Tables,
    world: &MovingWorld<M, L>,
    shutter: Shutter,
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
        let time = image_time(&shutter, image, images);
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
