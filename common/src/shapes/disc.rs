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

    /// The crossing with `0 < t < ray.t_max`, seen from either side; a ray parallel to the disc
    /// gives `None`. Its coordinates wait for [`Disc::hit`]: the traversal may test many
    /// candidates, of which it keeps one.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        let t = plane_crossing(self.centre, self.normal, ray)?;
        let offset = ray.at(t) - self.centre;
        let in_plane = offset - self.normal * self.normal.dot(offset);
        (in_plane.length_squared() <= self.radius * self.radius)
            .then_some(Intersection { t, uv: Vec2::ZERO })
    }

    /// `(φ/2π, r/R)` of the in-plane offset from the centre.
    fn uv_at(&self, in_plane: Vec3) -> Vec2 {
        let (s, u) = self.normal.any_orthonormal_pair();
        let phi = in_plane.dot(u).atan2(in_plane.dot(s));
        let phi = if phi < 0.0 { phi + TAU } else { phi };
        Vec2::new(phi / TAU, in_plane.length_squared().sqrt() / self.radius)
    }

    /// The full hit record of a crossing found by [`Disc::intersect`], with `uv = (φ/2π, r/R)`.
    #[must_use]
    pub fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        let offset = ray.at(crossing.t) - self.centre;
        let in_plane = offset - self.normal * self.normal.dot(offset);
        Hit {
            t: crossing.t,
            point: self.centre + in_plane,
            geometric_normal: self.normal,
            shading_normal: self.normal,
            uv: self.uv_at(in_plane),
            primitive: 0,
            material: 0,
        }
    }

    /// The same disc moved by `offset`.
    #[must_use]
    #[inline]
    pub fn translated(&self, offset: Vec3) -> Self {
        Self {
            centre: self.centre + offset,
            ..*self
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
        let hit = disc().hit(&ray, crossing);
        assert!((hit.uv.y - 0.5).abs() < 1e-6);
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

    /// A disc off the origin, tilted, of a radius other than 2 (where `R + R = R·R`).
    fn tilted_disc() -> Disc {
        Disc::new(Vec3::new(1.0, -2.0, 3.0), Vec3::new(0.3, -0.5, 0.8), 3.0).expect("a valid disc")
    }

    #[test]
    fn accessors_give_the_disc_as_built_with_a_unit_normal() {
        let d = Disc::new(Vec3::new(1.0, -2.0, 3.0), Vec3::new(0.0, 3.0, 4.0), 2.5).expect("disc");
        assert_eq!(d.centre(), Vec3::new(1.0, -2.0, 3.0));
        assert!((d.normal() - Vec3::new(0.0, 0.6, 0.8)).length() < 1e-6);
        assert_eq!(d.radius(), 2.5);
    }

    #[test]
    fn coordinates_are_the_polar_coordinates_of_the_hit_in_the_discs_frame() {
        // p(u, v) = c + R·v·(cos 2πu · s + sin 2πu · t), with (s, t) the normal's orthonormal
        // pair; u ∈ [0, 1). Rays come from either side with directions of length ≠ 1.
        let d = tilted_disc();
        let (s, t) = d.normal().any_orthonormal_pair();
        let at = |uv: Vec2| {
            let phi = TAU * uv.x;
            d.centre() + d.radius() * uv.y * (phi.cos() * s + phi.sin() * t)
        };
        for (i, u) in [0.05, 0.3, 0.55, 0.8, 0.95].into_iter().enumerate() {
            for v in [0.2, 0.9] {
                let target = at(Vec2::new(u, v));
                let side = if i % 2 == 0 { 2.0 } else { -3.0 };
                let origin = target + side * d.normal() + Vec3::new(0.4, 0.2, -0.3);
                let ray = Ray::new(origin, target - origin);
                let crossing = d.intersect(&ray).expect("a hit");
                assert!((crossing.t - 1.0).abs() < 1e-5, "t = {}", crossing.t);
                let hit = d.hit(&ray, crossing);
                assert!((0.0..1.0).contains(&hit.uv.x), "{}", hit.uv);
                assert!((hit.uv - Vec2::new(u, v)).abs().max_element() < 1e-5);
                assert!(
                    (hit.point - target).length() < 1e-5,
                    "{} → {}",
                    target,
                    hit.point
                );
                assert!((at(hit.uv) - target).length() < 1e-5);
            }
        }
    }

    #[test]
    fn the_angle_starts_at_zero_on_the_frames_first_axis() {
        let d = Disc::new(Vec3::new(1.0, -2.0, 3.0), Vec3::Z, 2.0).expect("a valid disc");
        let (s, _) = Vec3::Z.any_orthonormal_pair();
        let target = d.centre() + 1.5 * s;
        let ray = Ray::new(target + 2.0 * Vec3::Z, -Vec3::Z);
        let crossing = d.intersect(&ray).expect("a hit");
        assert_eq!(d.hit(&ray, crossing).uv, Vec2::new(0.0, 0.75));
    }

    #[test]
    fn the_rim_belongs_to_the_disc() {
        // Exactly at r = R (r² = R² in f32), the point lies within the radius.
        let d = Disc::new(Vec3::new(1.0, -2.0, 3.0), Vec3::Z, 2.0).expect("a valid disc");
        let ray = Ray::new(Vec3::new(3.0, -2.0, 5.0), -Vec3::Z);
        let crossing = d.intersect(&ray).expect("a hit on the rim");
        assert_eq!(d.hit(&ray, crossing).uv.y, 1.0);
    }

    #[test]
    fn the_range_is_open_at_both_ends() {
        let d = Disc::new(Vec3::new(1.0, -2.0, 3.0), Vec3::Z, 2.0).expect("a valid disc");
        // From the disc itself the crossing is at t = 0, which is not in (0, t_max).
        for direction in [Vec3::new(1.0, 0.0, 1.0), -Vec3::Z] {
            assert!(d.intersect(&Ray::new(d.centre(), direction)).is_none());
        }
        let ray = Ray::new(Vec3::new(1.5, -2.0, 5.0), -Vec3::Z);
        assert!(d.intersect(&ray.with_t_max(2.0)).is_none());
        let just_past = ray.with_t_max(2f32.next_up());
        assert_eq!(d.intersect(&just_past).map(|c| c.t), Some(2.0));
    }

    #[test]
    fn the_box_of_a_tilted_disc_touches_its_rim() {
        // Along axis i the rim reaches R·√(1 − n_i²) from the centre: for n = (0.6, 0, 0.8)
        // and R = 5, the extents 4, 5 and 3.
        let d = Disc::new(Vec3::new(1.0, -2.0, 3.0), Vec3::new(3.0, 0.0, 4.0), 5.0).expect("disc");
        let b = d.bounds();
        let extent = Vec3::new(4.0, 5.0, 3.0);
        assert!(
            (b.min - (d.centre() - extent)).abs().max_element() < 1e-5,
            "{b:?}"
        );
        assert!(
            (b.max - (d.centre() + extent)).abs().max_element() < 1e-5,
            "{b:?}"
        );
    }

    #[test]
    fn hit_points_are_reprojected_onto_the_plane() {
        // A ray from 1e3 away computes o + t·d with errors of about 1e-4; the re-projected point
        // is off the plane by a few ulps of its own coordinates (up to about 3) at most.
        let d = tilted_disc();
        let (s, t) = d.normal().any_orthonormal_pair();
        let on_plane = |p: Vec3| (p - d.centre()).dot(d.normal()).abs();
        let (mut worst_raw, mut worst) = (0.0f32, 0.0f32);
        for k in 0..64 {
            let angle = TAU * k as f32 / 64.0;
            let target = d.centre() + 0.5 * (angle.cos() * s + angle.sin() * t);
            let away = (d.normal() + 0.3 * (angle.sin() * s + angle.cos() * t)).normalize();
            let origin = target + 1e3 * away;
            let ray = Ray::new(origin, target - origin);
            let crossing = d.intersect(&ray).expect("a hit");
            worst_raw = worst_raw.max(on_plane(ray.at(crossing.t)));
            worst = worst.max(on_plane(d.hit(&ray, crossing).point));
        }
        let ulps = 8.0 * f32::EPSILON * d.centre().abs().max_element();
        assert!(worst <= ulps, "{worst} off the plane");
        assert!(
            worst_raw > 10.0 * ulps,
            "the rays were not far enough: {worst_raw}"
        );
    }
}
