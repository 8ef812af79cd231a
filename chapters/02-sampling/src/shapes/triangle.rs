//! The triangle `p0, p1, p2`: the lecture's `p(u, v)` over the lower half of the unit square,
//! reached by folding the upper half onto it.

use glam::Vec2;

use super::{ShapeError, parametric_point, spanned_area};

// ANCHOR: fold
/// The parameters `(u, v)` with `u, v ≥ 0` and `u + v ≤ 1`, uniformly distributed over that
/// triangle, from `u ∈ [0, 1)²`: `(ξ1, ξ2)` if `ξ1 + ξ2 ≤ 1`, else the fold `(1 − ξ1, 1 − ξ2)`.
///
/// The fold is the point reflection through `(1/2, 1/2)`: it maps the upper half of the unit
/// square onto the lower half and preserves area, so both halves add the same density. On the
/// diagonal `ξ1 + ξ2 = 1` either branch gives a point of the edge `p1 p2`. The map is two to
/// one, so it has no inverse.
#[must_use]
pub fn sample_uniform_triangle(u: Vec2) -> Vec2 {
    // SOLUTION: fold the square's half beyond the diagonal back onto the triangle u + v ≤ 1
    // The lecture: p(ξ1, ξ2) if ξ1 + ξ2 < 1, else p(1 − ξ1, 1 − ξ2); the reflection keeps area.
    // The tests try ξ1 + ξ2 = 1 exactly and one step past it: both must land in the triangle.
    // DETAIL: keep (ξ1, ξ2) when ξ1 + ξ2 ≤ 1; otherwise fold it back with (1 − ξ1, 1 − ξ2).
    // Do not reject and redraw: the fold keeps every sample and needs no generator.
    if u.x + u.y > 1.0 {
        Vec2::new(1.0 - u.x, 1.0 - u.y)
    } else {
        u
    }
    // END SOLUTION
}
// ANCHOR_END: fold

/// The triangle with corners `p0`, `p1`, `p2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    p0: Vec2,
    p1: Vec2,
    p2: Vec2,
    area: f32,
}

impl Triangle {
    /// The triangle with corners `p0`, `p1`, `p2` (in either orientation).
    ///
    /// # Errors
    /// [`ShapeError::NotFinite`] when a corner or the area is not finite,
    /// [`ShapeError::Degenerate`] when the corners are collinear (zero area) or the area is so
    /// small that the density `1/area` overflows.
    pub fn new(p0: Vec2, p1: Vec2, p2: Vec2) -> Result<Self, ShapeError> {
        let area = spanned_area(p0, p1, p2)? / 2.0;
        if !(1.0 / area).is_finite() {
            return Err(ShapeError::Degenerate { area });
        }
        Ok(Self { p0, p1, p2, area })
    }

    /// The corners `[p0, p1, p2]`.
    #[must_use]
    pub fn corners(&self) -> [Vec2; 3] {
        [self.p0, self.p1, self.p2]
    }

    /// Its area `|(p1 − p0) × (p2 − p0)| / 2`, positive and finite.
    #[must_use]
    pub fn area(&self) -> f32 {
        self.area
    }

    /// The lecture's `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`; `u, v ≥ 0`, `u + v ≤ 1` covers
    /// the triangle.
    #[must_use]
    pub fn point(&self, uv: Vec2) -> Vec2 {
        parametric_point(self.p0, self.p1, self.p2, uv)
    }

    // ANCHOR: sample
    /// A point uniformly distributed over the triangle, from `u ∈ [0, 1)²`:
    /// `p(sample_uniform_triangle(u))`.
    #[must_use]
    pub fn sample(&self, u: Vec2) -> Vec2 {
        self.point(sample_uniform_triangle(u))
    }

    /// The density of [`Triangle::sample`] with respect to area: `1/area` at every point of the
    /// triangle. Finite, because the constructor rejects degenerate triangles.
    #[must_use]
    pub fn pdf(&self) -> f32 {
        1.0 / self.area
    }
    // ANCHOR_END: sample
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fold_keeps_the_lower_half_and_reflects_the_upper_half() {
        assert_eq!(
            sample_uniform_triangle(Vec2::new(0.25, 0.5)),
            Vec2::new(0.25, 0.5),
            "(0.25, 0.5), below the diagonal: kept"
        );
        assert_eq!(
            sample_uniform_triangle(Vec2::new(0.75, 0.5)),
            Vec2::new(0.25, 0.5),
            "(0.75, 0.5), above the diagonal: reflected"
        );
    }

    #[test]
    fn folded_point_on_the_diagonal_lies_on_the_triangle() {
        // ξ1 + ξ2 = 1 exactly, and the smallest step past it: both must land on the triangle,
        // the first on its edge p1 p2 (u + v = 1).
        let on_edge = sample_uniform_triangle(Vec2::new(0.75, 0.25));
        assert_eq!(
            on_edge.x + on_edge.y,
            1.0,
            "u + v of the fold of (0.75, 0.25), which is {on_edge}"
        );
        let past = sample_uniform_triangle(Vec2::new(0.75, 0.25 + f32::EPSILON / 4.0));
        assert!(
            past.min_element() >= 0.0 && past.x + past.y <= 1.0,
            "fold just past the diagonal: expected u, v ≥ 0 and u + v ≤ 1, got {past} (u + v = {})",
            past.x + past.y
        );
        let t = Triangle::new(Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(1.0, 1.0)).unwrap();
        let p = t.sample(Vec2::new(0.75, 0.25));
        // The edge p1 p2 is x + y = 2.
        assert!(
            (p.x + p.y - 2.0).abs() <= 2.0 * f32::EPSILON,
            "sample on the edge p1 p2: expected x + y = 2 ± 2ε, got {p} (x + y = {})",
            p.x + p.y
        );
    }

    #[test]
    fn every_fold_of_a_grid_stays_in_the_parameter_triangle() {
        let n = 64;
        for j in 0..=n {
            for i in 0..=n {
                let u = Vec2::new(i as f32, j as f32) / n as f32;
                let b =
                    sample_uniform_triangle(u.min(Vec2::splat(super::super::ONE_MINUS_EPSILON)));
                assert!(
                    b.min_element() >= 0.0 && b.x + b.y <= 1.0,
                    "{u} -> {b}: expected u, v ≥ 0 and u + v ≤ 1, got u + v = {}",
                    b.x + b.y
                );
            }
        }
    }

    #[test]
    fn area_density_and_degenerate_triangles() {
        let t = Triangle::new(Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(1.0, 1.0)).unwrap();
        assert_eq!(t.area(), 1.0, "area of the triangle (0, 0), (2, 0), (1, 1)");
        assert_eq!(
            t.pdf(),
            1.0,
            "pdf of the triangle (0, 0), (2, 0), (1, 1): 1/area"
        );
        let flat = Triangle::new(Vec2::ZERO, Vec2::X, Vec2::new(3.0, 0.0));
        assert!(
            matches!(flat, Err(ShapeError::Degenerate { area: 0.0 })),
            "collinear vertices: expected Err(Degenerate {{ area: 0.0 }}), got {flat:?}"
        );
        let inf = Triangle::new(Vec2::ZERO, Vec2::X, Vec2::new(0.0, f32::INFINITY));
        assert_eq!(
            inf,
            Err(ShapeError::NotFinite { what: "p2" }),
            "an infinite coordinate in p2"
        );
    }
}
