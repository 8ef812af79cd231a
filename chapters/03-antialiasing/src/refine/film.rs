//! A film whose samples count less in the pixels that took more of them.

use drt_common::output::LinearImage;
use drt_common::render::{Film, PixelRect};
use glam::{UVec2, Vec2, Vec3};

use super::SampleMap;
use crate::film::{FilmTile, FilteredFilm};
use crate::filter::Separable;

/// [`FilteredFilm`] with each sample's weight divided by its pixel's factor in `map`.
#[derive(Debug, Clone)]
pub struct RefinedFilm<'m, F: Separable> {
    film: FilteredFilm<F>,
    map: &'m SampleMap,
}

impl<'m, F: Separable> RefinedFilm<'m, F> {
    /// `film`, its samples weighted by `map`.
    #[must_use]
    pub fn new(film: FilteredFilm<F>, map: &'m SampleMap) -> Self {
        Self { film, map }
    }
}

impl<F: Separable> Film for RefinedFilm<'_, F> {
    type Tile = FilmTile;

    fn resolution(&self) -> UVec2 {
        self.film.resolution()
    }

    fn tile(&self, rect: PixelRect) -> FilmTile {
        self.film.tile(rect)
    }

    // ANCHOR: add_sample
    fn add_sample(&self, tile: &mut FilmTile, pixel: UVec2, film: Vec2, radiance: Vec3) {
        let factor = self.map.factor(pixel);
        self.film
            .add_scaled_sample(tile, film, radiance, 1.0 / factor as f32);
    }
    // ANCHOR_END: add_sample

    fn merge(&mut self, tile: FilmTile) {
        self.film.merge(tile);
    }

    fn image(&self) -> LinearImage {
        self.film.image()
    }
}
