//! A flat disc: a centre, a normal and a radius.
//!
//! The ray meets the disc's plane at `t = n·(c − o) / (n·d)`; the hit counts when the point lies
//! within the radius. Its coordinates follow the lecture's `p(u, v) = polar(R·v, 2π·u)` in the
//! disc's own frame (Duff et al. 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1)).

use std::f32::consts::TAU;

use glam::{Vec2, Vec3};

use super::error::{ShapeError, check_finite};
use crate::geometry::{Bounds3, Hit, Intersection, Ray, unit_vector};

/// A disc of centre `centre`, unit normal `normal` and radius `radius > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    centre: Vec3,
    normal: Vec3,
    radius: f32,
}

impl Disc {
    /// The disc around `centre` facing `normal` (normalised here, whatever its length) of
    /// `radius`.
    ///
    /// # Errors
    /// [`ShapeError`] when the radius is not positive, the normal is zero or an input is not
    /// finite.
    pub fn new(centre: Vec3, normal: Vec3, radius: f32) -> Result<Self, ShapeError> {
        check_finite("disc", "the centre or normal", &[centre, normal])?;
        if !radius.is_finite() {
            return Err(ShapeError::NonFinite {
                shape: "disc",
                what: "the radius",
            });
        }
        let normal = unit_vector(normal).filter(|_| radius > 0.0);
        let normal = normal.ok_or(ShapeError::Degenerate {
            shape: "disc",
            why: "its radius is not positive or its normal is zero",
        })?;
        Ok(Self {
            centre,
            normal,
            radius,
        })
    }

    /// The centre.
    #[must_use]
    pub fn centre(&self) -> Vec3 {
        self.centre
    }

    /// The unit normal.
    #[must_use]
    pub fn normal(&self) -> Vec3 {
        self.normal
    }

    /// The radius.
    #[must_use]
    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// The crossing with `0 < t < ray.t_max`, seen from either side, with `uv = (φ/2π, r/R)`.
    /// A ray parallel to the disc gives `None`.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        let t = plane_crossing(self.centre, self.normal, ray)?;
        let offset = ray.at(t) - self.centre;
        let in_plane = offset - self.normal * self.normal.dot(offset);
        let r2 = in_plane.length_squared();
        if r2 > self.radius * self.radius {
            return None;
        }
        let (s, u) = self.normal.any_orthonormal_pair();
        let phi = in_plane.dot(u).atan2(in_plane.dot(s));
        let phi = if phi < 0.0 { phi + TAU } else { phi };
        Some(Intersection {
            t,
            uv: Vec2::new(phi / TAU, r2.sqrt() / self.radius),
        })
    }

    /// The full hit record of a crossing found by [`Disc::intersect`].
    #[must_use]
    pub fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        let offset = ray.at(crossing.t) - self.centre;
        Hit {
            t: crossing.t,
            point: self.centre + (offset - self.normal * self.normal.dot(offset)),
            geometric_normal: self.normal,
            shading_normal: self.normal,
            uv: crossing.uv,
            primitive: 0,
            material: 0,
        }
    }

    /// The tight box: `radius·√(1 − n_i²)` about the centre along each axis.
    #[must_use]
    pub fn bounds(&self) -> Bounds3 {
        let extent = self.radius
            * (Vec3::ONE - self.normal * self.normal)
                .max(Vec3::ZERO)
                .powf(0.5);
        Bounds3 {
            min: self.centre - extent,
            max: self.centre + extent,
        }
    }
}

/// The parameter `t ∈ (0, ray.t_max)` where `ray` crosses the plane through `point` with normal
/// `normal`, or `None` for a parallel ray, a crossing behind the origin or a non-finite result.
pub(crate) fn plane_crossing(point: Vec3, normal: Vec3, ray: &Ray) -> Option<f32> {
    let denominator = normal.dot(ray.direction);
    if denominator == 0.0 {
        return None;
    }
    let t = normal.dot(point - ray.origin) / denominator;
    (t > 0.0 && t < ray.t_max && t.is_finite()).then_some(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn disc() -> Disc {
        Disc::new(Vec3::ZERO, Vec3::Z, 2.0).expect("a valid disc")
    }

    #[test]
    fn a_ray_within_the_radius_hits_at_its_distance_from_the_centre() {
        let ray = Ray::new(Vec3::new(1.0, 0.0, 3.0), -Vec3::Z);
        let crossing = disc().intersect(&ray).expect("a hit");
        assert_eq!(crossing.t, 3.0);
        assert!((crossing.uv.y - 0.5).abs() < 1e-6);
        let hit = disc().hit(&ray, crossing);
        assert_eq!(hit.point, Vec3::new(1.0, 0.0, 0.0));
        assert_eq!(hit.geometric_normal, Vec3::Z);
    }

    #[test]
    fn rays_outside_the_radius_or_parallel_miss() {
        let d = disc();
        assert!(
            d.intersect(&Ray::new(Vec3::new(2.1, 0.0, 3.0), -Vec3::Z))
                .is_none()
        );
        assert!(
            d.intersect(&Ray::new(Vec3::new(-5.0, 0.0, 0.0), Vec3::X))
                .is_none()
        );
        assert!(
            d.intersect(&Ray::new(Vec3::new(0.0, 0.0, 1.0), Vec3::Z))
                .is_none()
        );
    }

    #[test]
    fn the_box_is_tight_for_a_tilted_disc() {
        let d = Disc::new(Vec3::ZERO, Vec3::X, 1.0).expect("a valid disc");
        let b = d.bounds();
        assert_eq!(b.min, Vec3::new(0.0, -1.0, -1.0));
        assert_eq!(b.max, Vec3::new(0.0, 1.0, 1.0));
    }

    #[test]
    fn degenerate_discs_are_refused() {
        assert!(Disc::new(Vec3::ZERO, Vec3::Z, 0.0).is_err());
        assert!(Disc::new(Vec3::ZERO, Vec3::ZERO, 1.0).is_err());
        assert!(Disc::new(Vec3::ZERO, Vec3::Z, f32::NAN).is_err());
    }
}
