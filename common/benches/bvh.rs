//! The BVH's build time and ray throughput, CWBVH against BVH2, on a random scene of ~100k small
//! triangles in a unit cube: which traversal the renderer should default to.
//!
//! Rays start on a sphere around the cube and aim at random points inside it, so most of them
//! hit; each batch is 2^17 rays, and ten batches (about 1.3M rays) make a measurement of the
//! closest-hit and of the occlusion query. Quick settings: the whole bench takes about a minute.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use drt_common::accel::{BvhLayout, GeometryBuilder};
use drt_common::geometry::Ray;
use drt_common::glam::Vec3;
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::shapes::Triangle;

const TRIANGLES: usize = 100_000;
const RAYS: usize = 1 << 17;
const SEED: u64 = 2013;

fn random_point(rng: &mut StreamRng) -> Vec3 {
    Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32())
}

/// Small random triangles (edges up to 0.02) scattered in the unit cube.
fn builder() -> GeometryBuilder {
    let mut rng = stream_rng(SEED, &[0]);
    let mut builder = GeometryBuilder::new();
    while builder.primitives_len() < TRIANGLES {
        let p0 = random_point(&mut rng);
        let p1 = p0 + 0.02 * (random_point(&mut rng) - 0.5);
        let p2 = p0 + 0.02 * (random_point(&mut rng) - 0.5);
        if let Ok(triangle) = Triangle::new(p0, p1, p2) {
            builder.push(triangle, 0);
        }
    }
    builder
}

fn rays() -> Vec<Ray> {
    let mut rng = stream_rng(SEED, &[1]);
    (0..RAYS)
        .map(|_| {
            let origin =
                Vec3::splat(0.5) + 2.0 * (random_point(&mut rng) - 0.5).normalize_or(Vec3::X);
            Ray::new(origin, random_point(&mut rng) - origin)
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let rays = rays();
    let scene = builder();
    for (name, layout) in [("cwbvh", BvhLayout::Cwbvh), ("bvh2", BvhLayout::Bvh2)] {
        let mut group = c.benchmark_group(format!("bvh/{name}"));
        group
            .sample_size(10)
            .warm_up_time(Duration::from_millis(500));
        group.measurement_time(Duration::from_secs(2));
        group.bench_function(format!("build {TRIANGLES} triangles"), |b| {
            b.iter_batched(
                || scene.clone(),
                |s| s.build_with(layout),
                BatchSize::LargeInput,
            );
        });
        let geometry = scene.clone().build_with(layout);
        group.throughput(Throughput::Elements(RAYS as u64));
        group.measurement_time(Duration::from_secs(5));
        group.bench_function("closest hit", |b| {
            b.iter(|| {
                rays.iter()
                    .filter(|r| geometry.intersect(black_box(r)).is_some())
                    .count()
            });
        });
        group.bench_function("occlusion", |b| {
            b.iter(|| {
                rays.iter()
                    .filter(|r| geometry.occluded(black_box(r)))
                    .count()
            });
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
