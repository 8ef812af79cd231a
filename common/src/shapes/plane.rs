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
}
