//! The sampler's dimensions: each strategy's stratification within a pixel, the decorrelation of
//! dimensions across pixels (χ² at α = 0.01, Šidák-corrected over the tests of a function), the
//! nets of the Sobol′ dimensions, and errors of a smooth integral that order the strategies as
//! the theory does.

use drt_common::render::PixelPattern;
use drt_common::rng::{StreamRng, stream_rng};
use drt_common::sampler::{Dimensions, SampleStream, Sampler, SamplerError};
use drt_common::stats::{chi_square_test, sidak_alpha};
use glam::{UVec2, Vec2};

const SEED: u64 = 2024;

/// Jittered pixel offsets in an `m × m` grid, cell `i` for sample `i`: chapter 03's stratified
/// pattern in miniature, so that the pixel's own strata are known to the tests.
#[derive(Debug)]
struct Grid {
    side: u32,
}

impl PixelPattern for Grid {
    fn samples_per_pixel(&self) -> u32 {
        self.side * self.side
    }

    fn offset(&self, _pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        use drt_common::rng::UnitInterval;
        let cell = UVec2::new(index % self.side, index / self.side).as_vec2();
        (cell + rng.unit_pair()) / self.side as f32
    }
}

/// For every sample of `pixel`: its pixel offset, then `draws` taken from its stream in order.
fn draw<T>(
    sampler: &Sampler<Grid>,
    pixel: UVec2,
    mut draws: impl FnMut(&mut SampleStream<'_>) -> T,
) -> Vec<(Vec2, T)> {
    let mut rng = stream_rng(SEED, &[u64::from(pixel.x), u64::from(pixel.y)]);
    let at_pixel = sampler.for_pixel(pixel, SEED);
    (0..sampler.samples_per_pixel())
        .map(|index| {
            let (offset, mut stream) = at_pixel.start(index, &mut rng);
            (offset, draws(&mut stream))
        })
        .collect()
}

fn sampler(side: u32, dimensions: Dimensions) -> Sampler<Grid> {
    Sampler::new(Grid { side }, dimensions).expect("a square count")
}

/// The cell of `u` in an `m × m` grid, row by row.
fn cell_2d(u: Vec2, m: u32) -> u32 {
    let c = (u * m as f32).as_uvec2().min(UVec2::splat(m - 1));
    c.y * m + c.x
}

#[test]
fn stratified_and_correlated_dimensions_put_one_sample_in_each_stratum() {
    for dimensions in [Dimensions::Stratified, Dimensions::Correlated] {
        let s = sampler(4, dimensions);
        for pixel in [UVec2::ZERO, UVec2::new(17, 3)] {
            let drawn = draw(&s, pixel, |st| (st.next_2d(), st.next_1d(), st.next_2d()));
            for which in 0..3 {
                let mut seen = [false; 16];
                for (_, (lens, time, other)) in &drawn {
                    let cell = match which {
                        0 => cell_2d(*lens, 4),
                        1 => ((time * 16.0) as u32).min(15),
                        _ => cell_2d(*other, 4),
                    };
                    assert!(
                        !seen[cell as usize],
                        "{dimensions}, dimension {which}: {cell} twice"
                    );
                    seen[cell as usize] = true;
                }
            }
        }
    }
}

/// [`Grid`] of side `side` in the even columns and `2·side` in the odd ones: a pattern that takes
/// four times the samples in some pixels.
struct UnevenGrid {
    side: u32,
}

impl UnevenGrid {
    fn side_in(&self, pixel: UVec2) -> u32 {
        if pixel.x.is_multiple_of(2) {
            self.side
        } else {
            2 * self.side
        }
    }
}

impl PixelPattern for UnevenGrid {
    fn samples_per_pixel(&self) -> u32 {
        self.side * self.side
    }

    fn samples_in(&self, pixel: UVec2) -> u32 {
        self.side_in(pixel).pow(2)
    }

    fn offset(&self, pixel: UVec2, index: u32, rng: &mut StreamRng) -> Vec2 {
        Grid {
            side: self.side_in(pixel),
        }
        .offset(pixel, index, rng)
    }
}

#[test]
fn a_pixel_with_more_samples_has_strata_and_nets_of_its_own_count() {
    for dimensions in [Dimensions::Stratified, Dimensions::Sobol] {
        let s = Sampler::new(UnevenGrid { side: 4 }, dimensions).expect("a square count");
        for (pixel, side) in [(UVec2::new(2, 5), 4), (UVec2::new(3, 5), 8)] {
            let mut rng = stream_rng(SEED, &[u64::from(pixel.x), u64::from(pixel.y)]);
            let at_pixel = s.for_pixel(pixel, SEED);
            assert_eq!(at_pixel.samples(), side * side);
            let mut seen = vec![false; (side * side) as usize];
            for index in 0..at_pixel.samples() {
                let (_, mut stream) = at_pixel.start(index, &mut rng);
                let cell = cell_2d(stream.next_2d(), side) as usize;
                assert!(!seen[cell], "{dimensions} at {pixel}: stratum {cell} twice");
                seen[cell] = true;
            }
        }
    }
}

#[test]
fn sobol_dimensions_are_nets_in_every_pixel() {
    let s = sampler(4, Dimensions::Sobol);
    for pixel in [UVec2::ZERO, UVec2::new(5, 9)] {
        let drawn = draw(&s, pixel, |st| (st.next_2d(), st.next_2d(), st.next_1d()));
        for which in 0..2 {
            // Every split of 4 bits into x and y: boxes of 2^-a × 2^-(4-a) hold one point each.
            for a in 0..=4u32 {
                let mut seen = [false; 16];
                for (_, pair) in &drawn {
                    let u = if which == 0 { pair.0 } else { pair.1 };
                    let (cx, cy) = (
                        (u.x * (1 << a) as f32) as u32,
                        (u.y * (1 << (4 - a)) as f32) as u32,
                    );
                    let cell = (cx << (4 - a)) | cy;
                    assert!(
                        !seen[cell as usize],
                        "pixel {pixel}, dimension {which}, split {a}"
                    );
                    seen[cell as usize] = true;
                }
            }
        }
        let mut seen = [false; 16];
        for (_, (_, _, t)) in &drawn {
            let cell = (t * 16.0) as usize;
            assert!(
                !std::mem::replace(&mut seen[cell], true),
                "1-D: {cell} twice"
            );
        }
    }
}

/// Each Sobol′ dimension of each pixel has a scramble of its own: the sorted values of a
/// dimension, one per sixteenth of [0, 1) whatever the scramble, sit at different places within
/// their sixteenths from dimension to dimension and from pixel to pixel. One scramble shared by
/// all would give them all the same sorted values, and correlate every dimension with the next.
#[test]
fn sobol_dimensions_are_scrambled_apart() {
    let s = sampler(4, Dimensions::Sobol);
    let sorted = |mut values: Vec<f32>| {
        values.sort_by(f32::total_cmp);
        values
    };
    let mut seen: Vec<Vec<f32>> = Vec::new();
    for pixel in [UVec2::ZERO, UVec2::new(5, 9)] {
        let drawn = draw(&s, pixel, |st| (st.next_1d(), st.next_1d(), st.next_2d()));
        let dimensions = [
            drawn.iter().map(|(_, d)| d.0).collect(),
            drawn.iter().map(|(_, d)| d.1).collect(),
            drawn.iter().map(|(_, d)| d.2.x).collect(),
            drawn.iter().map(|(_, d)| d.2.y).collect(),
        ];
        for (which, values) in dimensions.into_iter().enumerate() {
            let values = sorted(values);
            assert!(
                !seen.contains(&values),
                "pixel {pixel}, dimension {which}: the same values as another"
            );
            seen.push(values);
        }
    }
}

/// Over many pixels, the lens stratum that goes with pixel stratum `i` is uniform when the strata
/// are shuffled, and always stratum `i` when they are not: the correlation Cook, Porter &
/// Carpenter's shuffle removes.
#[test]
fn shuffled_strata_pair_every_lens_stratum_with_every_pixel_stratum() {
    let pixels: Vec<UVec2> = (0..1600).map(|i| UVec2::new(i % 40, i / 40)).collect();
    let alpha = sidak_alpha(0.01, 3);
    let paired_with_first = |dimensions| {
        let s = sampler(4, dimensions);
        let mut counts = vec![0u64; 16];
        for &pixel in &pixels {
            let drawn = draw(&s, pixel, |st| st.next_2d());
            counts[cell_2d(drawn[0].1, 4) as usize] += 1;
        }
        counts
    };
    let expected = vec![pixels.len() as f64 / 16.0; 16];
    for dimensions in [Dimensions::Stratified, Dimensions::Sobol] {
        let test = chi_square_test(&paired_with_first(dimensions), &expected).expect("a test");
        assert!(test.accepts(alpha), "{dimensions}: {test:?}");
    }
    let correlated = paired_with_first(Dimensions::Correlated);
    assert_eq!(
        correlated[0],
        pixels.len() as u64,
        "always the first stratum"
    );
}

/// Two dimensions of one sample are shuffled by different permutations: the stratum of the
/// second given the first is uniform over pixels.
#[test]
fn consecutive_dimensions_are_shuffled_apart() {
    let s = sampler(4, Dimensions::Stratified);
    let mut same = 0u64;
    let mut total = 0u64;
    for i in 0..400 {
        let drawn = draw(&s, UVec2::new(i, 7), |st| (st.next_1d(), st.next_1d()));
        for (_, (a, b)) in drawn {
            total += 1;
            same += u64::from((a * 16.0) as u32 == (b * 16.0) as u32);
        }
    }
    // Independent shuffles agree with probability 1/16: a binomial count of mean 400 and
    // standard deviation 19.4 (400 × 16 samples); identical shuffles would give all 6400.
    let mean = total as f64 / 16.0;
    let sd = (total as f64 * (1.0 / 16.0) * (15.0 / 16.0)).sqrt();
    assert!(
        (same as f64 - mean).abs() < 4.0 * sd,
        "{same} of {total} agree"
    );
}

/// Samples per pixel and pixels of the smooth-integral tests.
const N: u32 = 16;
const PIXELS: u32 = 2000;

/// The RMSE over [`PIXELS`] pixels of the estimate of `∫∫ x·y = 1/4` from [`N`] samples of the
/// 2-D dimension that follows `skipped` others (alternately 2-D and 1-D) under `dimensions`.
fn smooth_integral_rmse(dimensions: Dimensions, skipped: u32) -> f64 {
    let s = sampler(4, dimensions);
    let squared: f64 = (0..PIXELS)
        .map(|i| {
            let drawn = draw(&s, UVec2::new(i % 50, i / 50), |st| {
                for d in 0..skipped {
                    if d % 2 == 0 {
                        st.next_2d();
                    } else {
                        st.next_1d();
                    }
                }
                st.next_2d()
            });
            let estimate = drawn.iter().map(|(_, u)| f64::from(u.x * u.y)).sum::<f64>();
            (estimate / f64::from(N) - 0.25).powi(2)
        })
        .sum();
    (squared / f64::from(PIXELS)).sqrt()
}

/// The interval that holds the RMSE of independent samples with probability 99.9 %: σ/√n with
/// σ² = 7/144, scaled by the 0.05 % and 99.95 % points of √(χ²_k/k) (k = [`PIXELS`]) by the
/// Wilson–Hilferty approximation.
fn independent_interval() -> (f64, f64) {
    let predicted = (7.0 / 144.0 / f64::from(N)).sqrt();
    let k = f64::from(PIXELS);
    let bound = |z: f64| {
        (1.0 - 2.0 / (9.0 * k) + z * (2.0 / (9.0 * k)).sqrt())
            .powi(3)
            .sqrt()
    };
    (predicted * bound(-3.29), predicted * bound(3.29))
}

/// The mean over a pixel of `f(lens) = x·y` (exactly 1/4), estimated in 2000 pixels: the RMSE of
/// independent samples lies in its 99.9 % interval; stratified and Sobol′ samples fall below that
/// interval's lower end, as stratification of a smooth integrand must.
#[test]
fn the_strategies_order_the_error_of_a_smooth_integral_as_the_theory_does() {
    let (low, high) = independent_interval();
    let independent = smooth_integral_rmse(Dimensions::Independent, 0);
    assert!(
        (low..high).contains(&independent),
        "{independent} outside [{low}, {high}]"
    );
    for dimensions in [Dimensions::Stratified, Dimensions::Sobol] {
        let error = smooth_integral_rmse(dimensions, 0);
        assert!(error < low, "{dimensions}: {error} not below {low}");
    }
}

/// The same integral in the eighth dimension, after six others were drawn (a lens, a time, two
/// light samples, …): stratified and Sobol′ dimensions stay below independent sampling's 99.9 %
/// interval, and as good as in the first dimension within four standard deviations of the RMSE
/// ratio.
#[test]
fn later_dimensions_stay_as_good_as_the_first() {
    let (low, _) = independent_interval();
    for dimensions in [Dimensions::Stratified, Dimensions::Sobol] {
        let (first, eighth) = (
            smooth_integral_rmse(dimensions, 0),
            smooth_integral_rmse(dimensions, 6),
        );
        assert!(
            eighth < low,
            "{dimensions}: {eighth} in the eighth dimension, not below {low}"
        );
        // Each MSE is a mean over k pixels: ln MSE has a standard deviation of about √(2/k), so
        // ln(RMSE ratio) one of √(1/k); four of them bound an equal quality.
        let spread = (eighth / first).ln().abs();
        assert!(
            spread < 4.0 / f64::from(PIXELS).sqrt(),
            "{dimensions}: {first} then {eighth}"
        );
    }
}

#[test]
fn stratified_dimensions_refuse_a_count_that_is_not_a_square() {
    #[derive(Debug)]
    struct Eight;
    impl PixelPattern for Eight {
        fn samples_per_pixel(&self) -> u32 {
            8
        }
        fn offset(&self, _: UVec2, _: u32, _: &mut StreamRng) -> Vec2 {
            Vec2::splat(0.5)
        }
    }
    for (dimensions, name) in [
        (Dimensions::Stratified, "stratified"),
        (Dimensions::Correlated, "correlated"),
    ] {
        let e = Sampler::new(Eight, dimensions).unwrap_err();
        assert_eq!(
            e,
            SamplerError::NotSquare {
                dimensions,
                spp: 8,
                below: 4,
                above: 9
            }
        );
        // The message names the strategy as the command line spells it.
        assert_eq!(
            e.to_string(),
            format!(
                "{name} samples need a square number of samples per pixel (1, 4, 9, 16, …) for \
                 their 2-D strata, not 8; the nearest are 4 and 9"
            )
        );
    }
    for dimensions in [Dimensions::Independent, Dimensions::Sobol] {
        assert!(Sampler::new(Eight, dimensions).is_ok(), "{dimensions}");
    }
}

#[test]
fn every_draw_lies_in_the_unit_square_and_counts_its_dimension() {
    for dimensions in Dimensions::ALL {
        let s = sampler(8, dimensions);
        for pixel in [UVec2::ZERO, UVec2::new(1000, 1000)] {
            for (_, (a, b, d)) in draw(&s, pixel, |st| {
                let a = st.next_2d();
                let b = st.next_1d();
                (a, b, st.dimension())
            }) {
                assert!(
                    a.cmpge(Vec2::ZERO).all() && a.cmplt(Vec2::ONE).all(),
                    "{dimensions}: {a}"
                );
                assert!((0.0..1.0).contains(&b), "{dimensions}: {b}");
                assert_eq!(d, 3, "the pixel, then two dimensions");
            }
        }
    }
}

#[test]
fn skipping_to_a_dimension_draws_what_drawing_up_to_it_would() {
    // Sobol′ points depend on the dimension and the sample alone, not on the pixel's stream, so
    // a stream that skips to dimension 5 must draw exactly what one that drew 1 to 4 draws next.
    let s = sampler(4, Dimensions::Sobol);
    let pixel = UVec2::new(3, 7);
    let drawn = draw(&s, pixel, |st| {
        for _ in 1..5 {
            st.next_2d();
        }
        st.next_2d()
    });
    let skipped = draw(&s, pixel, |st| {
        st.skip_to(5);
        let at_five = st.dimension();
        // Back to an earlier dimension changes nothing: dimension 5 is still the next.
        st.skip_to(2);
        (at_five, st.dimension(), st.next_2d())
    });
    for ((_, a), (_, (at_five, after_back, b))) in drawn.iter().zip(&skipped) {
        assert_eq!(
            (*at_five, *after_back),
            (5, 5),
            "the next dimension after skipping"
        );
        assert_eq!(
            a, b,
            "dimension 5 drawn directly and after dimensions 1 to 4"
        );
    }
}
