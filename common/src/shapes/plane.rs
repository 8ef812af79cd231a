//! An infinite plane through a point with a normal. It has no bounding box, so the scene keeps
//! it outside the BVH and tests it beside the traversal.

use glam::{Vec2, Vec3};

use super::disc::plane_crossing;
use super::error::{ShapeError, check_finite};
use crate::geometry::{Hit, Intersection, Ray, unit_vector};

/// The plane through `point` with unit normal `normal`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    point: Vec3,
    normal: Vec3,
}

impl Plane {
    /// The plane through `point` facing `normal` (normalised here, whatever its length).
    ///
    /// # Errors
    /// [`ShapeError`] when the normal is zero or an input is not finite.
    pub fn new(point: Vec3, normal: Vec3) -> Result<Self, ShapeError> {
        check_finite("plane", "the point or normal", &[point, normal])?;
        let normal = unit_vector(normal).ok_or(ShapeError::Degenerate {
            shape: "plane",
            why: "its normal is zero",
        })?;
        Ok(Self { point, normal })
    }

    /// The unit normal.
    #[must_use]
    pub fn normal(&self) -> Vec3 {
        self.normal
    }

    /// The crossing with `0 < t < ray.t_max`, from either side; `uv` are the hit point's
    /// coordinates along the plane's own orthonormal pair. A parallel ray gives `None`.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        let t = plane_crossing(self.point, self.normal, ray)?;
        let (s, u) = self.normal.any_orthonormal_pair();
        let offset = ray.at(t) - self.point;
        Some(Intersection {
            t,
            uv: Vec2::new(offset.dot(s), offset.dot(u)),
        })
    }

    /// The full hit record of a crossing found by [`Plane::intersect`].
    #[must_use]
    pub fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        let offset = ray.at(crossing.t) - self.point;
        Hit {
            t: crossing.t,
            point: self.point + (offset - self.normal * self.normal.dot(offset)),
            geometric_normal: self.normal,
            shading_normal: self.normal,
            uv: crossing.uv,
            primitive: 0,
            material: 0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ray_toward_the_plane_hits_it_and_a_parallel_one_does_not() {
        let plane = Plane::new(Vec3::new(0.0, -1.0, 0.0), Vec3::Y).expect("a valid plane");
        let ray = Ray::new(Vec3::new(3.0, 1.0, -7.0), -Vec3::Y);
        let crossing = plane.intersect(&ray).expect("a hit");
        assert_eq!(crossing.t, 2.0);
        assert_eq!(plane.hit(&ray, crossing).point, Vec3::new(3.0, -1.0, -7.0));
        assert!(plane.intersect(&Ray::new(Vec3::ZERO, Vec3::X)).is_none());
        assert!(plane.intersect(&Ray::new(Vec3::ZERO, Vec3::Y)).is_none());
        assert!(Plane::new(Vec3::ZERO, Vec3::ZERO).is_err());
    }

    /// A tilted plane through a point with a component along the plane.
    fn tilted() -> (Plane, Vec3) {
        let point = Vec3::new(1.0, -1.0, 2.0);
        (
            Plane::new(point, Vec3::new(0.3, 1.0, -0.2)).expect("a valid plane"),
            point,
        )
    }

    #[test]
    fn the_normal_is_normalised() {
        let (plane, _) = tilted();
        let expected = Vec3::new(0.3, 1.0, -0.2) / 1.13f32.sqrt();
        assert!((plane.normal() - expected).length() < 1e-6);
    }

    #[test]
    fn coordinates_run_along_the_normals_orthonormal_pair_from_the_point() {
        let (plane, point) = tilted();
        let (s, t) = plane.normal().any_orthonormal_pair();
        for uv in [Vec2::new(1.5, -0.75), Vec2::new(-2.0, 0.25), Vec2::ZERO] {
            let target = point + uv.x * s + uv.y * t;
            let origin = target + 2.0 * plane.normal() + Vec3::new(0.5, 0.0, -0.25);
            let ray = Ray::new(origin, target - origin);
            let crossing = plane.intersect(&ray).expect("a hit");
            assert!((crossing.t - 1.0).abs() < 1e-5);
            assert!(
                (crossing.uv - uv).abs().max_element() < 1e-5,
                "{uv} → {}",
                crossing.uv
            );
            let hit = plane.hit(&ray, crossing);
            assert!(
                (hit.point - target).length() < 1e-5,
                "{target} → {}",
                hit.point
            );
        }
    }

    #[test]
    fn hit_points_are_reprojected_onto_the_plane() {
        // As for the disc: a ray from 1e3 away computes o + t·d about 1e-4 off the plane, the
        // re-projected point lies within a few ulps of its coordinates (about 2) of it.
        let (plane, point) = tilted();
        let (s, t) = plane.normal().any_orthonormal_pair();
        let off_plane = |p: Vec3| (p - point).dot(plane.normal()).abs();
        let (mut worst_raw, mut worst) = (0.0f32, 0.0f32);
        for k in 0..64 {
            let angle = std::f32::consts::TAU * k as f32 / 64.0;
            let target = point + 0.5 * (angle.cos() * s + angle.sin() * t);
            let away = (plane.normal() + 0.3 * (angle.sin() * s + angle.cos() * t)).normalize();
            let origin = target + 1e3 * away;
            let ray = Ray::new(origin, target - origin);
            let crossing = plane.intersect(&ray).expect("a hit");
            worst_raw = worst_raw.max(off_plane(ray.at(crossing.t)));
            worst = worst.max(off_plane(plane.hit(&ray, crossing).point));
        }
        let ulps = 8.0 * f32::EPSILON * point.abs().max_element();
        assert!(worst <= ulps, "{worst} off the plane");
        assert!(
            worst_raw > 10.0 * ulps,
            "the rays were not far enough: {worst_raw}"
        );
    }
}
