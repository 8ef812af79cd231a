//! Speed against error: every generator estimates the same known integral at growing n.
//!
//! The integrand is aimed at RANDU's lattice: the indicator of the set of points of the unit
//! cube whose offset `w = 9x − 6y + z` has its fractional part in `[1/4, 3/4)` — the middle
//! halves of the slabs between RANDU's planes. Its volume is exactly 1/2 (for fixed y and z,
//! `x ↦ 9x + c mod 1` maps the uniform measure to itself), so every good generator's estimate
//! converges as `1/√n`, while RANDU's triples, all on the planes (`w` an integer), never fall
//! inside: its estimate is always 0 and its error stays at 1/2.

use drt_common::chapter::Experiment;
use drt_common::cli::Progress;
use drt_common::experiment::{Measurement, time_estimates};
use drt_common::rng::{UnitInterval, stream_rng};
use rand_core::Rng;

use crate::evenness::randu_plane_offset;
use crate::generators::{AnyRng, RngName, dispatch};

/// The exact value of [`slab_integrand`] over the unit cube.
pub const EXACT: f64 = 0.5;
/// Independent estimates per (generator, n).
pub const REPETITIONS: u64 = 64;
/// The sample counts: 2^6, 2^7, …, 2^16 points (three numbers each).
pub const SAMPLE_COUNTS: [u64; 11] = [
    1 << 6,
    1 << 7,
    1 << 8,
    1 << 9,
    1 << 10,
    1 << 11,
    1 << 12,
    1 << 13,
    1 << 14,
    1 << 15,
    1 << 16,
];
/// The master seed of the repetitions' seeds.
const SEED: u64 = 0x0c01_5eed;

// ANCHOR: integrand
/// 1 when the fractional part of `9x − 6y + z` lies in `[1/4, 3/4)`, else 0.
#[must_use]
#[inline]
pub fn slab_integrand(t: [f64; 3]) -> f64 {
    let w = randu_plane_offset(t);
    let fraction = w - w.floor();
    // A bool turned into a number, not an `if`: a branch would be mispredicted half of the time
    // for a good generator and never for RANDU, and the timings would measure that instead.
    f64::from(u8::from((0.25..0.75).contains(&fraction)))
}
// ANCHOR_END: integrand

/// The Monte Carlo estimate of the slab's volume from `n` consecutive triples of `rng`.
pub fn estimate<R: Rng + ?Sized>(rng: &mut R, n: u64) -> f64 {
    let mut sum = 0.0;
    for _ in 0..n {
        sum += slab_integrand([rng.unit_f64(), rng.unit_f64(), rng.unit_f64()]);
    }
    sum / n as f64
}

/// The generator of repetition `repetition` for `name`: its seed is drawn from a stream keyed
/// by the repetition (the same for every generator, so they see comparable seeds) and mapped
/// into the seeds `name` accepts.
#[must_use]
pub fn repetition_rng(name: RngName, repetition: u64) -> AnyRng {
    let seed = name.seed_from_bits(stream_rng(SEED, &[repetition]).next_u64());
    name.build(seed)
        .expect("seed_from_bits only makes seeds that build accepts")
}

/// RMSE and seconds per estimate of `name` at each of `counts`, `repetitions` estimates each;
/// the time includes seeding the generator, a real cost of MT19937 at small n.
pub fn measure(
    name: RngName,
    counts: &[u64],
    repetitions: u64,
    progress: &Progress,
) -> Vec<Measurement> {
    let mut rows = Vec::with_capacity(counts.len());
    for &n in counts {
        let timed = time_estimates(repetitions, EXACT, |r| {
            let mut rng = repetition_rng(name, r);
            dispatch!(&mut rng, g => estimate(g, n))
        });
        rows.push(Measurement {
            strategy: name.as_str().to_owned(),
            n,
            seconds: timed.seconds,
            rmse: timed.rmse,
        });
        progress.step();
    }
    rows
}

/// The chapter's experiment: every generator, every sample count of [`SAMPLE_COUNTS`].
#[must_use]
pub fn run(progress: &Progress) -> Experiment {
    progress.extend((RngName::ALL.len() * SAMPLE_COUNTS.len()) as u64);
    let mut measurements = Vec::new();
    for name in RngName::ALL {
        measurements.extend(measure(name, &SAMPLE_COUNTS, REPETITIONS, progress));
    }
    Experiment {
        description: format!(
            "Each generator estimates the volume (exactly 1/2) of the points of the unit cube \
             whose 9x − 6y + z has its fractional part in [1/4, 3/4), from n consecutive \
             triples; RMSE over {REPETITIONS} independently seeded estimates. The set lies \
             between RANDU's planes, which RANDU's triples never leave."
        ),
        measurements,
        notes: String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::Randu;

    #[test]
    fn integrand_marks_the_middle_of_each_slab() {
        assert_eq!(
            slab_integrand([0.0, 0.0, 0.0]),
            0.0,
            "at (0, 0, 0): w = 0, outside"
        );
        assert_eq!(
            slab_integrand([0.0, 0.0, 0.5]),
            1.0,
            "at (0, 0, 0.5): w = 0.5, inside"
        );
        assert_eq!(
            slab_integrand([0.0, 0.0, 0.25]),
            1.0,
            "at (0, 0, 0.25): w = 0.25, inside (the interval includes 1/4)"
        );
        assert_eq!(
            slab_integrand([0.0, 0.0, 0.75]),
            0.0,
            "at (0, 0, 0.75): w = 0.75, outside (the interval excludes 3/4)"
        );
        // w = 9·0.5 − 6·0.25 + 0.1 = 3.1: fraction 0.1, outside.
        assert_eq!(
            slab_integrand([0.5, 0.25, 0.1]),
            0.0,
            "at (0.5, 0.25, 0.1): w = 3.1, outside"
        );
    }

    #[test]
    fn randu_never_enters_the_slabs() {
        assert_eq!(
            estimate(&mut Randu::new(1).unwrap(), 10_000),
            0.0,
            "RANDU's estimate from 10000 triples, all on its planes"
        );
    }

    #[test]
    fn good_generators_are_within_four_sigma_of_the_volume() {
        // n Bernoulli(1/2) trials: σ = 1/(2√n). Seven generators, each |error| < 4σ except with
        // probability 6.3e-5 (normal tails); the Šidák-corrected α is far below 0.01.
        let n = 1 << 14;
        let sigma = 0.5 / (n as f64).sqrt();
        for name in RngName::ALL.into_iter().filter(|&g| g != RngName::Randu) {
            let mut rng = repetition_rng(name, 0);
            let e = estimate(&mut rng, n);
            assert!(
                (e - EXACT).abs() < 4.0 * sigma,
                "{}: estimate of the volume from {n} triples: expected {EXACT} within 4σ \
                 (± {:.5}), got {e:.5}",
                name.as_str(),
                4.0 * sigma
            );
        }
    }

    #[test]
    fn rmse_of_randu_is_the_whole_volume_and_others_fall() {
        let progress = Progress::hidden();
        let randu = measure(RngName::Randu, &[64, 4096], 8, &progress);
        assert!(
            randu.iter().all(|m| m.rmse == EXACT),
            "RANDU's RMSE: expected exactly {EXACT} at n = 64 and 4096, got {} and {}",
            randu[0].rmse,
            randu[1].rmse
        );
        let mt = measure(RngName::Mt19937, &[64, 4096], 8, &progress);
        assert!(
            mt[1].rmse < mt[0].rmse && mt[1].rmse < 0.05,
            "MT19937's RMSE: expected it to fall from n = 64 to n = 4096 and end below 0.05, got \
             {:.5} then {:.5}",
            mt[0].rmse,
            mt[1].rmse
        );
    }
}
