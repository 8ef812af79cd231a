//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.
//!
//! The visible tests reach the weights and roulette through whole renders of one-sample lights
//! and a shipped roulette depth; these call them where those leave a mistake unseen.

use ch09_path_tracing::mis::power_heuristic;
use ch09_path_tracing::roulette::go_on;
use drt_common::rng::stream_rng;
use drt_common::sampler::SampleStream;
use glam::Vec3;

/// `power_heuristic`. The plausible mistake: the counts left out, `f² / (f² + g²)` of the
/// densities alone, which every visible render (a light of one sample) cannot tell. A light of
/// four samples against one draw of the lobe, at equal densities, weighs `16/17` and `1/17`.
#[test]
fn the_power_heuristic_weighs_the_strategies_sample_counts() {
    let light = power_heuristic(4, 2.0, 1, 2.0);
    let lobe = power_heuristic(1, 2.0, 4, 2.0);
    assert!(
        (light - 16.0 / 17.0).abs() <= f32::EPSILON && (lobe - 1.0 / 17.0).abs() <= f32::EPSILON,
        "four light samples against one lobe draw at equal densities: expected 16/17 and 1/17, \
         got {light} and {lobe}"
    );
}

/// `go_on`. The plausible mistake: a roulette draw taken at every vertex, played or not, which
/// costs a dimension per vertex before the roulette depth and shifts every later draw of the
/// path. A vertex before the depth must go on with factor 1 and draw nothing; one at it plays.
#[test]
fn a_vertex_before_the_roulette_depth_goes_on_and_draws_nothing() {
    let mut rng = stream_rng(3, &[]);
    let mut samples = SampleStream::independent(&mut rng);
    let before = samples.dimension();
    let faint = Vec3::splat(1e-3);
    assert_eq!(
        go_on(faint, 2, Some(3), &mut samples),
        Some(1.0),
        "depth 2, roulette from 3"
    );
    assert_eq!(
        go_on(faint, 7, None, &mut samples),
        Some(1.0),
        "no roulette"
    );
    assert_eq!(
        samples.dimension(),
        before,
        "dimensions drawn by vertices that do not play: expected none"
    );
    // At the depth it plays: a throughput of 0 never survives, and a draw is taken.
    assert_eq!(
        go_on(Vec3::ZERO, 3, Some(3), &mut samples),
        None,
        "depth 3, throughput 0"
    );
    assert_eq!(
        samples.dimension(),
        before + 1,
        "one dimension drawn by the vertex that plays"
    );
}
