//! The weighted-average film: splatting reaches every pixel within the radius, tiles merge into
//! the same sums as one accumulator, the box filter is the plain average, and a filter with
//! negative lobes never yields NaN or a quotient by a vanishing Σ f.

use ch03_antialiasing::film::{FilteredFilm, GUARD, PixelSums, resolve};
use ch03_antialiasing::filter::{AnyFilter, BoxFilter, FilterName, Tent};
use drt_common::render::{Film, Filter, PixelRect};
use glam::{UVec2, Vec2, Vec3};

fn whole(resolution: UVec2) -> PixelRect {
    PixelRect {
        min: UVec2::ZERO,
        max: resolution,
    }
}

/// `film` after one sample at `p`.
fn splatted_once(resolution: UVec2, p: Vec2) -> FilteredFilm<Tent> {
    let mut film = FilteredFilm::new(resolution, Tent::new(Vec2::new(1.5, 1.0)));
    let mut tile = film.tile(whole(resolution));
    film.add_sample(&mut tile, p.floor().as_uvec2(), p, Vec3::ONE);
    film.merge(tile);
    film
}

#[test]
fn a_sample_reaches_every_pixel_centre_within_the_radius() {
    let resolution = UVec2::new(8, 6);
    // Inside, and by the image's edges and corners, where the splat is clipped to the image: a
    // clip one pixel too wide would spill into the next row's first pixel, or past the end.
    let points = [
        (3.2, 2.7),
        (7.9, 2.7),
        (0.05, 0.3),
        (7.95, 5.95),
        (4.5, 5.9),
    ];
    for p in points.map(|(x, y)| Vec2::new(x, y)) {
        let film = splatted_once(resolution, p);
        for y in 0..resolution.y {
            for x in 0..resolution.x {
                let offset = p - (UVec2::new(x, y).as_vec2() + 0.5);
                let within = offset.x.abs() <= 1.5 && offset.y.abs() <= 1.0;
                let weight = film.sums(x, y).weight;
                let expected = film.filter().evaluate(offset);
                assert_eq!(
                    weight,
                    if within { expected } else { 0.0 },
                    "weight of pixel ({x}, {y}) after one sample at {p}"
                );
            }
        }
    }
    let p = Vec2::new(3.2, 2.7);
    let film = splatted_once(resolution, p);
    // Columns 2, 3, 4 (centres 2.5, 3.5, 4.5 within 1.5 of 3.2) and rows 2, 3 (2.5, 3.5 within 1
    // of 2.7, 1.5 is not) have weight.
    assert!(
        film.sums(2, 2).weight > 0.0 && film.sums(4, 3).weight > 0.0,
        "expected weight in pixels (2, 2) and (4, 3), got {} and {}",
        film.sums(2, 2).weight,
        film.sums(4, 3).weight
    );
    assert_eq!(
        film.sums(1, 2).weight,
        0.0,
        "weight of pixel (1, 2), whose centre is 1.7 from the sample in x"
    );
    assert_eq!(
        film.sums(3, 1).weight,
        0.0,
        "weight of pixel (3, 1), whose centre is 1.2 from the sample in y"
    );
}

#[test]
fn tiles_with_margins_merge_into_the_same_sums_as_one_tile() {
    let resolution = UVec2::new(9, 7);
    let filter = FilterName::Lanczos.build();
    let samples: Vec<(Vec2, Vec3)> = (0..200)
        .map(|i| {
            let t = i as f32;
            let p = Vec2::new((t * 0.618_034).fract() * 9.0, (t * 0.414_214).fract() * 7.0);
            (p, Vec3::splat((t * 0.1).sin().abs()))
        })
        .collect();
    let mut one = FilteredFilm::new(resolution, filter);
    let mut tile = one.tile(whole(resolution));
    for &(p, l) in &samples {
        one.add_sample(&mut tile, p.floor().as_uvec2(), p, l);
    }
    one.merge(tile);

    let mut tiled = FilteredFilm::new(resolution, filter);
    let mut tiles = Vec::new();
    for (min, max) in [
        ((0, 0), (4, 4)),
        ((4, 0), (9, 4)),
        ((0, 4), (4, 7)),
        ((4, 4), (9, 7)),
    ] {
        let rect = PixelRect {
            min: UVec2::new(min.0, min.1),
            max: UVec2::new(max.0, max.1),
        };
        let mut t = tiled.tile(rect);
        assert!(
            t.rect().min.cmple(rect.min).all() && t.rect().max.cmpge(rect.max).all(),
            "tile of {rect:?}: expected its rectangle with margins to contain it, got {:?}",
            t.rect()
        );
        for &(p, l) in &samples {
            if rect.contains(p.floor().as_uvec2()) {
                tiled.add_sample(&mut t, p.floor().as_uvec2(), p, l);
            }
        }
        tiles.push(t);
    }
    for t in tiles {
        tiled.merge(t);
    }
    for y in 0..resolution.y {
        for x in 0..resolution.x {
            let (a, b) = (one.sums(x, y), tiled.sums(x, y));
            assert!(
                (a.weight - b.weight).abs() < 1e-5,
                "pixel ({x}, {y}): expected the tiled weight sum within 1e-5 of one tile's, got \
                 {b:?} against {a:?}"
            );
            assert!(
                (a.weighted - b.weighted).abs().max_element() < 1e-5,
                "pixel ({x}, {y}): expected the tiled weighted sum within 1e-5 of one tile's, got \
                 {} against {}",
                b.weighted,
                a.weighted
            );
        }
    }
}

#[test]
fn the_box_filter_is_the_plain_average_of_a_pixels_samples() {
    let resolution = UVec2::new(3, 3);
    let mut film = FilteredFilm::new(resolution, BoxFilter::default());
    let mut tile = film.tile(whole(resolution));
    for (p, l) in [(1.2, 0.2), (1.7, 0.6), (1.5, 1.0)] {
        film.add_sample(&mut tile, UVec2::ONE, Vec2::new(p, 1.4), Vec3::splat(l));
    }
    film.merge(tile);
    let image = film.image();
    assert!(
        (image.get(1, 1).x - 0.6).abs() < 1e-6,
        "pixel (1, 1) under the box filter: expected the average 0.6 ± 1e-6, got {}",
        image.get(1, 1).x
    );
    assert_eq!(
        image.get(0, 1),
        Vec3::ZERO,
        "pixel (0, 1), which no sample reached"
    );
}

#[test]
fn resolve_divides_by_the_weight_sum() {
    let mut sums = PixelSums::default();
    sums.add(2.0, Vec3::splat(1.0));
    sums.add(-0.5, Vec3::splat(4.0));
    // (2·1 − 0.5·4) / (2 − 0.5) = 0 / 1.5.
    assert_eq!(
        resolve(&sums),
        Vec3::ZERO,
        "resolve of (2·1 − 0.5·4) / (2 − 0.5)"
    );
    let mut sums = PixelSums::default();
    sums.add(3.0, Vec3::splat(0.5));
    sums.add(1.0, Vec3::splat(1.0));
    assert!(
        (resolve(&sums).x - 0.625).abs() < 1e-7,
        "resolve of (3·0.5 + 1·1) / (3 + 1): expected 0.625 ± 1e-7, got {}",
        resolve(&sums).x
    );
    assert_eq!(
        resolve(&PixelSums::default()),
        Vec3::ZERO,
        "a pixel no sample reached"
    );
}

#[test]
fn a_vanishing_weight_sum_falls_back_to_absolute_weights() {
    // Adversarial: two samples whose weights cancel, Σ f = 0 exactly, Σ |f| = 2. The plain
    // quotient would be 0/0 or (with a rounding residue) huge; the guard averages with |f|.
    let mut sums = PixelSums::default();
    sums.add(1.0, Vec3::splat(1.0));
    sums.add(-1.0, Vec3::splat(0.0));
    assert_eq!(
        resolve(&sums),
        Vec3::splat(0.5),
        "resolve of weights 1 and −1: the average with |f|"
    );
    // Just below the guard's threshold: still the fallback, still finite and within [0, 1].
    let mut sums = PixelSums::default();
    sums.add(1.0, Vec3::ONE);
    sums.add(-(1.0 - GUARD / 4.0), Vec3::splat(0.2));
    let v = resolve(&sums);
    assert!(
        v.is_finite() && v.x > 0.2 && v.x < 1.0,
        "resolve just below the guard's threshold: expected a finite value in (0.2, 1), got {v}"
    );
}

#[test]
fn negative_lobes_never_give_a_non_finite_pixel() {
    // Lanczos samples placed where the weights of pixel (4, 4) cancel: at offsets x = 0 and at
    // x = ±1.5 (in the negative lobe), with the second lobe's weight scaled by its count until
    // Σ f ≈ 0 for that pixel; every other pixel sees a mix of signs too.
    let filter: AnyFilter = FilterName::Lanczos.build();
    let resolution = UVec2::splat(9);
    let centre = Vec2::splat(4.5);
    let w0 = filter.evaluate(Vec2::ZERO);
    let w1 = filter.evaluate(Vec2::new(1.5, 0.0));
    assert!(
        w1 < 0.0,
        "Lanczos at (1.5, 0): expected a negative weight, got {w1}"
    );
    let copies = (w0 / -w1).round() as u32;
    let mut film = FilteredFilm::new(resolution, filter);
    let mut tile = film.tile(whole(resolution));
    film.add_sample(&mut tile, UVec2::splat(4), centre, Vec3::ONE);
    for i in 0..copies {
        let side = if i % 2 == 0 { 1.5 } else { -1.5 };
        let p = centre + Vec2::new(side, 0.0);
        film.add_sample(&mut tile, p.floor().as_uvec2(), p, Vec3::ZERO);
    }
    film.merge(tile);
    let sums = film.sums(4, 4);
    assert!(
        sums.weight.abs() < 0.1 * sums.abs_weight,
        "pixel (4, 4): expected |Σ f| below 0.1 · Σ |f|, got {sums:?}"
    );
    let image = film.image();
    for (i, p) in image.pixels().iter().enumerate() {
        assert!(p.is_finite(), "pixel {i}: expected a finite value, got {p}");
        assert!(
            p.abs().max_element() < 100.0,
            "pixel {i}: expected a value within ±100, got {p}"
        );
    }
}
