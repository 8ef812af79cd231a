//! A triangle, intersected watertightly.
//!
//! Woop, Benthin & Wald, "Watertight Ray/Triangle Intersection", JCGT 2(1), 2013. The ray is
//! turned into the +z axis by a permutation of axes (the largest direction component becomes z)
//! and a shear; the test is then three 2-D edge functions of the sheared vertices. Two triangles
//! sharing an edge evaluate the same edge function with the same operands, so a ray through the
//! edge is never lost between them. An edge function that is exactly 0 in f32 is recomputed in
//! f64, as the paper does, so the sign of a ray through an edge or vertex is decided consistently.
//!
//! A zero-area triangle is refused by [`Triangle::new`]; should rounding make a triangle
//! degenerate for some ray anyway (its determinant `U + V + W` is 0), it reports no hit.

use glam::{Vec2, Vec3};

use super::error::{ShapeError, check_area, check_finite};
use crate::geometry::{Bounds3, Hit, Intersection, Ray, unit_vector};

/// A triangle `p0, p1, p2` with optional vertex normals for shading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triangle {
    vertices: [Vec3; 3],
    normals: Option<[Vec3; 3]>,
}

impl Triangle {
    /// The triangle with corners `p0, p1, p2`; its geometric normal is `(p1 − p0) × (p2 − p0)`
    /// normalised.
    ///
    /// # Errors
    /// [`ShapeError`] when a corner is not finite or the corners are collinear or so close that
    /// the normal cannot be computed in f32 (an area below about 1e-19).
    pub fn new(p0: Vec3, p1: Vec3, p2: Vec3) -> Result<Self, ShapeError> {
        check_finite("triangle", "a corner", &[p0, p1, p2])?;
        check_area("triangle", [p0, p1, p2])?;
        Ok(Self {
            vertices: [p0, p1, p2],
            normals: None,
        })
    }

    /// The same triangle with the vertex normals `normals` (one per corner) for shading.
    ///
    /// # Errors
    /// [`ShapeError`] when a normal is zero or not finite; any other length is normalised.
    pub fn with_normals(self, normals: [Vec3; 3]) -> Result<Self, ShapeError> {
        check_finite("triangle", "a vertex normal", &normals)?;
        let [n0, n1, n2] = normals.map(unit_vector);
        let normals = n0.zip(n1).zip(n2).ok_or(ShapeError::Degenerate {
            shape: "triangle",
            why: "a vertex normal is zero",
        })?;
        let ((n0, n1), n2) = normals;
        Ok(Self {
            normals: Some([n0, n1, n2]),
            ..self
        })
    }

    /// The corners `p0, p1, p2`.
    #[must_use]
    pub fn vertices(&self) -> [Vec3; 3] {
        self.vertices
    }

    /// The crossing with `0 < t < ray.t_max`, seen from either side, with barycentrics
    /// `uv = (u, v)` of `p1` and `p2`. Rays in the triangle's plane or with a zero direction give
    /// `None`.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        intersect_watertight(self.vertices, ray)
    }

    /// The full hit record of a crossing found by [`Triangle::intersect`].
    #[must_use]
    pub fn hit(&self, _ray: &Ray, crossing: Intersection) -> Hit {
        let [p0, p1, p2] = self.vertices;
        let (u, v) = (crossing.uv.x, crossing.uv.y);
        let geometric_normal = (p1 - p0).cross(p2 - p0).normalize();
        let shading_normal = self.normals.map_or(geometric_normal, |[n0, n1, n2]| {
            let n = ((1.0 - u - v) * n0 + u * n1 + v * n2).normalize_or(geometric_normal);
            if n.dot(geometric_normal) < 0.0 { -n } else { n }
        });
        Hit {
            t: crossing.t,
            point: (1.0 - u - v) * p0 + u * p1 + v * p2,
            geometric_normal,
            shading_normal,
            uv: crossing.uv,
            primitive: 0,
            material: 0,
        }
    }

    /// The box of the three corners.
    #[must_use]
    pub fn bounds(&self) -> Bounds3 {
        Bounds3::from_points(self.vertices)
    }
}

/// The 2-D edge function `a.x·b.y − a.y·b.x`, recomputed in f64 when it is exactly 0 in f32.
fn edge_function(a: Vec2, b: Vec2) -> f32 {
    let e = a.x * b.y - a.y * b.x;
    if e == 0.0 {
        (f64::from(a.x) * f64::from(b.y) - f64::from(a.y) * f64::from(b.x)) as f32
    } else {
        e
    }
}

/// Woop, Benthin & Wald's test of the triangle `[p0, p1, p2]` against `ray`, no back-face
/// culling.
pub(crate) fn intersect_watertight(vertices: [Vec3; 3], ray: &Ray) -> Option<Intersection> {
    let d = ray.direction;
    // Permute so the largest |d| component is z, and keep the winding by swapping x, y when it
    // is negative.
    let kz = d.abs().max_position();
    let (mut kx, mut ky) = ((kz + 1) % 3, (kz + 2) % 3);
    if d[kz] < 0.0 {
        std::mem::swap(&mut kx, &mut ky);
    }
    if d[kz] == 0.0 || !d.is_finite() {
        return None;
    }
    let shear = Vec3::new(d[kx] / d[kz], d[ky] / d[kz], 1.0 / d[kz]);
    let [a, b, c] = vertices.map(|p| p - ray.origin);
    let sheared = |p: Vec3| Vec2::new(p[kx] - shear.x * p[kz], p[ky] - shear.y * p[kz]);
    let (a2, b2, c2) = (sheared(a), sheared(b), sheared(c));
    let u = edge_function(c2, b2);
    let v = edge_function(a2, c2);
    let w = edge_function(b2, a2);
    if (u < 0.0 || v < 0.0 || w < 0.0) && (u > 0.0 || v > 0.0 || w > 0.0) {
        return None;
    }
    let det = u + v + w;
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    let t_scaled = shear.z * (u * a[kz] + v * b[kz] + w * c[kz]);
    // t = t_scaled / det must lie in (0, t_max): compare without dividing, on det's sign.
    let (t_signed, det_abs) = if det < 0.0 {
        (-t_scaled, -det)
    } else {
        (t_scaled, det)
    };
    let in_range = t_signed > 0.0 && t_signed < ray.t_max * det_abs;
    if !in_range {
        return None; // also for NaN
    }
    let inv_det = 1.0 / det;
    let t = t_scaled * inv_det;
    (t > 0.0 && t < ray.t_max && t.is_finite()).then(|| Intersection {
        t,
        uv: Vec2::new(v * inv_det, w * inv_det),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> Triangle {
        Triangle::new(Vec3::ZERO, Vec3::X, Vec3::Y).expect("a valid triangle")
    }

    #[test]
    fn barycentrics_reproduce_the_hit_point_from_both_sides() {
        for (z, dz) in [(1.0, -1.0), (-1.0, 1.0)] {
            let ray = Ray::new(Vec3::new(0.25, 0.5, z), Vec3::new(0.0, 0.0, dz));
            let crossing = tri().intersect(&ray).expect("a hit");
            assert_eq!(crossing.uv, Vec2::new(0.25, 0.5));
            assert_eq!(crossing.t, 1.0);
            let hit = tri().hit(&ray, crossing);
            assert_eq!(hit.point, Vec3::new(0.25, 0.5, 0.0));
            assert_eq!(hit.geometric_normal, Vec3::Z);
            assert_eq!(hit.faces(&ray), z > 0.0);
        }
    }

    #[test]
    fn rays_outside_behind_or_in_the_plane_miss() {
        let t = tri();
        assert!(
            t.intersect(&Ray::new(Vec3::new(0.8, 0.8, 1.0), -Vec3::Z))
                .is_none()
        );
        assert!(
            t.intersect(&Ray::new(Vec3::new(0.2, 0.2, 1.0), Vec3::Z))
                .is_none()
        );
        assert!(
            t.intersect(&Ray::new(Vec3::new(-1.0, 0.2, 0.0), Vec3::X))
                .is_none()
        );
        let short = Ray::new(Vec3::new(0.2, 0.2, 1.0), -Vec3::Z).with_t_max(1.0);
        assert!(t.intersect(&short).is_none());
        assert!(
            t.intersect(&Ray::new(Vec3::new(0.2, 0.2, 1.0), Vec3::ZERO))
                .is_none()
        );
    }

    #[test]
    fn shading_normals_are_interpolated_into_the_geometric_hemisphere() {
        let t = tri()
            .with_normals([-Vec3::Z, -Vec3::Z, -Vec3::X - Vec3::Z])
            .expect("valid normals");
        let ray = Ray::new(Vec3::new(0.0, 0.5, 1.0), -Vec3::Z);
        let hit = t.hit(&ray, t.intersect(&ray).expect("a hit"));
        assert!(hit.shading_normal.dot(hit.geometric_normal) > 0.0);
        assert!((hit.shading_normal.length() - 1.0).abs() < 1e-6);
    }

    #[test]
    fn zero_area_and_non_finite_triangles_are_refused() {
        assert!(Triangle::new(Vec3::ZERO, Vec3::X, 2.0 * Vec3::X).is_err());
        assert!(Triangle::new(Vec3::ZERO, Vec3::ZERO, Vec3::Y).is_err());
        assert!(Triangle::new(Vec3::NAN, Vec3::X, Vec3::Y).is_err());
        assert!(tri().with_normals([Vec3::ZERO, Vec3::Z, Vec3::Z]).is_err());
    }
}
