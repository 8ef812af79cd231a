//! The image depends on the seed (and, for films that spread samples across tiles, on the tile
//! size), never on the thread count or the crop window.

use drt_common::camera::{Camera, CameraSample};
use drt_common::glam::{UVec2, Vec3};
use drt_common::render::{Film, Integrator, PixelPattern, PixelRect, RenderSettings, tiles};
use drt_common::rng::stream_rng;
use drt_common::sampler::SampleStream;

use super::films::{BoxFilm, SpreadFilm, whole};
use super::scenes::{Orthographic, Roulette, UniformPattern, run};

#[test]
fn box_film_is_bit_identical_for_any_thread_count_and_tile_size() {
    let pattern = UniformPattern { spp: 5 };
    let render_with = |settings: RenderSettings| {
        let mut film = BoxFilm::new(45, 38);
        run(&pattern, &mut film, &Roulette, &settings).expect("valid settings");
        film.image().bits()
    };
    let settings = RenderSettings::new(11).with_tile_size(4);
    let one_thread = render_with(settings.with_threads(1));
    assert_eq!(render_with(settings.with_threads(2)), one_thread);
    assert_eq!(
        render_with(settings.with_threads(2).with_tile_size(7)),
        one_thread
    );
    assert_eq!(render_with(settings.with_tile_size(16)), one_thread);
}

#[test]
fn spreading_film_is_bit_identical_for_one_and_two_threads() {
    let pattern = UniformPattern { spp: 3 };
    let render_with = |threads: usize| {
        let mut film = SpreadFilm::new(40, 36);
        let settings = RenderSettings::new(5)
            .with_tile_size(4)
            .with_threads(threads);
        run(&pattern, &mut film, &Roulette, &settings).expect("valid settings");
        film
    };
    let one = render_with(1);
    let two = render_with(2);
    assert_eq!(two.image().bits(), one.image().bits());
    let merge_order: Vec<_> = two.merged.iter().map(|t| t.rect).collect();
    assert_eq!(
        merge_order,
        tiles(whole(two.size), 4),
        "tiles merge row-major"
    );
}

#[test]
fn merging_a_spreading_film_in_another_order_changes_its_bits() {
    // Why the merge order is fixed: the same tiles merged backwards round differently, so a loop
    // that merged tiles as they finished would give a different image from run to run.
    let mut film = SpreadFilm::new(40, 36);
    let settings = RenderSettings::new(5).with_tile_size(4).with_threads(2);
    run(&UniformPattern { spp: 3 }, &mut film, &Roulette, &settings).expect("valid settings");
    let mut backwards = SpreadFilm::new(40, 36);
    for tile in film.merged.iter().rev().cloned() {
        backwards.merge(tile);
    }
    let (forward, backward) = (film.image(), backwards.image());
    assert_ne!(backward.bits(), forward.bits());
    for (a, b) in forward.pixels().iter().zip(backward.pixels()) {
        // Only rounding differs: a few ulps.
        assert!((*a - *b).abs().max_element() < 1e-5, "{a} against {b}");
    }
}

#[test]
fn pixel_values_replay_from_the_pixel_stream() {
    // The documented stream layout: pixel (x, y) draws from stream_rng(seed, [x, y]), for each
    // sample first the pattern's offset, then the integrator's numbers.
    let (seed, pattern) = (23, UniformPattern { spp: 4 });
    let mut film = BoxFilm::new(19, 13);
    run(&pattern, &mut film, &Roulette, &RenderSettings::new(seed)).expect("valid settings");
    let image = film.image();
    for y in 0..13 {
        for x in 0..19 {
            let pixel = UVec2::new(x, y);
            let mut rng = stream_rng(seed, &[u64::from(x), u64::from(y)]);
            let mut sum = Vec3::ZERO;
            for index in 0..pattern.spp {
                let offset = pattern.offset(pixel, index, &mut rng);
                let ray =
                    Orthographic.generate_ray(&CameraSample::at_film(pixel.as_vec2() + offset));
                sum += Roulette.radiance(&ray, &mut SampleStream::independent(&mut rng));
            }
            let want = sum / pattern.spp as f32;
            assert_eq!(
                image.get(x, y).to_array(),
                want.to_array(),
                "pixel ({x}, {y})"
            );
        }
    }
}

#[test]
fn a_cropped_render_gives_the_pixels_of_the_whole_render() {
    let pattern = UniformPattern { spp: 4 };
    let mut full = BoxFilm::new(24, 20);
    run(&pattern, &mut full, &Roulette, &RenderSettings::new(3)).expect("valid settings");
    let crop = PixelRect {
        min: UVec2::new(5, 3),
        max: UVec2::new(17, 14),
    };
    let mut part = BoxFilm::new(24, 20);
    let settings = RenderSettings::new(3)
        .with_crop(crop)
        .with_tile_size(3)
        .with_threads(2);
    let stats = run(&pattern, &mut part, &Roulette, &settings).expect("valid settings");
    assert_eq!(stats.samples, crop.area() * 4);
    let (full, part_image) = (full.image(), part.image());
    for y in 0..20 {
        for x in 0..24 {
            if crop.contains(UVec2::new(x, y)) {
                assert_eq!(part.count(x, y), 4, "pixel ({x}, {y})");
                assert_eq!(part_image.get(x, y), full.get(x, y), "pixel ({x}, {y})");
            } else {
                assert_eq!(part.count(x, y), 0, "pixel ({x}, {y}) outside the crop");
            }
        }
    }
}

#[test]
fn another_seed_gives_another_image() {
    let render_with = |seed: u64| {
        let mut film = BoxFilm::new(8, 8);
        let settings = RenderSettings::new(seed);
        run(&UniformPattern { spp: 2 }, &mut film, &Roulette, &settings).expect("valid");
        film.image()
    };
    let (a, b) = (render_with(1), render_with(2));
    let same = a
        .pixels()
        .iter()
        .zip(b.pixels())
        .filter(|(p, q)| p == q)
        .count();
    assert_eq!(same, 0, "{same} of 64 pixels unchanged by the seed");
}

#[test]
fn a_fixed_seed_keeps_its_image() {
    // The stream layout is part of the loop's contract: this changes only on purpose.
    let mut film = BoxFilm::new(8, 8);
    let settings = RenderSettings::new(2024).with_tile_size(3);
    run(&UniformPattern { spp: 4 }, &mut film, &Roulette, &settings).expect("valid settings");
    let image = film.image();
    let rows: Vec<String> = (0..8)
        .map(|y| {
            let row: Vec<String> = (0..8)
                .map(|x| {
                    let p = image.get(x, y);
                    format!("{:.3}/{:.3}", p.x, p.y)
                })
                .collect();
            row.join(" ")
        })
        .collect();
    insta::assert_snapshot!(rows.join("\n"));
}
