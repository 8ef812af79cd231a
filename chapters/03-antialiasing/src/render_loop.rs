//! The render loop the chapter drives: per-pixel streams, tiles in parallel, merged in order.
//!
//! Every pixel `(x, y)` draws from its own stream `stream_rng(seed, [x, y])`, so the image does
//! not depend on the number of threads; tiles are filled in parallel and merged into the film in
//! row-major order.

use drt_common::camera::{Camera, CameraSample};
use drt_common::render::{Film, Integrator, PixelPattern, PixelRect};
use drt_common::rng::stream_rng;
use glam::UVec2;
use rayon::prelude::*;

/// The side of a tile in pixels.
pub const TILE_SIZE: u32 = 16;

/// Renders every pixel of `film` with `pattern`'s samples through `camera`, the radiance from
/// `integrator`, from the streams of `seed`.
pub fn render<C, P, F, I>(camera: &C, pattern: &P, film: &mut F, integrator: &I, seed: u64)
where
    C: Camera,
    P: PixelPattern,
    F: Film,
    I: Integrator,
{
    let resolution = film.resolution();
    let mut rects = Vec::new();
    for y in (0..resolution.y).step_by(TILE_SIZE as usize) {
        for x in (0..resolution.x).step_by(TILE_SIZE as usize) {
            let min = UVec2::new(x, y);
            let max = (min + TILE_SIZE).min(resolution);
            rects.push(PixelRect { min, max });
        }
    }
    let shared: &F = film;
    let tiles: Vec<F::Tile> = rects
        .par_iter()
        .map(|&rect| {
            let mut tile = shared.tile(rect);
            for y in rect.min.y..rect.max.y {
                for x in rect.min.x..rect.max.x {
                    let pixel = UVec2::new(x, y);
                    let mut rng = stream_rng(seed, &[u64::from(x), u64::from(y)]);
                    for index in 0..pattern.samples_per_pixel() {
                        let p = pixel.as_vec2() + pattern.offset(pixel, index, &mut rng);
                        let ray = camera.generate_ray(&CameraSample::at_film(p));
                        let radiance = integrator.radiance(&ray, &mut rng);
                        shared.add_sample(&mut tile, p, radiance);
                    }
                }
            }
            tile
        })
        .collect();
    for tile in tiles {
        film.merge(tile);
    }
}
