//! RANDU's planes, found exactly.
//!
//! From `x_{n+2} = 6·x_{n+1} − 9·x_n (mod 2^31)`, every consecutive triple `(x, y, z)` of
//! RANDU's outputs divided by 2^31 satisfies `9x − 6y + z = k` for an integer k. With x, y, z in
//! `(0, 1)`, k lies in `−5..=9`: the cube holds 15 parallel planes with normal `(9, −6, 1)`, and
//! every triple lies on one of them (Marsaglia 1968). RANDU's outputs have 31 bits, so the
//! offset is computed exactly in f64 and the test for an integer is exact.

use drt_common::rng::UnitInterval;
use rand_core::Rng;

/// The normal of RANDU's planes.
pub const PLANE_NORMAL: [f64; 3] = [9.0, -6.0, 1.0];

// ANCHOR: plane_offset
/// The offset `9x − 6y + z` of a triple along RANDU's plane normal: an integer for every
/// consecutive triple of RANDU, spread evenly between −6 and 10 for a good generator.
#[must_use]
#[inline]
pub fn randu_plane_offset(t: [f64; 3]) -> f64 {
    // SOLUTION: how far a triple lies along RANDU's plane normal (9, −6, 1), unnormalised
    // x_{n+2} = 6·x_{n+1} − 9·x_n (mod 2³¹) makes 9x − 6y + z an integer in {−5, …, 9} (Marsaglia).
    // The tests check the cube's corners and that RANDU's triples fall on exactly 15 planes.
    // DETAIL: the dot product of the triple with PLANE_NORMAL, i.e. 9·t[0] − 6·t[1] + t[2].
    PLANE_NORMAL[0] * t[0] + PLANE_NORMAL[1] * t[1] + PLANE_NORMAL[2] * t[2]
    // END SOLUTION
}
// ANCHOR_END: plane_offset

/// `count` non-overlapping consecutive triples `(ξ_{3i}, ξ_{3i+1}, ξ_{3i+2})` of `rng`.
pub fn consecutive_triples<R: Rng + ?Sized>(rng: &mut R, count: usize) -> Vec<[f64; 3]> {
    (0..count)
        .map(|_| [rng.unit_f64(), rng.unit_f64(), rng.unit_f64()])
        .collect()
}

/// The sorted distinct plane offsets of `triples` if every offset is an integer (the triples
/// lie on RANDU's planes), `None` as soon as one is not.
#[must_use]
pub fn distinct_planes(triples: &[[f64; 3]]) -> Option<Vec<i64>> {
    let mut planes = Vec::new();
    for &t in triples {
        let offset = randu_plane_offset(t);
        if offset.fract() != 0.0 {
            return None;
        }
        planes.push(offset as i64);
    }
    planes.sort_unstable();
    planes.dedup();
    Some(planes)
}

/// The triple seen along a direction inside RANDU's planes: the first coordinate runs along
/// the unit normal `(9, −6, 1)/√118`, the second along the orthogonal `(2, 3, 0)/√13`, so
/// RANDU's planes appear edge-on as 15 vertical lines `1/√118 ≈ 0.092` apart.
#[must_use]
pub fn edge_on_view(t: [f64; 3]) -> (f64, f64) {
    let across = randu_plane_offset(t) / 118f64.sqrt();
    let along = (2.0 * t[0] + 3.0 * t[1]) / 13f64.sqrt();
    (across, along)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generators::{Mt19937, Randu};

    #[test]
    fn randu_triples_lie_on_exactly_fifteen_planes() {
        let triples = consecutive_triples(&mut Randu::new(1).unwrap(), 100_000);
        let planes = distinct_planes(&triples).expect("every offset is an integer");
        assert_eq!(
            planes,
            (-5..=9).collect::<Vec<i64>>(),
            "offsets 9x − 6y + z of the planes of 100000 RANDU triples"
        );
    }

    #[test]
    fn mersenne_twister_triples_lie_on_no_such_planes() {
        let triples = consecutive_triples(&mut Mt19937::new(1), 1000);
        assert_eq!(
            distinct_planes(&triples),
            None,
            "planes of 1000 MT19937 triples"
        );
    }

    #[test]
    fn offsets_of_the_cube_corners() {
        assert_eq!(
            randu_plane_offset([1.0, 0.0, 0.0]),
            9.0,
            "offset of (1, 0, 0)"
        );
        assert_eq!(
            randu_plane_offset([0.0, 1.0, 0.0]),
            -6.0,
            "offset of (0, 1, 0)"
        );
        assert_eq!(
            randu_plane_offset([0.5, 0.5, 0.5]),
            2.0,
            "offset of (0.5, 0.5, 0.5)"
        );
    }

    #[test]
    fn edge_on_view_is_orthonormal() {
        // The two directions are orthogonal unit vectors: lengths and angles are kept.
        let (a, b) = edge_on_view([9.0, -6.0, 1.0]);
        assert!(
            (a - 118f64.sqrt()).abs() < 1e-12 && b.abs() < 1e-12,
            "edge_on_view([9, -6, 1]): expected (√118, 0) = ({}, 0) ± 1e-12, got ({a}, {b})",
            118f64.sqrt()
        );
        let (a, b) = edge_on_view([2.0, 3.0, 0.0]);
        assert!(
            a.abs() < 1e-12 && (b - 13f64.sqrt()).abs() < 1e-12,
            "edge_on_view([2, 3, 0]): expected (0, √13) = (0, {}) ± 1e-12, got ({a}, {b})",
            13f64.sqrt()
        );
    }
}
