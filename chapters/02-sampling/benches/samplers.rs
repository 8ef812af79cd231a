//! Nanoseconds per sample of every sampler: each iteration maps a batch of precomputed uniforms,
//! so the time is the sampler's alone (no generator), and criterion reports it per element.

use std::hint::black_box;
use std::time::Duration;

use ch02_sampling::ShapeName;
use ch02_sampling::demo::{DemoPoint, DemoShapes};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use drt_common::rng::{UnitInterval, stream_rng};
use glam::Vec2;

const BATCH: usize = 1024;

fn samplers(c: &mut Criterion) {
    let shapes = DemoShapes::new();
    let mut rng = stream_rng(1, &[]);
    let uniforms: Vec<Vec2> = (0..BATCH).map(|_| rng.unit_pair()).collect();
    let mut group = c.benchmark_group("sample");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .throughput(Throughput::Elements(BATCH as u64));
    for shape in ShapeName::ALL {
        group.bench_function(shape.name(), |b| {
            b.iter(|| {
                let mut acc = 0.0_f32;
                for &u in &uniforms {
                    acc += match shapes.sample(shape, black_box(u)) {
                        DemoPoint::Plane(p) => p.x + p.y,
                        DemoPoint::Direction(w) => w.x + w.y + w.z,
                    };
                }
                acc
            });
        });
    }
    group.finish();
}

criterion_group!(benches, samplers);
criterion_main!(benches);
