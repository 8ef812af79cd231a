//! Refinement: more samples where the pixels are noisiest, weighted so that the average stays
//! the lecture's.
//!
//! A uniform count spends as much on a flat wall as on the edge of a light, yet the error of an
//! image at a few hundred samples per pixel sits mostly on a few high-contrast edges: in the
//! Cornell box, a few hundred pixels on the visible light's edge hold nine tenths of it. The
//! refinement measures where the error is and spends samples there (adaptive supersampling in the
//! tradition of Whitted 1980 and Mitchell 1987, with the error estimated from two pilots):
//!
//! 1. **Two pilots** of about `spp/16` samples per pixel ([`pilot_spp`]), with seeds of their
//!    own, so their noise is independent of each other and of the image. Half the squared
//!    difference of a pixel's two values estimates its variance ([`SampleMap::from_pilots`]).
//! 2. **The map:** each pixel takes the smallest power of four times `spp` that brings its
//!    predicted variance, smoothed over the pixels its samples reach, down to the image's mean,
//!    at most `refine` times `spp`. Powers of four keep a square count square.
//! 3. **The render:** each pixel takes its count ([`Refined`]), and its samples are splatted with
//!    their weight divided by its factor ([`RefinedFilm`]). Without that, a pixel with 16 times
//!    the samples would pull its neighbours' averages toward its own value; with it, every part of
//!    a filter's footprint counts in proportion to its area, as at a uniform count.
//!
//! The pilots are not part of the image: the map is decided by samples the image does not use,
//! so, given the map, the image's estimate is the same weighted average as a uniform render's.

mod film;
mod map;
mod pattern;

use drt_common::render::Filter;

pub use film::RefinedFilm;
pub use map::SampleMap;
pub use pattern::Refined;

/// How far a pixel's variance is averaged for the map: as far as a sample reaches through
/// `filter`. A sample of pixel `p` weighs in pixel `p + k` when that pixel's centre lies within
/// the radius `r` of it, which some point of `p` manages while `k − 1/2 < r`: the largest such `k`
/// is `⌈r + 1/2⌉ − 1` (0 for the box, 1 for the tent and pbrt's Gaussian of radius 3/2).
#[must_use]
pub fn reach(filter: &impl Filter) -> u32 {
    ((filter.radius().max_element() + 0.5).ceil() as u32).saturating_sub(1)
}

/// The pilots' samples per pixel: `(⌊√spp⌋/4)²`, at least 1. That is a sixteenth of a square
/// `spp` whose side divides by 4, and always a square, as stratified dimensions need.
#[must_use]
pub fn pilot_spp(spp: u32) -> u32 {
    (spp.isqrt() / 4).max(1).pow(2)
}

/// The pilots' seeds, distinct from the image's `seed` and from each other.
#[must_use]
pub fn pilot_seeds(seed: u64) -> [u64; 2] {
    [1, 2].map(|pilot| drt_common::rng::stream_key(seed, &[u64::MAX, pilot]))
}

#[cfg(test)]
mod tests {
    use super::{pilot_spp, reach};
    use crate::filter::{FilterName, Gaussian};
    use glam::Vec2;

    #[test]
    fn the_reach_of_each_filter() {
        let reaches = FilterName::ALL.map(|name| reach(&name.build()));
        // Box 1/2, tent 1, Gaussian 3/2, Mitchell 2, Lanczos 3.
        assert_eq!(
            reaches,
            [0, 1, 1, 2, 3],
            "reaches of the filters of FilterName::ALL"
        );
        // The Cornell box's Gaussian, radius 2; and a radius just past a half-integer.
        assert_eq!(
            reach(&Gaussian::new(Vec2::splat(2.0), 0.5)),
            2,
            "reach of a Gaussian of radius 2"
        );
        assert_eq!(
            reach(&Gaussian::new(Vec2::new(1.0, 1.51), 0.5)),
            2,
            "reach of a Gaussian of radius (1, 1.51)"
        );
    }

    #[test]
    fn the_pilots_take_a_square_near_a_sixteenth() {
        for (spp, pilot) in [
            (1, 1),
            (16, 1),
            (36, 1),
            (64, 4),
            (100, 4),
            (256, 16),
            (200, 9),
        ] {
            assert_eq!(pilot_spp(spp), pilot, "pilot samples per pixel for {spp}");
        }
    }
}
