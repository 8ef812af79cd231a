//! A parallelogram in the lecture's form `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`, u, v ∈ [0, 1].
//!
//! It spans `p0 → p1` and `p0 → p2`; its fourth corner is `p3 = p1 + p2 − p0`. It is intersected
//! as the two triangles `(p0, p1, p2)` and `(p3, p2, p1)` with the watertight test of Woop,
//! Benthin & Wald (JCGT 2013), so no ray slips through its diagonal, and rays through its outer
//! edges are decided as consistently as for a triangle. The ray's frame of that test (its
//! permutation of axes and its shear, three divisions) is set up once for both triangles, and
//! each of the four corners is moved into it once.

use glam::{Vec2, Vec3};

use super::error::{ShapeError, check_area, check_finite};
use super::triangle::intersect_watertight_pair;
use crate::geometry::{Bounds3, Hit, Intersection, Ray};

/// A parallelogram with corner `p0` spanning `p0 → p1` and `p0 → p2`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parallelogram {
    p0: Vec3,
    p1: Vec3,
    p2: Vec3,
    p3: Vec3,
}

impl Parallelogram {
    /// The parallelogram `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`; its geometric normal is
    /// `(p1 − p0) × (p2 − p0)` normalised.
    ///
    /// # Errors
    /// [`ShapeError`] when a corner is not finite or the corners are collinear or so close that
    /// the normal cannot be computed in f32 (an area below about 1e-19).
    pub fn new(p0: Vec3, p1: Vec3, p2: Vec3) -> Result<Self, ShapeError> {
        check_finite("parallelogram", "a corner", &[p0, p1, p2])?;
        check_area("parallelogram", [p0, p1, p2])?;
        Ok(Self {
            p0,
            p1,
            p2,
            p3: p1 + p2 - p0,
        })
    }

    /// The corners `p0, p1, p2` it was built from.
    #[must_use]
    pub fn corners(&self) -> [Vec3; 3] {
        [self.p0, self.p1, self.p2]
    }

    /// The point `p(u, v)`.
    #[must_use]
    pub fn point_at(&self, uv: Vec2) -> Vec3 {
        (1.0 - uv.x - uv.y) * self.p0 + uv.x * self.p1 + uv.y * self.p2
    }

    /// The crossing with `0 < t < ray.t_max`, seen from either side, with the lecture's `(u, v)`.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        let corners = [self.p0, self.p1, self.p2, self.p3];
        intersect_watertight_pair(corners, ray).map(|(crossing, second)| {
            if second {
                // In (p3, p2, p1) barycentrics (a, b) of p2, p1: p = p0 + (1 − a)·e1 + (1 − b)·e2.
                Intersection {
                    t: crossing.t,
                    uv: Vec2::new(1.0 - crossing.uv.x, 1.0 - crossing.uv.y),
                }
            } else {
                crossing
            }
        })
    }

    /// The full hit record of a crossing found by [`Parallelogram::intersect`].
    #[must_use]
    pub fn hit(&self, _ray: &Ray, crossing: Intersection) -> Hit {
        let normal = (self.p1 - self.p0).cross(self.p2 - self.p0).normalize();
        Hit {
            t: crossing.t,
            point: self.point_at(crossing.uv),
            geometric_normal: normal,
            shading_normal: normal,
            uv: crossing.uv,
            primitive: 0,
            material: 0,
        }
    }

    /// The same parallelogram moved by `offset`.
    #[must_use]
    #[inline]
    pub fn translated(&self, offset: Vec3) -> Self {
        Self {
            p0: self.p0 + offset,
            p1: self.p1 + offset,
            p2: self.p2 + offset,
            p3: self.p3 + offset,
        }
    }

    /// The box of the four corners.
    #[must_use]
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::from_points([self.p0, self.p1, self.p2, self.p3])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> Parallelogram {
        Parallelogram::new(Vec3::ZERO, Vec3::X, Vec3::Y).expect("a valid parallelogram")
    }

    #[test]
    fn both_halves_report_the_lectures_coordinates() {
        for uv in [
            Vec2::new(0.25, 0.5),
            Vec2::new(0.75, 0.5),
            Vec2::new(0.9, 0.8),
        ] {
            let ray = Ray::new(uv.extend(1.0), -Vec3::Z);
            let crossing = square().intersect(&ray).expect("a hit");
            assert!(
                (crossing.uv - uv).abs().max_element() < 1e-6,
                "{uv} → {}",
                crossing.uv
            );
            let hit = square().hit(&ray, crossing);
            assert!((hit.point - uv.extend(0.0)).length() < 1e-6);
            assert_eq!(hit.geometric_normal, Vec3::Z);
        }
    }

    #[test]
    fn rays_beside_it_or_in_its_plane_miss() {
        let p = square();
        assert!(
            p.intersect(&Ray::new(Vec3::new(1.1, 0.5, 1.0), -Vec3::Z))
                .is_none()
        );
        assert!(
            p.intersect(&Ray::new(Vec3::new(-0.1, 0.5, 1.0), -Vec3::Z))
                .is_none()
        );
        assert!(
            p.intersect(&Ray::new(Vec3::new(-1.0, 0.5, 0.0), Vec3::X))
                .is_none()
        );
    }

    #[test]
    fn rays_through_the_diagonal_never_slip_between_the_halves() {
        let p = Parallelogram::new(Vec3::new(0.1, 0.2, 0.3), Vec3::new(1.3, 0.1, -0.2), Vec3::Y)
            .expect("a valid parallelogram");
        let [_, p1, p2] = p.corners();
        for i in 0..=1000 {
            let target = p1 + (i as f32 / 1000.0) * (p2 - p1);
            for origin in [Vec3::new(0.3, -0.4, 2.0), Vec3::new(-1.0, 2.0, -1.5)] {
                let ray = Ray::new(origin, target - origin);
                assert!(p.intersect(&ray).is_some(), "{ray:?}");
            }
        }
    }

    #[test]
    fn collinear_corners_are_refused() {
        assert!(Parallelogram::new(Vec3::ZERO, Vec3::X, -Vec3::X).is_err());
        assert!(Parallelogram::new(Vec3::ZERO, Vec3::INFINITY, Vec3::Y).is_err());
    }

    /// A parallelogram off the origin, in no axis plane.
    fn general() -> Parallelogram {
        Parallelogram::new(
            Vec3::new(1.0, -0.5, 2.0),
            Vec3::new(2.5, 0.3, 1.6),
            Vec3::new(0.8, 1.7, 2.4),
        )
        .expect("a valid parallelogram")
    }

    #[test]
    fn its_corners_are_where_the_lectures_form_puts_them() {
        let p = general();
        let [p0, p1, p2] = p.corners();
        assert_eq!(
            [p0, p1, p2],
            [
                Vec3::new(1.0, -0.5, 2.0),
                Vec3::new(2.5, 0.3, 1.6),
                Vec3::new(0.8, 1.7, 2.4)
            ]
        );
        let corners = [
            (0.0, 0.0, p0),
            (1.0, 0.0, p1),
            (0.0, 1.0, p2),
            (1.0, 1.0, p1 + p2 - p0),
        ];
        for (u, v, corner) in corners {
            let at = p.point_at(Vec2::new(u, v));
            assert!((at - corner).length() < 1e-6, "({u}, {v}) → {at}");
        }
    }

    #[test]
    fn hits_off_the_origin_land_on_the_ray_with_the_corners_normal() {
        let p = general();
        let [p0, p1, p2] = p.corners();
        let normal = (p1 - p0).cross(p2 - p0).normalize();
        for uv in [Vec2::new(0.3, 0.2), Vec2::new(0.8, 0.7)] {
            let target = p0 + uv.x * (p1 - p0) + uv.y * (p2 - p0);
            let origin = target + Vec3::new(0.5, -0.4, 3.0);
            let ray = Ray::new(origin, target - origin);
            let hit = p.hit(&ray, p.intersect(&ray).expect("a hit"));
            assert!(
                (hit.uv - uv).abs().max_element() < 1e-5,
                "{uv} → {}",
                hit.uv
            );
            assert!(
                (hit.point - target).length() < 1e-5,
                "{target} → {}",
                hit.point
            );
            assert!((hit.geometric_normal - normal).length() < 1e-6);
        }
    }
}
