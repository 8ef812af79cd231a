//! Nanoseconds per sample of rendering the edge scene: each pattern under the box filter, and
//! each filter under the stratified pattern (the filters differ by how many pixels a sample
//! reaches: 1 for the box, 36 for Lanczos).

use std::time::Duration;

use ch03_antialiasing::film::FilteredFilm;
use ch03_antialiasing::filter::{AnyFilter, BoxFilter, FilterName};
use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene::SceneName;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use drt_common::cli::Progress;
use drt_common::render::{RenderSettings, render};
use drt_common::sampler::Sampler;
use glam::UVec2;

const SIZE: u32 = 32;
const SPP: u32 = 16;

fn renders(c: &mut Criterion) {
    let resolution = UVec2::splat(SIZE);
    let (camera, scene) = SceneName::Edge.build(resolution).expect("a valid camera");
    let (settings, progress) = (RenderSettings::new(1), Progress::hidden());
    let mut group = c.benchmark_group("render");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
        .throughput(Throughput::Elements(u64::from(SIZE * SIZE * SPP)));
    for name in PatternName::ALL {
        let pattern = Sampler::independent(name.build(SPP, 1).expect("16 is a square"));
        group.bench_function(format!("pattern/{name}"), |b| {
            b.iter(|| {
                let mut film = FilteredFilm::new(resolution, AnyFilter::Box(BoxFilter::default()));
                render(&camera, &pattern, &mut film, &scene, &settings, &progress)
                    .expect("valid settings");
                film
            });
        });
    }
    let pattern = Sampler::independent(
        PatternName::Stratified
            .build(SPP, 1)
            .expect("16 is a square"),
    );
    for name in FilterName::ALL {
        group.bench_function(format!("filter/{name}"), |b| {
            b.iter(|| {
                let mut film = FilteredFilm::new(resolution, name.build());
                render(&camera, &pattern, &mut film, &scene, &settings, &progress)
                    .expect("valid settings");
                film
            });
        });
    }
    group.finish();
}

criterion_group!(benches, renders);
criterion_main!(benches);
