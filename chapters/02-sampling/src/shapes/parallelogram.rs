//! The parallelogram spanned by `p0 → p1` and `p0 → p2`: the lecture's `p(u, v)` over the unit
//! square, sampled at `p(ξ1, ξ2)`.

use glam::Vec2;

use super::{ShapeError, parametric_point, spanned_area};

/// The parallelogram with corners `p0`, `p1`, `p1 + p2 − p0`, `p2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parallelogram {
    p0: Vec2,
    p1: Vec2,
    p2: Vec2,
    area: f32,
}

impl Parallelogram {
    /// The parallelogram spanned by `p0 → p1` and `p0 → p2`.
    ///
    /// # Errors
    /// [`ShapeError::NotFinite`] when a corner or the area is not finite,
    /// [`ShapeError::Degenerate`] when the corners are collinear (zero area) or the area is so
    /// small that the density `1/area` overflows.
    pub fn new(p0: Vec2, p1: Vec2, p2: Vec2) -> Result<Self, ShapeError> {
        let area = spanned_area(p0, p1, p2)?;
        Ok(Self { p0, p1, p2, area })
    }

    /// The three corners `[p0, p1, p2]` that span it.
    #[must_use]
    pub fn corners(&self) -> [Vec2; 3] {
        [self.p0, self.p1, self.p2]
    }

    /// Its area `|(p1 − p0) × (p2 − p0)|`, positive and finite.
    #[must_use]
    pub fn area(&self) -> f32 {
        self.area
    }

    /// The lecture's `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`; `(u, v) ∈ [0, 1]²` covers the
    /// parallelogram.
    #[must_use]
    pub fn point(&self, uv: Vec2) -> Vec2 {
        parametric_point(self.p0, self.p1, self.p2, uv)
    }

    // ANCHOR: sample
    /// A point uniformly distributed over the parallelogram, from `u ∈ [0, 1)²`: `p(ξ1, ξ2)`.
    ///
    /// The map is affine, so equal areas of the unit square land on equal areas of the shape.
    #[must_use]
    pub fn sample(&self, u: Vec2) -> Vec2 {
        // SOLUTION: the unit square is the parallelogram's parameter domain: sample p(ξ1, ξ2)
        // p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2 is affine: equal areas map to equal areas.
        // The tests send the square's corners to the parallelogram's and invert samples back.
        // DETAIL: the unit square is the parallelogram's own parameter domain: evaluate
        // the lecture's p(u, v) at (ξ1, ξ2) with `self.point`.
        self.point(u)
        // END SOLUTION
    }

    /// The density of [`Parallelogram::sample`] with respect to area: `1/area` at every point
    /// of the parallelogram (and zero off it, where the sampler never lands). Finite, because
    /// the constructor rejects degenerate shapes.
    #[must_use]
    pub fn pdf(&self) -> f32 {
        1.0 / self.area
    }
    // ANCHOR_END: sample

    /// The `(u, v)` with `p(u, v) = p`, by solving the 2 × 2 system of the two edge vectors
    /// (Cramer's rule); the inverse of [`Parallelogram::sample`]. For points off the
    /// parallelogram the result lies outside `[0, 1]²`.
    #[must_use]
    pub fn invert(&self, p: Vec2) -> Vec2 {
        let (e1, e2, d) = (self.p1 - self.p0, self.p2 - self.p0, p - self.p0);
        let det = e1.perp_dot(e2);
        Vec2::new(d.perp_dot(e2) / det, e1.perp_dot(d) / det)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn demo() -> Parallelogram {
        Parallelogram::new(Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(1.0, 1.0)).unwrap()
    }

    #[test]
    fn area_and_density_of_the_demo_parallelogram() {
        let p = demo();
        assert_eq!(p.area(), 2.0, "area of the demo parallelogram");
        assert_eq!(p.pdf(), 0.5, "pdf of the demo parallelogram: 1/area");
    }

    #[test]
    fn unit_square_corners_map_to_the_corners() {
        let p = demo();
        assert_eq!(p.sample(Vec2::ZERO), Vec2::ZERO, "sample at (0, 0): p0");
        assert_eq!(
            p.sample(Vec2::X),
            Vec2::new(2.0, 0.0),
            "sample at (1, 0): p0 + e1"
        );
        assert_eq!(
            p.sample(Vec2::Y),
            Vec2::new(1.0, 1.0),
            "sample at (0, 1): p0 + e2"
        );
        assert_eq!(
            p.sample(Vec2::ONE),
            Vec2::new(3.0, 1.0),
            "sample at (1, 1): p0 + e1 + e2"
        );
    }

    #[test]
    fn parallelogram_sample_round_trips() {
        let p = Parallelogram::new(
            Vec2::new(-1.0, 0.5),
            Vec2::new(2.0, -0.25),
            Vec2::new(0.5, 3.0),
        )
        .unwrap();
        let n = 16;
        for j in 0..n {
            for i in 0..n {
                let u = Vec2::new((i as f32 + 0.5) / n as f32, (j as f32 + 0.5) / n as f32);
                let back = p.invert(p.sample(u));
                assert!(
                    (back - u).abs().max_element() < 1e-5,
                    "{u} -> {back}: expected the inverse to give back {u} ± 1e-5, off by {}",
                    (back - u).abs().max_element()
                );
            }
        }
    }

    #[test]
    fn degenerate_parallelograms_are_errors() {
        let collinear = Parallelogram::new(Vec2::ZERO, Vec2::ONE, Vec2::splat(2.0));
        assert!(
            matches!(collinear, Err(ShapeError::Degenerate { area: 0.0 })),
            "collinear edges: expected Err(Degenerate {{ area: 0.0 }}), got {collinear:?}"
        );
        let tiny = Parallelogram::new(Vec2::ZERO, Vec2::new(1e-20, 0.0), Vec2::new(0.0, 1e-20));
        assert!(
            matches!(tiny, Err(ShapeError::Degenerate { .. })),
            "edges of length 1e-20: expected Err(Degenerate {{ .. }}), got {tiny:?}"
        );
        let nan = Parallelogram::new(Vec2::ZERO, Vec2::new(f32::NAN, 0.0), Vec2::Y);
        assert_eq!(
            nan,
            Err(ShapeError::NotFinite { what: "p1" }),
            "a NaN coordinate in p1"
        );
        let huge = Parallelogram::new(Vec2::ZERO, Vec2::new(1e30, 0.0), Vec2::new(0.0, 1e30));
        assert_eq!(
            huge,
            Err(ShapeError::NotFinite { what: "area" }),
            "edges of length 1e30, whose area overflows"
        );
        let message = collinear.unwrap_err().to_string();
        assert!(
            message.contains("degenerate"),
            "expected the error to say \"degenerate\", got \"{message}\""
        );
    }
}
