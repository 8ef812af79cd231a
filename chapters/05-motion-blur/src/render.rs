//! How a chapter 05 scene is rendered: a static one as chapter 04 renders it, a moving one with
//! a time per ray over the swept tree, or strobed.

use ch03_antialiasing::scene_file::{FilmDescription, RenderOverrides, render_world};
use ch04_depth_of_field::scene_file::{dimensions, render_through_lens, thin_lens};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::Tables;

use crate::camera::ShutterCamera;
use crate::strobe::render_strobed;
use crate::tables::{check_images, shutter, strobe_instants, strobed_images};
use crate::tracer::Tracer;
use crate::world::MotionWorld;
use drt_common::world::Palette;

/// Renders `world`, the world of the scene whose tables are `tables`, with `overrides`, every
/// world traced by `tracer`, stepping `progress` once per tile.
///
/// # Errors
/// As chapter 04's render, and when the strobed images do not divide the overridden samples per
/// pixel.
pub fn render_motion<P: Palette, T: Tracer<P>>(
    tables: &Tables,
    world: &MotionWorld<P>,
    tracer: &T,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    let world = match world {
        MotionWorld::Still(world) => {
            return render_through_lens(tables, overrides, &tracer.integrator(world), progress);
        }
        MotionWorld::Moving(world) => world,
    };
    let shutter = shutter(tables)?;
    if let Some(images) = strobed_images(tables) {
        let spp = tables.required::<FilmDescription>().spp_with(overrides);
        check_images(images, spp).map_err(anyhow::Error::msg)?;
        let timing = (shutter, strobe_instants(tables));
        return render_strobed(tables, world, timing, tracer, images, overrides, progress);
    }
    let camera = |pinhole| Ok(ShutterCamera::new(thin_lens(tables, pinhole)?, shutter));
    let integrator = tracer.integrator(world);
    render_world(
        tables,
        overrides,
        dimensions(tables),
        camera,
        &integrator,
        progress,
    )
}
