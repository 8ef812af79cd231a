//! Closest hits among many overlapping spheres and discs: what each candidate's test costs.
//!
//! 20k spheres and 20k discs of radius 0.03 fill the unit cube, so a ray through it meets many
//! candidates before the closest one is known; the closest-hit query over 2^16 rays then weighs
//! the shapes' `intersect` (run for every candidate) against their `hit` (run once per ray).

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use drt_common::accel::GeometryBuilder;
use drt_common::geometry::Ray;
use drt_common::glam::Vec3;
use drt_common::rng::{StreamRng, UnitInterval, stream_rng};
use drt_common::shapes::{Disc, Sphere};

const EACH: usize = 20_000;
const RADIUS: f32 = 0.03;
const RAYS: usize = 1 << 16;
const SEED: u64 = 2013;

fn random_point(rng: &mut StreamRng) -> Vec3 {
    Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32())
}

fn bench(c: &mut Criterion) {
    let mut rng = stream_rng(SEED, &[0]);
    let mut builder = GeometryBuilder::new();
    for _ in 0..EACH {
        let sphere = Sphere::new(random_point(&mut rng), RADIUS).expect("a valid sphere");
        builder.push(sphere, 0);
        let (centre, normal) = (random_point(&mut rng), random_point(&mut rng) - 0.5);
        if let Ok(disc) = Disc::new(centre, normal, RADIUS) {
            builder.push(disc, 0);
        }
    }
    let geometry = builder.build();
    let rays: Vec<Ray> = (0..RAYS)
        .map(|_| {
            let origin =
                Vec3::splat(0.5) + 2.0 * (random_point(&mut rng) - 0.5).normalize_or(Vec3::X);
            Ray::new(origin, random_point(&mut rng) - origin)
        })
        .collect();
    let mut group = c.benchmark_group("round_shapes");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(5))
        .throughput(Throughput::Elements(RAYS as u64));
    group.bench_function("closest hit", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| geometry.intersect(black_box(r)).is_some())
                .count()
        });
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
