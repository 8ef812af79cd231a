//! The instants of strobed images: the lecture's one random ξ per image, reproducible for a
//! seed, different between images and between seeds, uniform and independent, inside the
//! shutter at its edges; and the midpoint variant's, in the middle of each image's share.
//!
//! Statistical checks are at fixed seeds; their bounds say how unlikely a false alarm would be
//! at random ones.

use ch05_motion_blur::shutter::Shutter;
use ch05_motion_blur::strobe::{StrobeInstants, image_time, random_xi};
use drt_common::rng::ONE_MINUS_EPSILON;

/// The seeds and images of the checks over many draws: 64 × 64 = 4096 instants.
const SEEDS: u64 = 64;
const IMAGES: u32 = 64;

/// Every ξ of [`SEEDS`] × [`IMAGES`], image after image of each seed.
fn draws() -> Vec<f32> {
    (0..SEEDS)
        .flat_map(|seed| (0..IMAGES).map(move |image| random_xi(seed, image)))
        .collect()
}

#[test]
fn each_image_has_one_random_instant_of_its_own_that_its_seed_reproduces() {
    let shutter = Shutter::new(0.5, 2.5).expect("a shutter");
    let images = 16;
    let instants = |seed: u64| -> Vec<f32> {
        (0..images)
            .map(|k| image_time(&shutter, StrobeInstants::Random, seed, k, images))
            .collect()
    };
    for seed in [0, 1, 7, 12_345] {
        let first = instants(seed);
        assert_eq!(
            first,
            instants(seed),
            "seed {seed}: the same instants again"
        );
        let mut sorted = first.clone();
        sorted.sort_by(f32::total_cmp);
        sorted.dedup();
        assert_eq!(
            sorted.len(),
            first.len(),
            "seed {seed}: distinct instants (left) against images (right), instants {first:?}"
        );
        // Not the midpoints, nor any evenly spaced grid: the gaps between them differ.
        let gaps: Vec<f32> = sorted.windows(2).map(|w| w[1] - w[0]).collect();
        let (least, most) = gaps
            .iter()
            .fold((f32::INFINITY, 0.0_f32), |(l, m), &g| (l.min(g), m.max(g)));
        assert!(
            most > 2.0 * least,
            "seed {seed}: the largest gap between instants: expected more than twice the \
             smallest, {least}, got {most} (instants {first:?})"
        );
        // Another seed moves every image.
        let other = instants(seed + 1);
        for (k, (a, b)) in first.iter().zip(&other).enumerate() {
            assert_ne!(
                a,
                b,
                "image {k}: the instants of seeds {seed} and {}, expected to differ",
                seed + 1
            );
        }
    }
    // An image's instant is its own: it does not depend on how many images share the shutter.
    for k in 0..4 {
        let of = |n| image_time(&shutter, StrobeInstants::Random, 3, k, n);
        assert_eq!(
            of(4),
            of(16),
            "image {k}: its instant among 4 images (left) and among 16 (right)"
        );
    }
}

#[test]
fn the_random_instants_are_uniform_and_independent() {
    let xis = draws();
    let n = xis.len() as f64;
    assert!(
        xis.iter().all(|&xi| (0.0..1.0).contains(&xi)),
        "expected every ξ in [0, 1), got {:?}",
        xis.iter().find(|&&xi| !(0.0..1.0).contains(&xi))
    );
    // Kolmogorov–Smirnov against U[0, 1): by the Dvoretzky–Kiefer–Wolfowitz inequality
    // (Massart's constant), P(D > ε) ≤ 2·exp(−2nε²); ε for a false alarm of at most 0.001.
    let mut sorted: Vec<f64> = xis.iter().map(|&xi| f64::from(xi)).collect();
    sorted.sort_by(f64::total_cmp);
    let distance = (0..sorted.len())
        .map(|i| {
            let below = i as f64 / n;
            let above = (i + 1) as f64 / n;
            (sorted[i] - below).abs().max((above - sorted[i]).abs())
        })
        .fold(0.0, f64::max);
    let epsilon = ((2.0_f64 / 1e-3).ln() / (2.0 * n)).sqrt();
    assert!(
        distance < epsilon,
        "Kolmogorov–Smirnov distance of {n} draws from U[0, 1): expected below {epsilon:.4} \
         (α = 0.001), got {distance:.4}"
    );
    // Consecutive images of a seed, and the same image of consecutive seeds, are uncorrelated:
    // the sample correlation of n pairs has a standard error of 1/√n; 4 of them, each.
    let correlation = |pairs: &[(f32, f32)]| {
        let m = pairs.len() as f64;
        let centred = |v: f32| f64::from(v) - 0.5;
        let product: f64 = pairs.iter().map(|&(a, b)| centred(a) * centred(b)).sum();
        // The variance of U[0, 1) is 1/12.
        (product / m * 12.0, 4.0 / m.sqrt())
    };
    let images = IMAGES as usize;
    let along: Vec<(f32, f32)> = xis
        .chunks(images)
        .flat_map(|seed| seed.windows(2).map(|w| (w[0], w[1])))
        .collect();
    let across: Vec<(f32, f32)> = (images..xis.len())
        .map(|i| (xis[i - images], xis[i]))
        .collect();
    for (what, pairs) in [("images", along), ("seeds", across)] {
        let (r, bound) = correlation(&pairs);
        assert!(
            r.abs() < bound,
            "correlation of consecutive {what}: expected 0 ± {bound:.4} (4 standard errors), \
             got {r:.4}"
        );
    }
}

/// A seed whose image 0 draws ξ = 0 exactly, and one whose image 0 draws the largest ξ below 1,
/// `1 − 2⁻²⁴` (found by searching the seeds).
const ZERO_SEED: u64 = 24_273_975;
const LAST_SEED: u64 = 23_639_357;

#[test]
fn every_instant_lies_in_the_shutter_at_its_edges_too() {
    assert_eq!(
        random_xi(ZERO_SEED, 0),
        0.0,
        "ξ of image 0 at seed {ZERO_SEED}"
    );
    assert_eq!(
        random_xi(LAST_SEED, 0),
        ONE_MINUS_EPSILON,
        "ξ of image 0 at seed {LAST_SEED}"
    );
    let shutters = [
        (0.0, 1.0),
        (0.5, 2.5),
        (-3.0, -1.0),
        (0.1, 0.3),
        (1000.0, 1000.001),
        (-1e6, 1e6),
    ];
    for (open, close) in shutters {
        let shutter = Shutter::new(open, close).expect("a shutter");
        let at = |instants, seed, k, n| image_time(&shutter, instants, seed, k, n);
        // ξ = 0 is the opening itself; ξ next to 1 is at most the closing.
        assert_eq!(
            at(StrobeInstants::Random, ZERO_SEED, 0, 4),
            open,
            "[{open}, {close}]: the instant at ξ = 0 (left) against the opening (right)"
        );
        let last = at(StrobeInstants::Random, LAST_SEED, 0, 4);
        assert!(
            last <= close && f64::from(close - last) <= 1e-6 * f64::from(close - open).max(1.0),
            "[{open}, {close}]: the instant at ξ = 1 − 2⁻²⁴: expected at most the closing \
             {close} and within {:e} of it, got {last}",
            1e-6 * f64::from(close - open).max(1.0)
        );
        for instants in StrobeInstants::ALL {
            for seed in 0..SEEDS {
                for k in 0..IMAGES {
                    let time = at(instants, seed, k, IMAGES);
                    assert!(
                        (open..=close).contains(&time),
                        "{instants:?}, seed {seed}, image {k}: expected an instant in \
                         [{open}, {close}], got {time}"
                    );
                }
            }
        }
    }
    // A shutter that opens and closes at once has one instant for every image.
    for time in [0.0, 3.0, -2.5] {
        let instant = Shutter::instant(time).expect("an instant");
        for instants in StrobeInstants::ALL {
            for (seed, k) in [(0, 0), (9, 3), (ZERO_SEED, 0), (LAST_SEED, 0)] {
                assert_eq!(
                    image_time(&instant, instants, seed, k, 4),
                    time,
                    "{instants:?}, seed {seed}, image {k}: the instant of a shutter open only \
                     at {time}"
                );
            }
        }
    }
}

#[test]
fn the_midpoint_variant_puts_each_image_in_the_middle_of_its_share() {
    let shutter = Shutter::new(0.5, 2.5).expect("a shutter");
    let at = |seed, k, n| image_time(&shutter, StrobeInstants::Midpoint, seed, k, n);
    assert_eq!(
        at(0, 0, 1),
        1.5,
        "the midpoint of one image over [0.5, 2.5]"
    );
    let quarters: Vec<f32> = (0..4).map(|k| at(0, k, 4)).collect();
    assert_eq!(
        quarters,
        [0.75, 1.25, 1.75, 2.25],
        "the midpoints of 4 images over [0.5, 2.5]"
    );
    // The same in every render, whatever its seed.
    for n in [1, 2, 4, 16, 64] {
        for k in 0..n {
            let middle = shutter.time((k as f32 + 0.5) / n as f32);
            for seed in [0, 7, ZERO_SEED] {
                assert_eq!(
                    at(seed, k, n),
                    middle,
                    "image {k} of {n}, seed {seed}: its instant (left) against the middle of its \
                     share (right)"
                );
            }
        }
    }
}
