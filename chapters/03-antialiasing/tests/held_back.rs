//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.

use ch03_antialiasing::film::{FilteredFilm, PixelSums, resolve};
use ch03_antialiasing::filter::{BoxFilter, Mitchell};
use drt_common::render::{Film, Filter, PixelRect};
use glam::{UVec2, Vec2, Vec3};

/// `Mitchell::kernel`. The plausible mistake: a coefficient of the published polynomial
/// transcribed with B and C exchanged, here in the outer piece `1 ≤ |x| < 2`
/// (`(−C − 6B)|x|³ + (6C + 30B)|x|² + …`). The visible values are all at B = C = 1/3, where the
/// exchange changes nothing, and at B = 1, C = 0 only `k(0)` of the inner piece is checked. Two
/// members of the family have closed forms: B = 1, C = 0 is the cubic B-spline,
/// `(3|x|³ − 6x² + 4)/6` and `(2 − |x|)³/6`; B = 0, C = 1/2 is Catmull–Rom,
/// `(3|x|³ − 5x² + 2)/2` and `(−|x|³ + 5x² − 8|x| + 4)/2`. And for every B and C the integer
/// shifts sum to 1, `Σ_k k(x − k) = 1` (the paper's condition for reproducing a constant).
#[test]
fn mitchell_is_the_published_family_for_every_b_and_c() {
    // The cubics' terms reach about 16 before the division by 6, so f32 rounds them by about
    // 1e-6; an exchanged coefficient is off by a tenth or more.
    let b_spline = Mitchell::new(1.0, 0.0);
    let catmull_rom = Mitchell::new(0.0, 0.5);
    for i in 0..=40 {
        let x = i as f32 / 20.0;
        let (spline, cr) = if x < 1.0 {
            (
                (3.0 * x.powi(3) - 6.0 * x * x + 4.0) / 6.0,
                (3.0 * x.powi(3) - 5.0 * x * x + 2.0) / 2.0,
            )
        } else {
            (
                (2.0 - x).powi(3) / 6.0,
                (-x.powi(3) + 5.0 * x * x - 8.0 * x + 4.0) / 2.0,
            )
        };
        for (name, filter, want) in [
            ("the cubic B-spline (B = 1, C = 0)", b_spline, spline),
            ("Catmull–Rom (B = 0, C = 1/2)", catmull_rom, cr),
        ] {
            for x in [x, -x] {
                let got = filter.kernel(x);
                assert!(
                    (got - want).abs() < 1e-5,
                    "k({x}) of {name}: expected {want} ± 1e-5, got {got}"
                );
            }
        }
    }
    for (b, c) in [(1.0, 0.0), (0.0, 0.5), (0.0, 1.0), (0.2, 0.7), (0.75, 0.1)] {
        let m = Mitchell::new(b, c);
        for i in 0..16 {
            let x = i as f32 / 16.0;
            let sum: f32 = (-2..=2).map(|k| m.kernel(x - k as f32)).sum();
            assert!(
                (sum - 1.0).abs() < 1e-5,
                "Σ_k k(x − k) at x = {x} for B = {b}, C = {c}: expected 1 ± 1e-5, got {sum}"
            );
        }
    }
}

/// `resolve`. The plausible mistake: the guard tests `Σ f` instead of `|Σ f|`
/// (`sums.weight >= GUARD * sums.abs_weight`), so that every pixel whose weights sum below 0 is
/// averaged with `|f|`, however far from 0 the sum is. The visible cases have `Σ f` positive or
/// cancelling; but a pixel of Mitchell's or Lanczos' film that sees mostly its negative lobes
/// has `Σ f < 0`, and then `Σ f·L / Σ f` is the lecture's value. Weights −2 (L = 1) and 1/2
/// (L = 2): `Σ f = −3/2`, 60 % of `Σ |f| = 5/2`, far above the guard; the quotient is
/// `(−2 + 1)/(−3/2) = 2/3`, the `|f|`-average would be `(2 + 1)/(5/2) = 6/5`.
#[test]
fn a_negative_weight_sum_far_from_zero_is_divided_plainly() {
    let mut sums = PixelSums::default();
    sums.add(-2.0, Vec3::splat(1.0));
    sums.add(0.5, Vec3::splat(2.0));
    let got = resolve(&sums);
    let want = Vec3::splat(2.0 / 3.0);
    assert!(
        (got - want).abs().max_element() < 1e-6,
        "resolve of weights −2 (L = 1) and 0.5 (L = 2), Σ f = −1.5 against Σ |f| = 2.5: expected \
         Σ f·L / Σ f = {want} ± 1e-6, got {got}"
    );
}

/// `resolve`. The plausible mistake: an absolute guard, `|Σ f| < GUARD`, for the relative one
/// `|Σ f| < GUARD · Σ |f|`. It agrees with the visible cases, whose weights are of order 1, but
/// the weighted average cannot depend on the weights' scale, and they have none: a tent's
/// weights near its rim, or a pixel of the refined film whose samples are scaled by `1/n`, are
/// tiny, and a wide filter's sums are large. Scaling every weight by a power of two must give the
/// same value, bit for bit in the reference: here the plain quotient of a mixed-sign pixel and
/// the `|f|`-average of a nearly cancelling one, at scales 2^−20 to 2^20.
#[test]
fn resolve_does_not_depend_on_the_scale_of_the_weights() {
    // (weight, radiance) pairs: Σ f = 3/2 of Σ |f| = 5/2, plainly divided; and Σ f = 2.5e-4 of
    // Σ |f| ≈ 2, below the guard.
    let pixels: [&[(f32, f32)]; 2] = [&[(2.0, 1.0), (-0.5, 3.0)], &[(1.0, 1.0), (-0.99975, 0.2)]];
    for pixel in pixels {
        let at_scale = |scale: f32| {
            let mut sums = PixelSums::default();
            for &(f, l) in pixel {
                sums.add(scale * f, Vec3::splat(l));
            }
            resolve(&sums)
        };
        let want = at_scale(1.0);
        for log2 in [-20, -10, 10, 20] {
            let scale = 2f32.powi(log2);
            let got = at_scale(scale);
            assert!(
                (got - want).abs().max_element() <= 1e-6 * want.abs().max_element(),
                "resolve of the weights and radiances {pixel:?} with every weight times 2^{log2}: \
                 expected the value at scale 1, {want} ± 1e-6 relative, got {got}"
            );
        }
    }
}

/// `BoxFilter::axis_weights`. The plausible mistake: the open box, `|x| < r` (`cmplt`) for
/// `|x| ≤ r`. The visible values sit at 0.49 and 0.51 of the radius ½, never on it; but a box
/// of integer radius under the centre pattern puts every sample exactly on the radius of its
/// neighbours' centres. With radius 1 a sample at the centre of pixel (1, 1) of a 3 × 3 film
/// reaches all nine pixels with weight 1; the open box leaves the eight neighbours black.
#[test]
fn the_box_filter_includes_its_radius() {
    let b = BoxFilter::new(Vec2::new(1.0, 0.5));
    for p in [
        Vec2::new(1.0, 0.5),
        Vec2::new(-1.0, -0.5),
        Vec2::new(1.0, 0.0),
        Vec2::new(0.0, -0.5),
    ] {
        assert_eq!(
            b.evaluate(p),
            1.0,
            "box of radius (1, 0.5) at {p}, on its boundary"
        );
    }
    let resolution = UVec2::splat(3);
    let mut film = FilteredFilm::new(resolution, BoxFilter::new(Vec2::ONE));
    let mut tile = film.tile(PixelRect {
        min: UVec2::ZERO,
        max: resolution,
    });
    film.add_sample(&mut tile, UVec2::ONE, Vec2::splat(1.5), Vec3::ONE);
    film.merge(tile);
    let image = film.image();
    for y in 0..3 {
        for x in 0..3 {
            assert_eq!(
                image.get(x, y),
                Vec3::ONE,
                "pixel ({x}, {y}) of a 3 × 3 film under the box of radius 1 after one sample of \
                 L = 1 at the centre (1.5, 1.5), which is within 1 of every pixel centre"
            );
        }
    }
}
