//! Refinement: a pixel that takes more samples counts no more in its neighbours' averages, so a
//! refined image converges to the same filtered values as a uniform one, only faster where the
//! samples went; and a refined render is as reproducible as any.

use ch03_antialiasing::coverage::HalfPlane;
use ch03_antialiasing::experiment::filtered_reference::filtered_coverage;
use ch03_antialiasing::film::FilteredFilm;
use ch03_antialiasing::filter::FilterName;
use ch03_antialiasing::pattern::Sobol;
use ch03_antialiasing::refine::{Refined, RefinedFilm, SampleMap, reach};
use drt_common::output::LinearImage;
use drt_common::render::{Film, PixelPattern, PixelRect};
use drt_common::rng::stream_rng;
use glam::{DVec2, UVec2, Vec2, Vec3};

const SIZE: u32 = 20;

/// Every fifth pixel along both axes, from (2, 2): isolated pixels, 1 in 25.
fn dense(pixel: UVec2) -> bool {
    pixel.x % 5 == 2 && pixel.y % 5 == 2
}

/// A map that gives the pixels of [`dense`] sixteen times the samples: pilots that differ there
/// alone, so that their variance is 25 times the image's mean.
fn sparse_map() -> SampleMap {
    let a = LinearImage::new(SIZE, SIZE);
    let mut b = LinearImage::new(SIZE, SIZE);
    for y in 0..SIZE {
        for x in 0..SIZE {
            if dense(UVec2::new(x, y)) {
                b.set(x, y, Vec3::ONE);
            }
        }
    }
    SampleMap::from_pilots(&a, &b, 0, 16)
}

/// The image of the scene that is 1 inside `edge`, through `film`, with `pattern`'s samples.
fn splat_edge(film: &mut impl Film, pattern: &impl PixelPattern, edge: &HalfPlane) -> LinearImage {
    let whole = PixelRect {
        min: UVec2::ZERO,
        max: UVec2::splat(SIZE),
    };
    let mut tile = film.tile(whole);
    for y in 0..SIZE {
        for x in 0..SIZE {
            let pixel = UVec2::new(x, y);
            let mut rng = stream_rng(7, &[u64::from(x), u64::from(y)]);
            for index in 0..pattern.samples_in(pixel) {
                let p = pixel.as_vec2() + pattern.offset(pixel, index, &mut rng);
                let inside = edge.contains(p.as_dvec2());
                film.add_sample(
                    &mut tile,
                    pixel,
                    p,
                    Vec3::splat(f32::from(u8::from(inside))),
                );
            }
        }
    }
    film.merge(tile);
    film.image()
}

/// The edge through the Gaussian, with `pattern`'s samples: at the uniform count, and refined
/// by `map`.
fn uniform_and_refined(map: &SampleMap, pattern: &Sobol, edge: &HalfPlane) -> [LinearImage; 2] {
    let (resolution, filter) = (UVec2::splat(SIZE), FilterName::Gaussian.build());
    let uniform = splat_edge(&mut FilteredFilm::new(resolution, filter), pattern, edge);
    let refined = splat_edge(
        &mut RefinedFilm::new(FilteredFilm::new(resolution, filter), map),
        &Refined::new(pattern, map),
        edge,
    );
    [uniform, refined]
}

/// The RMSE of `image` against the exact Gaussian-filtered edge.
fn rmse(image: &LinearImage, edge: &HalfPlane) -> f64 {
    let filter = FilterName::Gaussian.build();
    let mut sum = 0.0;
    for y in 0..SIZE {
        for x in 0..SIZE {
            let exact = filtered_coverage(&filter, edge, UVec2::splat(SIZE), x, y);
            sum += (f64::from(image.get(x, y).x) - exact).powi(2);
        }
    }
    (sum / f64::from(SIZE * SIZE)).sqrt()
}

#[test]
fn the_map_gives_sixteen_times_the_samples_to_the_noisy_pixels_alone() {
    let map = sparse_map();
    for y in 0..SIZE {
        for x in 0..SIZE {
            let pixel = UVec2::new(x, y);
            assert_eq!(
                map.factor(pixel),
                if dense(pixel) { 16 } else { 1 },
                "factor of pixel {pixel}"
            );
        }
    }
}

#[test]
fn a_refined_edge_is_closer_to_the_exact_image_than_a_uniform_one() {
    // The refined image has every sample of the uniform one and more. Weighted by 1/16, the dense
    // pixels' samples keep their neighbours' averages unbiased, so the error can only shrink;
    // at full weight they would pull each neighbour toward their own pixel's value, an error of
    // several hundredths on the edge against the uniform image's thousandths.
    let map = sparse_map();
    let pattern = Sobol::new(64, 3);
    for degrees in [10.0, 37.0, 81.0] {
        // Through the dense pixel (12, 12), off its centre.
        let edge = HalfPlane::through(
            DVec2::new(12.3, 12.6),
            DVec2::from_angle(f64::to_radians(degrees)),
        );
        let [uniform, refined] = uniform_and_refined(&map, &pattern, &edge);
        let (uniform, refined) = (rmse(&uniform, &edge), rmse(&refined, &edge));
        assert!(
            refined < uniform,
            "edge at {degrees}°: expected the refined RMSE below the uniform one, {uniform:.2e}, \
             got {refined:.2e}"
        );
    }
}

#[test]
fn a_uniform_map_changes_no_bit_of_the_image() {
    let map = SampleMap::uniform(UVec2::splat(SIZE));
    let pattern = Sobol::new(16, 5);
    let edge = HalfPlane::through(DVec2::new(9.1, 10.6), DVec2::from_angle(0.4));
    let [plain, refined] = uniform_and_refined(&map, &pattern, &edge);
    assert_eq!(
        plain.bits(),
        refined.bits(),
        "bits of the image refined by a uniform map against the plain image"
    );
}

#[test]
fn a_sample_of_a_refined_pixel_weighs_one_over_its_factor() {
    // Under the tent (radius 1), the centre (2.5, 2.5) of the dense pixel (2, 2) sees a sample
    // of value 1 in its own pixel at distance 0.4 and one of value 3 in the sparse pixel (3, 2) at
    // 0.6. Their weights are 0.6/16 and 0.4: the value is (0.0375 + 1.2)/0.4375, not the
    // unrefined (0.6 + 1.2)/1.
    let map = sparse_map();
    let filter = FilterName::Tent.build();
    let mut film = RefinedFilm::new(FilteredFilm::new(UVec2::splat(SIZE), filter), &map);
    let mut tile = film.tile(PixelRect {
        min: UVec2::ZERO,
        max: UVec2::splat(SIZE),
    });
    film.add_sample(
        &mut tile,
        UVec2::new(2, 2),
        Vec2::new(2.9, 2.5),
        Vec3::splat(1.0),
    );
    film.add_sample(
        &mut tile,
        UVec2::new(3, 2),
        Vec2::new(3.1, 2.5),
        Vec3::splat(3.0),
    );
    film.merge(tile);
    let value = film.image().get(2, 2).x;
    let want = (0.6 / 16.0 + 0.4 * 3.0) / (0.6 / 16.0 + 0.4);
    assert!(
        (value - want).abs() < 1e-6,
        "pixel (2, 2): expected the weighted average {want} ± 1e-6, got {value}"
    );
}

#[test]
fn the_map_averages_as_far_as_a_sample_weighs() {
    // One sample at either edge of pixel (10, 10), at its middle height: the farthest pixel of
    // the row that it gives a weight is `reach` away, for every filter.
    let (pixel, edge) = (UVec2::splat(10), 1e-3);
    for name in FilterName::ALL {
        let filter = name.build();
        let mut farthest = 0;
        for x in [10.0 + edge, 11.0 - edge] {
            let mut film = FilteredFilm::new(UVec2::splat(SIZE), filter);
            let mut tile = film.tile(PixelRect {
                min: UVec2::ZERO,
                max: UVec2::splat(SIZE),
            });
            film.add_sample(&mut tile, pixel, Vec2::new(x, 10.5), Vec3::ONE);
            film.merge(tile);
            let image = film.image();
            for column in 0..SIZE {
                if image.get(column, 10) != Vec3::ZERO {
                    farthest = farthest.max(column.abs_diff(10));
                }
            }
        }
        assert_eq!(
            farthest,
            reach(&filter),
            "{name:?}: farthest pixel a sample weighs against reach()"
        );
    }
}
