//! Samples per second of the render loop alone, at 1 and 2 threads: a trivial camera, pattern,
//! integrator and film, so the numbers are the loop's own cost (streams, tiles, merging, the
//! thread pool) and their ratio is the speed-up that threads give it.

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use drt_common::camera::{Camera, CameraSample};
use drt_common::cli::Progress;
use drt_common::geometry::Ray;
use drt_common::glam::{UVec2, Vec2, Vec3};
use drt_common::output::LinearImage;
use drt_common::render::{Film, Integrator, PixelPattern, PixelRect, RenderSettings, render};
use drt_common::rng::{StreamRng, UnitInterval};
use drt_common::sampler::{SampleStream, Sampler};

const WIDTH: u32 = 256;
const HEIGHT: u32 = 256;
const SAMPLES_PER_PIXEL: u32 = 4;

/// Rays from the film point straight down −z.
struct Orthographic;

impl Camera for Orthographic {
    fn generate_ray(&self, sample: &CameraSample) -> Ray {
        Ray::new(sample.film.extend(0.0), Vec3::NEG_Z)
    }
}

/// Uniform random offsets: two stream draws per sample, as a real pattern makes.
struct Uniform;

impl PixelPattern for Uniform {
    fn samples_per_pixel(&self) -> u32 {
        SAMPLES_PER_PIXEL
    }

    fn offset(&self, _pixel: UVec2, _index: u32, rng: &mut StreamRng) -> Vec2 {
        rng.unit_pair()
    }
}

/// Radiance from the ray's origin: no scene, no random numbers.
struct Gradient;

impl Integrator for Gradient {
    fn radiance(&self, ray: &Ray, _samples: &mut SampleStream<'_>) -> Vec3 {
        Vec3::new(ray.origin.x.fract(), ray.origin.y.fract(), 1.0)
    }
}

/// Sums of the samples in each pixel.
struct SumFilm {
    sums: Vec<Vec3>,
}

/// A tile's sums.
struct SumTile {
    rect: PixelRect,
    sums: Vec<Vec3>,
}

impl Film for SumFilm {
    type Tile = SumTile;

    fn resolution(&self) -> UVec2 {
        UVec2::new(WIDTH, HEIGHT)
    }

    fn tile(&self, rect: PixelRect) -> SumTile {
        SumTile {
            rect,
            sums: vec![Vec3::ZERO; rect.area() as usize],
        }
    }

    fn add_sample(&self, tile: &mut SumTile, pixel: UVec2, _film: Vec2, radiance: Vec3) {
        let local = pixel - tile.rect.min;
        tile.sums[(local.y * tile.rect.size().x + local.x) as usize] += radiance;
    }

    fn merge(&mut self, tile: SumTile) {
        let width = tile.rect.size().x as usize;
        for (i, sum) in tile.sums.into_iter().enumerate() {
            let x = tile.rect.min.x as usize + i % width;
            let y = tile.rect.min.y as usize + i / width;
            self.sums[y * WIDTH as usize + x] += sum;
        }
    }

    fn image(&self) -> LinearImage {
        let mut image = LinearImage::new(WIDTH, HEIGHT);
        for (i, sum) in self.sums.iter().enumerate() {
            let (x, y) = (i as u32 % WIDTH, i as u32 / WIDTH);
            image.set(x, y, *sum / SAMPLES_PER_PIXEL as f32);
        }
        image
    }
}

fn render_loop(c: &mut Criterion) {
    let mut group = c.benchmark_group("render_loop");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .throughput(Throughput::Elements(u64::from(
            WIDTH * HEIGHT * SAMPLES_PER_PIXEL,
        )));
    for threads in [1, 2] {
        let settings = RenderSettings::new(1).with_threads(threads);
        group.bench_function(format!("{threads} threads"), |b| {
            b.iter(|| {
                let mut film = SumFilm {
                    sums: vec![Vec3::ZERO; (WIDTH * HEIGHT) as usize],
                };
                let stats = render(
                    &Orthographic,
                    &Sampler::independent(Uniform),
                    &mut film,
                    &Gradient,
                    &settings,
                    &Progress::hidden(),
                )
                .expect("valid settings");
                black_box((stats, film.sums[0]))
            });
        });
    }
    group.finish();
}

criterion_group!(benches, render_loop);
criterion_main!(benches);
