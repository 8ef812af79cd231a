//! Every generator against the evenness battery (`evenness::battery`, at its sizes), with fixed
//! seeds and a family-wise significance α = 0.01, Šidák-corrected over all the χ² tests this file
//! judges.

use ch01_random::evenness::{Battery, run_battery};
use ch01_random::generators::RngName;
use drt_common::stats::{ChiSquare, sidak_alpha};

/// The family-wise significance of this file.
const ALPHA: f64 = 0.01;
/// χ² tests judged: 1-D and 2-D for seven generators, 3-D for the six that are not RANDU.
const TESTS: u32 = 7 + 7 + 6;
/// The seed of every generator here (odd and below 2^31 − 1, so valid for all).
const SEED: u64 = 2_718_281;

fn alpha() -> f64 {
    sidak_alpha(ALPHA, TESTS)
}

fn batteries() -> Vec<(RngName, Battery)> {
    RngName::ALL
        .into_iter()
        .map(|name| (name, run_battery(name, SEED).unwrap()))
        .collect()
}

/// For failure messages: the outcome of a test against the significance it must reach.
fn verdict(r: &ChiSquare) -> String {
    format!(
        "χ² = {:.2} over {} degrees of freedom, p = {:.3e} against α = {:.3e} (0.01 \
         Šidák-corrected over {TESTS} tests)",
        r.statistic,
        r.degrees_of_freedom,
        r.p_value,
        alpha()
    )
}

fn accepts(name: RngName, test: &str, r: &ChiSquare) -> bool {
    println!(
        "{test} {:>12}: χ² = {:.1}, dof = {}, p = {:.4}",
        name.as_str(),
        r.statistic,
        r.degrees_of_freedom,
        r.p_value
    );
    r.accepts(alpha())
}

#[test]
fn every_generator_passes_one_and_two_dimensional_tests() {
    // RANDU included: its flaw is invisible in one and two dimensions.
    for (name, b) in batteries() {
        assert!(
            accepts(name, "1-D", &b.uniformity),
            "{}: 1-D uniformity test: expected p ≥ α, got {}",
            name.as_str(),
            verdict(&b.uniformity)
        );
        assert!(
            accepts(name, "2-D", &b.serial_pairs),
            "{}: 2-D serial test: expected p ≥ α, got {}",
            name.as_str(),
            verdict(&b.serial_pairs)
        );
    }
}

#[test]
fn randu_fails_the_cube_test_and_the_others_pass() {
    for (name, b) in batteries() {
        let passes = accepts(name, "3-D", &b.cube);
        assert_eq!(
            passes,
            name != RngName::Randu,
            "{}: whether the 3-D cube test passes (it must fail for randu only), {}",
            name.as_str(),
            verdict(&b.cube)
        );
    }
}

#[test]
fn only_randu_lies_on_the_planes() {
    for (name, b) in batteries() {
        if name == RngName::Randu {
            assert_eq!(
                b.planes,
                Some((-5..=9).collect()),
                "randu: offsets 9x − 6y + z of the planes of its triples"
            );
        } else {
            assert_eq!(b.planes, None, "{}: planes of its triples", name.as_str());
        }
    }
}
