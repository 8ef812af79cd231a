//! Russian roulette: ending paths at random without bias.
//!
//! A path whose throughput `β` has become small contributes little. Roulette lets it survive a
//! surface with probability `q` and divides what the survivor brings back by `q`: the expectation
//! `q·(L/q) + (1 − q)·0 = L` is unchanged, and the expected length of a path is finite. Here
//! `q = min(1, max(β))`, the largest channel of the throughput (pbrt-v4's choice), so a path
//! through clear glass, whose throughput stays 1, is never cut, and a dim one soon is.

use glam::Vec3;

// ANCHOR: roulette
/// Whether a path of throughput `throughput` survives the uniform `xi ∈ [0, 1)`, and if so the
/// factor its throughput is multiplied by.
#[must_use]
pub fn survive(throughput: Vec3, xi: f32) -> Option<f32> {
    // SOLUTION: Russian roulette: survive with probability P and divide the survivor by P
    // P = min(1, the throughput's largest channel): P·(1/P) = 1 keeps the expectation unchanged.
    // The tests: a throughput of 1 always survives (ξ next to 1 too), 0 never, even at ξ = 0.
    // DETAIL: q = min(1, the largest channel of the throughput); survive when ξ < q, and then
    // carry 1/q. A throughput of zero (q = 0) never survives.
    let q = throughput.max_element().min(1.0);
    (xi < q).then(|| 1.0 / q)
    // END SOLUTION
}
// ANCHOR_END: roulette
