//! Russian roulette from a stated depth: a path shorter than `roulette_depth` goes on whatever its
//! throughput, and from there on survives each vertex with chapter 06's probability
//! `q = min(1, max β)`, the survivor's throughput divided by `q`. Unbiased at any depth; the
//! depth only trades a little time for less variance in the first bounces, whose light counts
//! most.

use ch06_refraction::roulette::survive;
use drt_common::sampler::SampleStream;
use glam::Vec3;

// ANCHOR: roulette
/// Whether a path of throughput `throughput` at the vertex of depth `depth` goes on, and if so
/// the factor its throughput is multiplied by: 1 before `roulette_depth` (or always, when it is
/// `None`), else chapter 06's roulette on the sample's next dimension, which only a vertex that
/// plays draws.
pub fn go_on(
    throughput: Vec3,
    depth: u32,
    roulette_depth: Option<u32>,
    samples: &mut SampleStream<'_>,
) -> Option<f32> {
    // SOLUTION: roulette from a stated depth: before it the path goes on, from it chapter 06's
    // A vertex shallower than roulette_depth goes on with factor 1 and draws nothing; from it
    // on, survive(throughput, ξ) with ξ the sample's next dimension, the survivor divided by q.
    // DETAIL: match roulette_depth: Some(from) with depth ≥ from gives
    // survive(throughput, samples.next_1d()); anything else Some(1.0). Draw ξ only when playing.
    match roulette_depth {
        Some(from) if depth >= from => survive(throughput, samples.next_1d()),
        _ => Some(1.0),
    }
    // END SOLUTION
}
// ANCHOR_END: roulette
