//! Primary-ray throughput on the terrain of the experiment (80 000 triangles): the whole renderer
//! on one and two threads, its geometry query alone and obvhs's raw traversal of the same rays,
//! and the BVH's build.
//! Quick settings (128 × 128 pixels × 4 rays): the whole bench takes well under a minute.

use std::time::Duration;

use ch03_antialiasing::experiment::raw_traversal::RawTraversal;
use ch03_antialiasing::experiment::terrain::{
    ClosestHit, Shading, terrain_camera, terrain_geometry, terrain_triangles,
};
use ch03_antialiasing::experiment::throughput::{
    THREADS, ThroughputPlan, centre_pattern, geometry_hits, primary_rays, raw_hits,
    render_box_image, render_settings,
};
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};
use drt_common::accel::BvhLayout;
use glam::UVec2;

const SIZE: u32 = 128;

fn throughput(c: &mut Criterion) {
    let plan = ThroughputPlan::default();
    let resolution = UVec2::splat(SIZE);
    let camera = terrain_camera(resolution).expect("a valid camera");
    let pattern = centre_pattern(plan.spp).expect("at least one ray per pixel");
    let triangles = terrain_triangles(plan.cells).expect("a regular grid");
    let integrator = ClosestHit {
        geometry: terrain_geometry(&triangles, BvhLayout::Cwbvh),
        shading: Shading::Normal,
    };
    let raw = RawTraversal::build(&triangles);
    let rays = primary_rays(&camera, &pattern, resolution, render_settings(1).seed);
    let mut group = c.benchmark_group("throughput");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(2));
    group.bench_function(format!("build {} triangles", triangles.len()), |b| {
        b.iter_batched(
            || triangles.clone(),
            |t| terrain_geometry(&t, BvhLayout::Cwbvh),
            BatchSize::LargeInput,
        );
    });
    group.throughput(Throughput::Elements(rays.len() as u64));
    for threads in THREADS {
        let settings = render_settings(threads);
        let on = if threads == 1 {
            "1 thread".to_owned()
        } else {
            format!("{threads} threads")
        };
        group.bench_function(format!("renderer/{on}"), |b| {
            b.iter(|| {
                render_box_image(&camera, &pattern, &integrator, &settings, resolution)
                    .expect("valid settings")
            });
        });
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .expect("a thread pool");
        let geometry = &integrator.geometry;
        group.bench_function(format!("geometry query/{on}"), |b| {
            b.iter(|| pool.install(|| geometry_hits(geometry, &rays)));
        });
        group.bench_function(format!("raw traversal/{on}"), |b| {
            b.iter(|| pool.install(|| raw_hits(&raw, &rays)));
        });
    }
    group.finish();
}

criterion_group!(benches, throughput);
criterion_main!(benches);
