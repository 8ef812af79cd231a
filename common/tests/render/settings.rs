//! Bad settings are refused with a sentence, before anything is rendered.

use drt_common::glam::UVec2;
use drt_common::render::{PixelRect, RenderError, RenderSettings};

use super::films::BoxFilm;
use super::scenes::{FilmPosition, UniformPattern, run};

fn error_of(film: &mut BoxFilm, spp: u32, settings: RenderSettings) -> RenderError {
    match run(&UniformPattern { spp }, film, &FilmPosition, &settings) {
        Ok(stats) => panic!("rendered {stats:?} where an error was due"),
        Err(e) => e,
    }
}

#[test]
fn empty_images_and_zero_samples_are_refused() {
    let settings = RenderSettings::new(0);
    let e = error_of(&mut BoxFilm::new(0, 5), 1, settings);
    assert!(matches!(e, RenderError::EmptyImage { .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "the image is 0×5 pixels: it needs at least one of each"
    );
    let e = error_of(&mut BoxFilm::new(4, 0), 1, settings);
    assert!(matches!(e, RenderError::EmptyImage { .. }), "{e}");
    let mut film = BoxFilm::new(4, 4);
    let e = error_of(&mut film, 0, settings);
    assert!(matches!(e, RenderError::NoSamples), "{e}");
    assert!(e.to_string().contains("0 samples per pixel"), "{e}");
    assert!(film.counts.iter().all(|&c| c == 0), "nothing rendered");
}

#[test]
fn zero_tiles_zero_threads_and_bad_crops_are_refused() {
    let mut film = BoxFilm::new(4, 4);
    let settings = RenderSettings::new(0);
    let e = error_of(&mut film, 1, settings.with_tile_size(0));
    assert!(matches!(e, RenderError::EmptyTiles), "{e}");
    let e = error_of(&mut film, 1, settings.with_threads(0));
    assert!(matches!(e, RenderError::NoThreads), "{e}");
    let outside = PixelRect {
        min: UVec2::new(1, 1),
        max: UVec2::new(5, 3),
    };
    let e = error_of(&mut film, 1, settings.with_crop(outside));
    assert_eq!(
        e.to_string(),
        "the crop window (1, 1)..(5, 3) leaves the 4×4 image"
    );
    let empty = PixelRect {
        min: UVec2::new(2, 1),
        max: UVec2::new(2, 3),
    };
    let e = error_of(&mut film, 1, settings.with_crop(empty));
    assert!(matches!(e, RenderError::EmptyCrop { .. }), "{e}");
    assert!(film.counts.iter().all(|&c| c == 0), "nothing rendered");
}
