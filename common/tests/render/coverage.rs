//! Every pixel gets its samples, at the film positions the pattern gave.

use drt_common::glam::Vec3;
use drt_common::render::{Film, RenderSettings};

use super::films::BoxFilm;
use super::scenes::{CentrePattern, FilmPosition, UnevenPattern, UniformPattern, run};

#[test]
fn every_pixel_gets_exactly_its_samples_when_tiles_do_not_divide_the_image() {
    for tile_size in [1, 5, 8, 64] {
        let mut film = BoxFilm::new(37, 23);
        let settings = RenderSettings::new(1).with_tile_size(tile_size);
        let stats = run(
            &UniformPattern { spp: 3 },
            &mut film,
            &FilmPosition,
            &settings,
        )
        .expect("valid settings");
        assert_eq!(stats.samples, 37 * 23 * 3, "tile size {tile_size}");
        assert_eq!(stats.non_finite, 0);
        for y in 0..23 {
            for x in 0..37 {
                assert_eq!(
                    film.count(x, y),
                    3,
                    "pixel ({x}, {y}), tile size {tile_size}"
                );
            }
        }
    }
}

#[test]
fn a_pixel_that_takes_more_samples_gets_them_all_and_they_are_counted() {
    let mut film = BoxFilm::new(7, 5);
    let stats = run(
        &UnevenPattern { spp: 2 },
        &mut film,
        &FilmPosition,
        &RenderSettings::new(3).with_tile_size(3),
    )
    .expect("valid settings");
    // Four even columns of 2 samples, three odd ones of 8, five rows.
    assert_eq!(stats.samples, 5 * (4 * 2 + 3 * 8));
    for y in 0..5 {
        for x in 0..7 {
            let want = if x % 2 == 0 { 2 } else { 8 };
            assert_eq!(film.count(x, y), want, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn centre_samples_see_the_pixel_centres() {
    let mut film = BoxFilm::new(6, 4);
    run(
        &CentrePattern { spp: 2 },
        &mut film,
        &FilmPosition,
        &RenderSettings::new(0),
    )
    .expect("valid settings");
    let image = film.image();
    for y in 0..4 {
        for x in 0..6 {
            let want = Vec3::new(x as f32 + 0.5, y as f32 + 0.5, 1.0);
            assert_eq!(image.get(x, y), want, "pixel ({x}, {y})");
        }
    }
}

#[test]
fn random_samples_stay_inside_their_pixel() {
    // Each offset is in [0, 1)², so the mean film position of pixel (x, y) lies in
    // [x, x + 1) × [y, y + 1); a swapped axis or a missing offset would leave it.
    let mut film = BoxFilm::new(9, 7);
    run(
        &UniformPattern { spp: 8 },
        &mut film,
        &FilmPosition,
        &RenderSettings::new(4),
    )
    .expect("valid settings");
    let image = film.image();
    for y in 0..7 {
        for x in 0..9 {
            let p = image.get(x, y);
            let inside = (x as f32..x as f32 + 1.0).contains(&p.x)
                && (y as f32..y as f32 + 1.0).contains(&p.y);
            assert!(inside, "pixel ({x}, {y}) averages film point {p}");
        }
    }
}
