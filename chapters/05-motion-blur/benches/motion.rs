//! What motion costs, and what a static scene pays for it.
//!
//! - `static/ch04` against `static/ch05`: chapter 04's focus scene, 96 × 64 at 16 samples per
//!   pixel, through both renderers (the design says the same; at most 5 % is the goal).
//! - `index/swept` against `index/per-frame`: 4096 small spheres moving by 2 diameters, 2^16
//!   rays traced through the swept tree at their own times, or through 8 frames' trees.

use drt_common::scene::SceneFormat;
use std::hint::black_box;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::gallery::FOCUS_SCENE;
use ch05_motion_blur::experiment::{
    INDEX_FRAMES, INDEX_RAYS, frame_time, index_rays, index_shapes,
};
use ch05_motion_blur::geometry::SweptGeometry;
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use drt_common::accel::{BvhLayout, GeometryBuilder, RayQueries};
use drt_common::cli::Progress;
use drt_common::glam::UVec2;

fn static_scene(c: &mut Criterion) {
    let file = Path::new("scenes/focus.toml");
    let through04 = ch04_depth_of_field::DepthOfField::parse(file, FOCUS_SCENE).expect("scene");
    let through05 = ch05_motion_blur::MotionBlur::parse(file, FOCUS_SCENE).expect("scene");
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: None,
        resolution: Some(UVec2::new(96, 64)),
        threads: None,
    };
    let mut group = c.benchmark_group("static");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(500));
    group.bench_function("ch04", |b| {
        b.iter(|| through04.render(&overrides, &Progress::hidden()));
    });
    group.bench_function("ch05", |b| {
        b.iter(|| through05.render(&overrides, &Progress::hidden()));
    });
    group.finish();
}

fn index(c: &mut Criterion) {
    let rays = index_rays(7);
    let fixed = Arc::new(GeometryBuilder::new().build());
    let swept = SweptGeometry::new(fixed, index_shapes(7, 2.0), BvhLayout::default());
    let frames: Vec<_> = (0..INDEX_FRAMES)
        .map(|k| swept.frame_at(frame_time(k), BvhLayout::default()))
        .collect();
    let per_frame = INDEX_RAYS / INDEX_FRAMES as usize;
    let mut group = c.benchmark_group("index");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .throughput(Throughput::Elements(INDEX_RAYS as u64));
    group.bench_function("swept", |b| {
        b.iter(|| {
            rays.iter()
                .filter(|r| swept.intersect(black_box(r)).is_some())
                .count()
        });
    });
    group.bench_function("per-frame", |b| {
        b.iter(|| {
            rays.chunks(per_frame)
                .zip(&frames)
                .enumerate()
                .map(|(k, (chunk, frame))| {
                    let time = frame_time(k as u32);
                    chunk
                        .iter()
                        .filter(|r| frame.intersect(&r.with_time(time)).is_some())
                        .count()
                })
                .sum::<usize>()
        });
    });
    group.finish();
}

criterion_group!(benches, static_scene, index);
criterion_main!(benches);
