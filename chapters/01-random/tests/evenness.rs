//! Every generator against the evenness tests, with fixed seeds and a family-wise significance
//! α = 0.01, Šidák-corrected over all the χ² tests this file runs.

use ch01_random::evenness::{cube_test, serial_pair_test, uniformity_test};
use ch01_random::generators::RngName;
use drt_common::stats::{ChiSquare, sidak_alpha};

/// The family-wise significance of this file.
const ALPHA: f64 = 0.01;
/// χ² tests in this file: 1-D and 2-D for seven generators, 3-D for the six that are not RANDU.
const TESTS: u32 = 7 + 7 + 6;
/// The seed of every generator here (odd and below 2^31 − 1, so valid for all).
const SEED: u64 = 2_718_281;

/// 1-D: 10^6 numbers in 1009 bins (a prime, so bin edges avoid binary fractions).
const SAMPLES: u64 = 1_000_000;
const BINS: usize = 1009;
/// 2-D: 5·10^5 pairs in a 63 × 63 grid (about 126 pairs per cell).
const PAIRS: u64 = 500_000;
const PAIR_GRID: usize = 63;
/// 3-D: 3·10^5 triples in a 21³ grid (about 32 per cell); cells 0.048 wide, narrower than the
/// 0.092 between RANDU's planes.
const TRIPLES: u64 = 300_000;
const CUBE_GRID: usize = 21;

fn alpha() -> f64 {
    sidak_alpha(ALPHA, TESTS)
}

fn report(test: &str, name: RngName, r: &ChiSquare) {
    println!(
        "{test:>9} {:>12}: χ² = {:.1}, dof = {}, p = {:.4}",
        name.as_str(),
        r.statistic,
        r.degrees_of_freedom,
        r.p_value
    );
}

#[test]
fn every_generator_passes_one_dimensional_uniformity() {
    for name in RngName::ALL {
        let r = uniformity_test(&mut name.build(SEED).unwrap(), SAMPLES, BINS).unwrap();
        report("1-D", name, &r);
        assert!(r.accepts(alpha()), "{}: p = {}", name.as_str(), r.p_value);
    }
}

#[test]
fn every_generator_passes_the_serial_pair_test() {
    // RANDU included: its flaw is invisible in two dimensions.
    for name in RngName::ALL {
        let r = serial_pair_test(&mut name.build(SEED).unwrap(), PAIRS, PAIR_GRID).unwrap();
        report("2-D", name, &r);
        assert!(r.accepts(alpha()), "{}: p = {}", name.as_str(), r.p_value);
    }
}

#[test]
fn randu_fails_the_cube_test_and_the_others_pass() {
    for name in RngName::ALL {
        let r = cube_test(&mut name.build(SEED).unwrap(), TRIPLES, CUBE_GRID).unwrap();
        report("3-D", name, &r);
        if name == RngName::Randu {
            assert!(!r.accepts(alpha()), "randu: p = {}", r.p_value);
        } else {
            assert!(r.accepts(alpha()), "{}: p = {}", name.as_str(), r.p_value);
        }
    }
}
