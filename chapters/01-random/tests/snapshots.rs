//! Snapshots of quantized text: the first outputs of every generator and the χ² statistics of
//! the evenness tests at fixed seeds, so that any change of a generator or a test shows up in
//! review.

use std::fmt::Write;

use ch01_random::evenness::{
    cube_test, l2_star_discrepancy, random_l2_star_discrepancy, serial_pair_test, uniformity_test,
};
use ch01_random::gallery::discrepancy_curve;
use ch01_random::generators::{Generator, RngName};

#[test]
fn first_outputs_of_every_generator() {
    let mut text = String::new();
    for name in RngName::ALL {
        let mut rng = name.build(1).unwrap();
        let outputs: Vec<String> = (0..6).map(|_| rng.next_raw().to_string()).collect();
        let _ = writeln!(
            text,
            "{:>12} (seed 1): {}",
            name.as_str(),
            outputs.join(" ")
        );
    }
    insta::assert_snapshot!(text);
}

#[test]
fn chi_square_statistics_at_small_sizes() {
    let mut text = String::new();
    for name in RngName::ALL {
        let one = uniformity_test(&mut name.build(99).unwrap(), 10_000, 101).unwrap();
        let two = serial_pair_test(&mut name.build(99).unwrap(), 10_000, 11).unwrap();
        let three = cube_test(&mut name.build(99).unwrap(), 10_000, 7).unwrap();
        let _ = writeln!(
            text,
            "{:>12}: 1-D χ² {:8.2} p {:.3} | 2-D χ² {:8.2} p {:.3} | 3-D χ² {:8.2} p {:.3}",
            name.as_str(),
            one.statistic,
            one.p_value,
            two.statistic,
            two.p_value,
            three.statistic,
            three.p_value
        );
    }
    insta::assert_snapshot!(text);
}

#[test]
fn discrepancy_of_the_first_pairs() {
    let mut text = String::new();
    for name in RngName::ALL {
        let curve = discrepancy_curve(&mut name.build(12_345).unwrap());
        let values: Vec<String> = curve.iter().map(|(_, t)| format!("{t:.4}")).collect();
        let _ = writeln!(text, "{:>12}: {}", name.as_str(), values.join(" "));
    }
    let guide: Vec<String> = [16, 256, 4096]
        .iter()
        .map(|&n| format!("n={n}: {:.4}", random_l2_star_discrepancy(n)))
        .collect();
    let _ = writeln!(text, "random points: {}", guide.join(", "));
    let _ = writeln!(
        text,
        "one point at the centre: {:.4}",
        l2_star_discrepancy(&[[0.5, 0.5]])
    );
    insta::assert_snapshot!(text);
}
