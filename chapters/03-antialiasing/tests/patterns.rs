//! The pixel patterns: offsets stay in the pixel, strata get one sample each, the Halton radical
//! inverse has its known values, Sobol′ is a (0, m, 2)-net in every pixel, and uniform and
//! stratified offsets are uniform by a χ² test.

use ch03_antialiasing::pattern::{
    Center, Halton, PatternName, Sobol, Stratified, Uniform, radical_inverse,
    sample_halton_rotated, sample_sobol_scrambled, sample_stratified, sample_uniform,
};
use drt_common::render::PixelPattern;
use drt_common::rng::{ONE_MINUS_EPSILON, stream_rng};
use drt_common::stats::{Histogram2d, chi_square_test, sidak_alpha};
use glam::{UVec2, Vec2};

const EXTREMES: [f32; 3] = [0.0, 0.5, ONE_MINUS_EPSILON];

fn in_unit_square(p: Vec2) -> bool {
    p.cmpge(Vec2::ZERO).all() && p.cmplt(Vec2::ONE).all()
}

#[test]
fn offsets_stay_in_the_pixel_at_extreme_uniforms() {
    for &a in &EXTREMES {
        for &b in &EXTREMES {
            let u = Vec2::new(a, b);
            assert!(
                in_unit_square(sample_uniform(u)),
                "uniform offset of {u}: expected it inside [0, 1)², got {}",
                sample_uniform(u)
            );
            assert_eq!(
                sample_uniform(u),
                u,
                "uniform offset of {u}: the uniform itself"
            );
            for m in [1, 2, 3, 7, 16, 32] {
                for cell in [UVec2::ZERO, UVec2::splat(m - 1), UVec2::new(m - 1, 0)] {
                    let p = sample_stratified(cell, m, u);
                    assert!(
                        in_unit_square(p),
                        "stratified offset in cell {cell} of {m} × {m} from {u}: expected it \
                         inside [0, 1)², got {p}"
                    );
                }
            }
            for index in [0, 1, 2, 3, 100, 65_535, u32::MAX] {
                let p = sample_halton_rotated(index, u);
                assert!(
                    in_unit_square(p),
                    "Halton offset {index} rotated by {u}: expected it inside [0, 1)², got {p}"
                );
                for scrambles in [[0, 0], [u32::MAX, u32::MAX], [0, u32::MAX]] {
                    let p = sample_sobol_scrambled(index, scrambles);
                    assert!(
                        in_unit_square(p),
                        "Sobol′ offset {index} scrambled by {scrambles:?}: expected it inside \
                         [0, 1)², got {p}"
                    );
                }
            }
        }
    }
}

#[test]
fn every_pattern_keeps_every_sample_in_the_pixel() {
    for name in PatternName::ALL {
        let pattern = name.build(16, 5).unwrap();
        for pixel in [UVec2::ZERO, UVec2::new(3, 9)] {
            let mut rng = stream_rng(5, &[u64::from(pixel.x), u64::from(pixel.y)]);
            for i in 0..16 {
                let p = pattern.offset(pixel, i, &mut rng);
                assert!(
                    in_unit_square(p),
                    "{name} offset {i} in pixel {pixel}: expected it inside [0, 1)², got {p}"
                );
            }
        }
    }
}

#[test]
fn the_centre_pattern_is_the_pixel_centre() {
    let mut rng = stream_rng(1, &[]);
    for i in 0..4 {
        assert_eq!(
            Center::new(4).offset(UVec2::new(2, 3), i, &mut rng),
            Vec2::splat(0.5),
            "centre pattern, offset {i}"
        );
    }
}

#[test]
fn the_last_stratum_is_clamped_below_one() {
    // (2 + (1 − 2⁻²⁴)) / 3 rounds to 1.0 in f32 without the clamp.
    assert_eq!(
        (2.0 + ONE_MINUS_EPSILON) / 3.0,
        1.0_f32,
        "(2 + (1 − 2⁻²⁴)) / 3 in f32, the rounding the clamp is for"
    );
    let p = sample_stratified(UVec2::splat(2), 3, Vec2::splat(ONE_MINUS_EPSILON));
    assert_eq!(
        p,
        Vec2::splat(ONE_MINUS_EPSILON),
        "last stratum of 3 × 3 at the largest uniform: clamped below 1"
    );
}

#[test]
fn stratified_puts_exactly_one_sample_in_each_stratum() {
    for side in [1u32, 2, 3, 4, 8, 32] {
        let spp = side * side;
        let pattern = Stratified::new(spp).unwrap();
        let mut rng = stream_rng(9, &[u64::from(side)]);
        let mut hits = vec![0u32; spp as usize];
        for i in 0..spp {
            let p = pattern.offset(UVec2::ZERO, i, &mut rng);
            let cell = (p * side as f32).floor().as_uvec2();
            hits[(cell.y * side + cell.x) as usize] += 1;
        }
        assert!(
            hits.iter().all(|&h| h == 1),
            "{side} × {side} strata: expected one sample in each, got {hits:?}"
        );
    }
}

#[test]
fn radical_inverse_matches_known_values() {
    let base2 = [0.0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875];
    let base3 = [
        0.0,
        1.0 / 3.0,
        2.0 / 3.0,
        1.0 / 9.0,
        4.0 / 9.0,
        7.0 / 9.0,
        2.0 / 9.0,
    ];
    for (i, &want) in base2.iter().enumerate() {
        assert_eq!(
            radical_inverse(2, i as u32),
            want,
            "radical inverse of {i} in base 2"
        );
    }
    for (i, &want) in base3.iter().enumerate() {
        let got = radical_inverse(3, i as u32);
        assert!(
            (got - want).abs() < 1e-7,
            "radical inverse of {i} in base 3: expected {want} ± 1e-7, got {got}"
        );
    }
    // 1000 = 1111101000₂ mirrors to 0.0001011111₂ = 95/1024.
    assert_eq!(
        radical_inverse(2, 1000),
        95.0 / 1024.0,
        "radical inverse of 1000 in base 2: 95/1024"
    );
}

#[test]
fn halton_rotation_is_fixed_per_pixel_and_differs_between_pixels() {
    let halton = Halton::new(8, 4);
    let mut rng = stream_rng(0, &[]);
    let a = halton.offset(UVec2::new(1, 2), 3, &mut rng);
    let mut other_rng = stream_rng(1, &[]);
    assert_eq!(
        a,
        halton.offset(UVec2::new(1, 2), 3, &mut other_rng),
        "offset 3 of pixel (1, 2) with two different generators: the rotation is fixed per pixel"
    );
    assert_ne!(
        halton.shift(UVec2::new(1, 2)),
        halton.shift(UVec2::new(2, 1)),
        "rotations of pixels (1, 2) and (2, 1): expected them to differ"
    );
    // Without rotation, Halton point 1 is (1/2, 1/3).
    let p = sample_halton_rotated(1, Vec2::ZERO);
    assert!(
        (p - Vec2::new(0.5, 1.0 / 3.0)).length() < 1e-7,
        "Halton point 1 unrotated: expected (1/2, 1/3) ± 1e-7, got {p}"
    );
    let q = sample_halton_rotated(1, Vec2::new(0.75, 0.0));
    assert!(
        (q - Vec2::new(0.25, 1.0 / 3.0)).length() < 1e-6,
        "Halton point 1 rotated by (0.75, 0): expected (1/4, 1/3) ± 1e-6, got {q}"
    );
}

/// χ² of the offsets of many pixels against the uniform density, on a 17 × 17 grid (odd, so
/// that no cell edge meets a stratum edge of the 4 × 4 grid).
fn offsets_chi_square(pattern: &dyn PixelPattern) -> f64 {
    let mut histogram = Histogram2d::new(17, 17, [0.0, 0.0], [1.0, 1.0]);
    for y in 0..100u32 {
        for x in 0..100u32 {
            let pixel = UVec2::new(x, y);
            let mut rng = stream_rng(11, &[u64::from(x), u64::from(y)]);
            for i in 0..pattern.samples_per_pixel() {
                let p = pattern.offset(pixel, i, &mut rng);
                histogram.add(f64::from(p.x), f64::from(p.y));
            }
        }
    }
    assert_eq!(histogram.outside(), 0, "offsets outside the pixel");
    let total: u64 = histogram.counts().iter().sum();
    let expected = vec![total as f64 / (17.0 * 17.0); 17 * 17];
    chi_square_test(histogram.counts(), &expected)
        .unwrap()
        .p_value
}

#[test]
fn uniform_and_stratified_offsets_are_uniform_over_the_pixel() {
    // Two tests at a family-wise α = 0.01 (Šidák). 160 000 offsets each.
    let alpha = sidak_alpha(0.01, 2);
    let uniform = offsets_chi_square(&Uniform::new(16));
    let stratified = offsets_chi_square(&Stratified::new(16).unwrap());
    assert!(
        uniform >= alpha,
        "χ² of uniform offsets on a 17 × 17 grid: expected p ≥ α = {alpha:.3e} (0.01 \
         Šidák-corrected over 2 tests), got p = {uniform:.3e}"
    );
    assert!(
        stratified >= alpha,
        "χ² of stratified offsets on a 17 × 17 grid: expected p ≥ α = {alpha:.3e} (0.01 \
         Šidák-corrected over 2 tests), got p = {stratified:.3e}"
    );
}

/// Each pixel's first `2^m` Sobol′ offsets put exactly one in every elementary interval of area
/// `2^−m` (`2^a × 2^(m−a)` cells for every `a`), after the pixel's own scrambles; and two pixels
/// get different sets.
#[test]
fn sobol_is_a_0_m_2_net_in_every_pixel() {
    let pattern = Sobol::new(256, 7);
    let mut rng = stream_rng(7, &[]);
    let mut sets = Vec::new();
    for pixel in [UVec2::ZERO, UVec2::new(1, 0), UVec2::new(40, 17)] {
        let points: Vec<Vec2> = (0..256)
            .map(|i| pattern.offset(pixel, i, &mut rng))
            .collect();
        for m in [2u32, 4, 6, 8] {
            let first = &points[..1 << m];
            for a in 0..=m {
                let (columns, rows) = (1u32 << a, 1u32 << (m - a));
                let mut hits = vec![0u32; 1 << m];
                for p in first {
                    // Exact: every offset is a multiple of 2^−24.
                    let cell = (p.x * columns as f32) as u32 + columns * (p.y * rows as f32) as u32;
                    hits[cell as usize] += 1;
                }
                assert!(
                    hits.iter().all(|&h| h == 1),
                    "pixel {pixel}: first 2^{m} points in {columns} × {rows} cells: expected one \
                     in each, got {hits:?}"
                );
            }
        }
        sets.push(points);
    }
    assert_ne!(
        sets[0], sets[1],
        "pixels (0, 0) and (1, 0): expected different offsets, got the same (one scramble)"
    );
    assert_ne!(
        sets[1], sets[2],
        "pixels (1, 0) and (40, 17): expected different offsets, got the same (one scramble)"
    );
}
