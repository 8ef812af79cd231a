//! NaN and infinite radiance never reaches the film.

use drt_common::glam::{UVec2, Vec3};
use drt_common::render::{Film, PixelPattern, RenderSettings};
use drt_common::rng::stream_rng;

use super::films::BoxFilm;
use super::scenes::{Broken, UniformPattern, run};

#[test]
fn non_finite_radiance_is_dropped_and_counted() {
    let pattern = UniformPattern { spp: 16 };
    let mut film = BoxFilm::new(7, 5);
    let settings = RenderSettings::new(9).with_tile_size(3).with_threads(2);
    let stats = run(&pattern, &mut film, &Broken, &settings).expect("valid settings");
    // Replay pixel (4, 0)'s offsets to know how many fell in its left half.
    let mut rng = stream_rng(9, &[4, 0]);
    let left_half = (0..16)
        .filter(|&i| pattern.offset(UVec2::new(4, 0), i, &mut rng).x < 0.5)
        .count() as u32;
    assert!(
        0 < left_half && left_half < 16,
        "the seed tests a mixed pixel"
    );
    assert_eq!(stats.samples, 7 * 5 * 16);
    assert_eq!(stats.non_finite, Broken::spoiled(5, 16, left_half));
    let image = film.image();
    assert!(image.pixels().iter().all(|p| p.is_finite()));
    for y in 0..5 {
        assert_eq!(film.count(2, y), 0, "column 2 is all NaN");
    }
    assert_eq!(film.count(3, 1), 0);
    assert_eq!(film.count(4, 0), 16 - left_half);
    assert_eq!(
        image.get(4, 0),
        Vec3::ONE,
        "only finite samples are averaged"
    );
    assert_eq!(film.count(3, 0), 16);
}
