//! A sphere, intersected with the quadratic in the form that avoids cancellation.
//!
//! Haines, Günther, Akenine-Möller & Wald, "Precision Improvements for Ray/Sphere
//! Intersection", Ray Tracing Gems (2019), ch. 7, and pbrt-v4's `Sphere`: the discriminant is
//! computed from the ray's closest approach to the centre (no `b² − 4ac` of two nearly equal
//! terms), the two roots as `c/q` and `q/a` with `q = b' + sign(b')·√Δ` (no subtraction of nearly
//! equal terms), and the hit point is re-projected onto the surface.

use std::f32::consts::{PI, TAU};

use glam::{Vec2, Vec3};

use super::error::{ShapeError, check_finite};
use crate::geometry::{Bounds3, Hit, Intersection, Ray};

/// A sphere of centre `centre` and radius `radius > 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sphere {
    centre: Vec3,
    radius: f32,
}

impl Sphere {
    /// The sphere of `centre` and `radius`.
    ///
    /// # Errors
    /// [`ShapeError`] when the radius is not positive or an input is not finite.
    pub fn new(centre: Vec3, radius: f32) -> Result<Self, ShapeError> {
        check_finite("sphere", "the centre", &[centre])?;
        if !radius.is_finite() {
            return Err(ShapeError::NonFinite {
                shape: "sphere",
                what: "the radius",
            });
        }
        if radius <= 0.0 {
            return Err(ShapeError::Degenerate {
                shape: "sphere",
                why: "its radius is not positive",
            });
        }
        Ok(Self { centre, radius })
    }

    /// The centre.
    #[must_use]
    pub fn centre(&self) -> Vec3 {
        self.centre
    }

    /// The radius.
    #[must_use]
    pub fn radius(&self) -> f32 {
        self.radius
    }

    /// The nearest crossing with `0 < t < ray.t_max`, from outside or inside.
    ///
    /// A zero direction, a tangent ray from the surface itself or non-finite input give `None`.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        let d = ray.direction;
        let f = ray.origin - self.centre;
        let a = d.length_squared();
        let b = -f.dot(d); // b' = −b/2 of the textbook quadratic
        let c = f.length_squared() - self.radius * self.radius;
        // Δ/4 = a·(r² − |f + (b'/a)·d|²): the squared distance of the closest approach.
        let closest = f + (b / a) * d;
        let discriminant = a * (self.radius * self.radius - closest.length_squared());
        // Written so that NaN (a non-finite input) also returns.
        if !(discriminant.is_finite() && discriminant >= 0.0 && a > 0.0) {
            return None;
        }
        let q = b + discriminant.sqrt().copysign(b);
        if q == 0.0 {
            return None; // both roots are t = 0: the origin touches the sphere tangentially
        }
        let (t0, t1) = {
            let (r0, r1) = (c / q, q / a);
            if r0 <= r1 { (r0, r1) } else { (r1, r0) }
        };
        let t = if t0 > 0.0 { t0 } else { t1 };
        // The coordinates (an atan2 and an acos) wait for `hit`: the traversal may test many
        // candidates, of which it keeps one.
        (t > 0.0 && t < ray.t_max).then_some(Intersection { t, uv: Vec2::ZERO })
    }

    /// `point` moved radially onto the surface.
    fn project(&self, point: Vec3) -> Vec3 {
        let r = point - self.centre;
        let length = r.length();
        if length > 0.0 {
            self.centre + r * (self.radius / length)
        } else {
            self.centre + Vec3::Z * self.radius
        }
    }

    /// `(φ/2π, θ/π)` of a point on the surface, with φ ∈ [0, 2π) about +z and θ from +z.
    fn uv_at(&self, point: Vec3) -> Vec2 {
        let n = (point - self.centre) / self.radius;
        let phi = n.y.atan2(n.x);
        let phi = if phi < 0.0 { phi + TAU } else { phi };
        Vec2::new(phi / TAU, n.z.clamp(-1.0, 1.0).acos() / PI)
    }

    /// The full hit record of a crossing found by [`Sphere::intersect`].
    #[must_use]
    pub fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        let point = self.project(ray.at(crossing.t));
        let normal = (point - self.centre) / self.radius;
        Hit {
            t: crossing.t,
            point,
            geometric_normal: normal,
            shading_normal: normal,
            uv: self.uv_at(point),
            primitive: 0,
            material: 0,
        }
    }

    /// The same sphere moved by `offset`.
    #[must_use]
    #[inline]
    pub fn translated(&self, offset: Vec3) -> Self {
        Self {
            centre: self.centre + offset,
            ..*self
        }
    }

    /// The bounding box `centre ± radius`.
    #[must_use]
    pub fn bounds(&self) -> Bounds3 {
        Bounds3 {
            min: self.centre - Vec3::splat(self.radius),
            max: self.centre + Vec3::splat(self.radius),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hit_of(s: &Sphere, ray: &Ray) -> Hit {
        s.hit(ray, s.intersect(ray).expect("a hit"))
    }

    fn unit() -> Sphere {
        Sphere::new(Vec3::ZERO, 1.0).expect("a valid sphere")
    }

    #[test]
    fn a_ray_from_outside_hits_the_near_side_with_an_outward_normal() {
        let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::new(0.0, 0.0, -2.0));
        let crossing = unit().intersect(&ray).expect("a hit");
        assert!((crossing.t - 2.0).abs() < 1e-6);
        let hit = unit().hit(&ray, crossing);
        assert_eq!(hit.geometric_normal, Vec3::Z);
        assert!(hit.faces(&ray));
    }

    #[test]
    fn a_ray_from_inside_hits_the_far_side_from_behind() {
        let ray = Ray::new(Vec3::new(0.2, 0.0, 0.0), Vec3::X);
        let crossing = unit().intersect(&ray).expect("a hit");
        assert!((crossing.t - 0.8).abs() < 1e-6);
        assert!(!unit().hit(&ray, crossing).faces(&ray));
    }

    #[test]
    fn far_rays_keep_precision_that_the_textbook_formula_loses() {
        // A small sphere seen from 1e4 away: b² and a·c agree in most of their digits.
        let s = Sphere::new(Vec3::ZERO, 0.01).expect("a valid sphere");
        let ray = Ray::new(Vec3::new(0.0, 0.0, 1e4), -Vec3::Z);
        let t = s.intersect(&ray).expect("a hit").t;
        assert_eq!(t, 1e4 - 0.01);
        // The textbook (−b − √(b² − 4ac)) / 2a rounds the discriminant to 0 and t to 1e4, ten
        // float spacings off.
        let (b, c) = (
            2.0 * ray.origin.dot(ray.direction),
            ray.origin.length_squared() - 1e-4,
        );
        let textbook = (-b - (b * b - 4.0 * c).max(0.0).sqrt()) / 2.0;
        assert_eq!(textbook, 1e4);
    }

    #[test]
    fn misses_tangents_and_bounded_rays_report_nothing() {
        let s = unit();
        assert!(
            s.intersect(&Ray::new(Vec3::new(0.0, 2.0, 5.0), -Vec3::Z))
                .is_none()
        );
        assert!(
            s.intersect(&Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::Z))
                .is_none()
        );
        let short = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).with_t_max(3.0);
        assert!(s.intersect(&short).is_none());
        assert!(
            s.intersect(&Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO))
                .is_none()
        );
        // Tangent from a point on the surface: both roots are 0.
        assert!(s.intersect(&Ray::new(Vec3::Z, Vec3::X)).is_none());
    }

    #[test]
    fn degenerate_spheres_are_refused() {
        assert!(Sphere::new(Vec3::ZERO, 0.0).is_err());
        assert!(Sphere::new(Vec3::ZERO, -1.0).is_err());
        assert!(Sphere::new(Vec3::NAN, 1.0).is_err());
        assert!(Sphere::new(Vec3::ZERO, f32::INFINITY).is_err());
    }

    /// A sphere off the origin of radius 3: `R + R ≠ R·R ≠ R / R`.
    fn off_centre() -> Sphere {
        Sphere::new(Vec3::new(1.0, 2.0, 3.0), 3.0).expect("a valid sphere")
    }

    #[test]
    fn accessors_give_the_sphere_as_built() {
        let s = off_centre();
        assert_eq!((s.centre(), s.radius()), (Vec3::new(1.0, 2.0, 3.0), 3.0));
    }

    #[test]
    fn an_off_centre_sphere_is_hit_at_its_distance_with_an_outward_unit_normal() {
        // From 10 above the centre along a direction of length 2: the surface is 7 away, t = 3.5.
        let s = off_centre();
        let ray = Ray::new(
            s.centre() + Vec3::new(0.0, 0.0, 10.0),
            Vec3::new(0.0, 0.0, -2.0),
        );
        let crossing = s.intersect(&ray).expect("a hit");
        assert!((crossing.t - 3.5).abs() < 1e-6, "t = {}", crossing.t);
        let hit = s.hit(&ray, crossing);
        assert_eq!(hit.point, s.centre() + Vec3::new(0.0, 0.0, 3.0));
        assert_eq!(hit.geometric_normal, Vec3::Z);
    }

    #[test]
    fn a_ray_from_the_surface_meets_only_the_far_side() {
        // The root t = 0 is the origin itself: inward the ray meets the far side across the
        // diameter 6 (t = 3 for a direction of length 2), outward it meets nothing.
        let s = off_centre();
        let top = s.centre() + Vec3::new(0.0, 0.0, 3.0);
        let inward = s.intersect(&Ray::new(top, Vec3::new(0.0, 0.0, -2.0)));
        assert_eq!(inward.map(|c| c.t), Some(3.0));
        assert!(s.intersect(&Ray::new(top, Vec3::Z)).is_none());
    }

    #[test]
    fn hit_points_are_reprojected_onto_the_sphere() {
        // A ray from 1e3 away computes o + t·d about 1e-4 off the surface; the projected point
        // is within a few ulps of its coordinates (up to about 6) of the radius.
        let s = off_centre();
        let off_surface = |p: Vec3| ((p - s.centre()).length() - s.radius()).abs();
        let (mut worst_raw, mut worst) = (0.0f32, 0.0f32);
        for k in 0..64 {
            let angle = TAU * k as f32 / 64.0;
            let outward = Vec3::new(angle.cos(), angle.sin(), 0.5).normalize();
            let target = s.centre() + s.radius() * outward;
            let origin = target + 1e3 * (outward + Vec3::new(0.1, -0.2, 0.3)).normalize();
            let ray = Ray::new(origin, target - origin);
            let crossing = s.intersect(&ray).expect("a hit");
            worst_raw = worst_raw.max(off_surface(ray.at(crossing.t)));
            worst = worst.max(off_surface(s.hit(&ray, crossing).point));
        }
        let ulps = 8.0 * f32::EPSILON * 6.0;
        assert!(worst <= ulps, "{worst} off the surface");
        assert!(
            worst_raw > 10.0 * ulps,
            "the rays were not far enough: {worst_raw}"
        );
    }

    #[test]
    fn a_hit_exactly_at_t_max_is_outside_the_range() {
        let s = off_centre();
        let ray = Ray::new(s.centre() + Vec3::new(0.0, 0.0, 10.0), -Vec3::Z);
        assert!(s.intersect(&ray.with_t_max(7.0)).is_none());
        let just_past = ray.with_t_max(7f32.next_up());
        assert_eq!(s.intersect(&just_past).map(|c| c.t), Some(7.0));
    }

    #[test]
    fn coordinates_are_the_hits_spherical_angles() {
        // p = c + R·(sin θ cos φ, sin θ sin φ, cos θ) with φ = 2πu ∈ [0, 2π), θ = πv.
        let s = off_centre();
        let at = |uv: Vec2| {
            let (phi, theta) = (TAU * uv.x, PI * uv.y);
            s.centre()
                + s.radius()
                    * Vec3::new(
                        theta.sin() * phi.cos(),
                        theta.sin() * phi.sin(),
                        theta.cos(),
                    )
        };
        for direction in [
            Vec3::new(1.0, 0.0, 0.0),
            Vec3::new(0.3, 0.5, 0.8),
            Vec3::new(-0.6, 0.2, -0.3),
            Vec3::new(0.2, -0.9, 0.1),
            Vec3::new(-0.4, -0.4, 0.7),
        ] {
            let target = s.centre() + s.radius() * direction.normalize();
            let origin = target + 4.0 * direction;
            let ray = Ray::new(origin, target - origin);
            let uv = hit_of(&s, &ray).uv;
            assert!((0.0..1.0).contains(&uv.x), "{uv}");
            assert!((0.0..=1.0).contains(&uv.y), "{uv}");
            assert!((at(uv) - target).length() < 1e-5, "{direction}");
        }
        // φ = 0 on the +x side: u = 0, not 1.
        let ray = Ray::new(s.centre() + Vec3::new(10.0, 0.0, 0.0), -Vec3::X);
        assert_eq!(hit_of(&s, &ray).uv, Vec2::new(0.0, 0.5));
    }

    #[test]
    fn a_sphere_smaller_than_the_float_spacing_still_gives_a_finite_hit() {
        // At 1e5 the spacing is 2⁻⁷, so the hit point rounds onto the centre itself, where
        // projecting radially has no direction to go.
        let s = Sphere::new(Vec3::splat(1e5), 1e-3).expect("a valid sphere");
        let ray = Ray::new(Vec3::new(1e5, 1e5, 1e5 + 10.0), -Vec3::Z);
        let crossing = s.intersect(&ray).expect("a hit");
        let hit = s.hit(&ray, crossing);
        assert!(hit.uv.is_finite() && hit.point.is_finite() && hit.geometric_normal.is_finite());
        let spacing = 2f32.powi(-7);
        assert!(((hit.point - s.centre()).length() - s.radius()).abs() <= spacing);
    }
}
