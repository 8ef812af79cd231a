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

use glam::{Vec2, Vec3, Vec3Swizzles};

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

    /// The same triangle moved by `offset` (its normals unchanged); the corners are moved one
    /// by one, so the watertight test of the moved triangle is as exact as of the original.
    #[must_use]
    #[inline]
    pub fn translated(&self, offset: Vec3) -> Self {
        Self {
            vertices: self.vertices.map(|p| p + offset),
            ..*self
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
    in_ray_frame(vertices, ray, |[a, b, c], scale_z| {
        triangle_in_frame([a, b, c], scale_z, ray.t_max)
    })
}

/// The same test of the two triangles `(p0, p1, p2)` and `(p3, p2, p1)` of a parallelogram
/// `[p0, p1, p2, p3]`: the first crossing found, with its triangle's barycentrics and whether it
/// is the second. The ray's frame is set up once for both, and each corner moved into it once.
pub(crate) fn intersect_watertight_pair(
    corners: [Vec3; 4],
    ray: &Ray,
) -> Option<(Intersection, bool)> {
    in_ray_frame(corners, ray, |[a, b, c, d], scale_z| {
        triangle_in_frame([a, b, c], scale_z, ray.t_max)
            .map(|first| (first, false))
            .or_else(|| {
                triangle_in_frame([d, c, b], scale_z, ray.t_max).map(|second| (second, true))
            })
    })
}

/// `test` of `vertices` moved into the ray's frame: the origin at 0, the axes permuted so that
/// the largest |d| component is z (keeping the winding by swapping x, y when it is negative), and
/// x, y sheared so that the ray runs along z. `test` also takes the scale `1/d_z` of z.
///
/// Each of the six permutations is a swizzle, so the test is compiled once per permutation with
/// fixed components rather than indexing vectors at run time.
#[inline(always)]
fn in_ray_frame<const N: usize, T>(
    vertices: [Vec3; N],
    ray: &Ray,
    test: impl Fn([Vec3; N], f32) -> Option<T>,
) -> Option<T> {
    let d = ray.direction;
    if !d.is_finite() {
        return None;
    }
    let kz = d.abs().max_position();
    match (kz, d[kz] < 0.0) {
        (0, false) => sheared(vertices, ray, Vec3::yzx, test),
        (0, true) => sheared(vertices, ray, Vec3::zyx, test),
        (1, false) => sheared(vertices, ray, Vec3::zxy, test),
        (1, true) => sheared(vertices, ray, Vec3::xzy, test),
        (_, false) => sheared(vertices, ray, Vec3::xyz, test),
        (_, true) => sheared(vertices, ray, Vec3::yxz, test),
    }
}

/// [`in_ray_frame`] with the axes permuted by `permute`, which puts the ray's largest direction
/// component last: `(p[kx], p[ky], p[kz])`. The vertices keep their unsheared z.
#[inline(always)]
fn sheared<const N: usize, T>(
    vertices: [Vec3; N],
    ray: &Ray,
    permute: impl Fn(Vec3) -> Vec3,
    test: impl Fn([Vec3; N], f32) -> Option<T>,
) -> Option<T> {
    let d = permute(ray.direction);
    if d.z == 0.0 {
        return None;
    }
    let shear = Vec3::new(d.x / d.z, d.y / d.z, 1.0 / d.z);
    let moved = vertices.map(|p| {
        let p = permute(p - ray.origin);
        Vec3::new(p.x - shear.x * p.z, p.y - shear.y * p.z, p.z)
    });
    test(moved, shear.z)
}

/// The triangle test proper, on vertices in the ray's frame: three edge functions, then the
/// distance `t = 1/d_z · (U·a_z + V·b_z + W·c_z) / (U + V + W)` checked against `(0, t_max)`.
#[inline(always)]
fn triangle_in_frame([a, b, c]: [Vec3; 3], scale_z: f32, t_max: f32) -> Option<Intersection> {
    let (a2, b2, c2) = (a.xy(), b.xy(), c.xy());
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
    let t_scaled = scale_z * (u * a.z + v * b.z + w * c.z);
    // t = t_scaled / det must lie in (0, t_max): compare without dividing, on det's sign.
    let (t_signed, det_abs) = if det < 0.0 {
        (-t_scaled, -det)
    } else {
        (t_scaled, det)
    };
    let in_range = t_signed > 0.0 && t_signed < t_max * det_abs;
    if !in_range {
        return None; // also for NaN
    }
    let inv_det = 1.0 / det;
    let t = t_scaled * inv_det;
    (t > 0.0 && t < t_max && t.is_finite()).then(|| Intersection {
        t,
        uv: Vec2::new(v * inv_det, w * inv_det),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::{UnitInterval, stream_rng};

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

    /// A triangle off the origin, in no axis plane, with a determinant far from ±1.
    fn general() -> Triangle {
        Triangle::new(
            Vec3::new(1.0, -0.5, 2.0),
            Vec3::new(2.5, 0.3, 1.6),
            Vec3::new(0.8, 1.7, 2.4),
        )
        .expect("a valid triangle")
    }

    /// The point of barycentrics `(u, v)` of `p1`, `p2`.
    fn point_of(t: &Triangle, u: f32, v: f32) -> Vec3 {
        let [p0, p1, p2] = t.vertices();
        p0 + u * (p1 - p0) + v * (p2 - p0)
    }

    /// Offsets from a target whose largest component is along each axis, with either sign, so
    /// that every permutation of the axes is taken; none is within 60° of the triangle's plane,
    /// where the barycentrics would lose precision to the grazing angle.
    const FROM: [Vec3; 6] = [
        Vec3::new(4.0, 0.2, 2.5),
        Vec3::new(-3.0, 0.5, -2.0),
        Vec3::new(0.2, 3.0, 2.0),
        Vec3::new(-0.3, -3.0, -2.2),
        Vec3::new(0.4, 0.3, 3.0),
        Vec3::new(-0.3, 0.6, -2.5),
    ];

    /// About a hundred ulps of coordinates below 8: what the shear, the edge functions and the
    /// division by their sum may accumulate.
    const TOLERANCE: f32 = 100.0 * f32::EPSILON * 8.0;

    #[test]
    fn the_vertices_are_the_corners_as_built() {
        let [p0, p1, p2] = general().vertices();
        assert_eq!(p0, Vec3::new(1.0, -0.5, 2.0));
        assert_eq!(p1, Vec3::new(2.5, 0.3, 1.6));
        assert_eq!(p2, Vec3::new(0.8, 1.7, 2.4));
    }

    #[test]
    fn rays_along_every_axis_find_the_barycentrics_and_the_distance() {
        let t = general();
        let [p0, p1, p2] = t.vertices();
        let normal = (p1 - p0).cross(p2 - p0).normalize();
        for (u, v) in [(0.3, 0.45), (0.1, 0.1), (0.7, 0.2)] {
            let target = point_of(&t, u, v);
            for from in FROM {
                // The direction reaches the target at t = 1; its length is not 1.
                let ray = Ray::new(target + from, -from);
                let crossing = t.intersect(&ray).expect("a hit");
                assert!(
                    (crossing.t - 1.0).abs() < TOLERANCE,
                    "{from}: t = {}",
                    crossing.t
                );
                let error = (crossing.uv - Vec2::new(u, v)).abs().max_element();
                assert!(error < TOLERANCE, "{from}: uv = {}", crossing.uv);
                let hit = t.hit(&ray, crossing);
                assert!(
                    (hit.point - target).length() < TOLERANCE,
                    "{from}: {} against {target}, uv {}",
                    hit.point,
                    crossing.uv
                );
                assert!((hit.geometric_normal - normal).length() < 1e-6);
            }
        }
    }

    #[test]
    fn rays_beside_every_edge_and_beyond_every_corner_miss_from_both_sides() {
        // Barycentrics with one negative weight lie beside an edge, with two beyond a corner.
        let t = general();
        let [p0, p1, p2] = t.vertices();
        let weights = [
            (-0.2, 0.5, 0.7),
            (0.6, -0.3, 0.7),
            (0.5, 0.8, -0.3),
            (1.5, -0.25, -0.25),
            (-0.25, 1.5, -0.25),
            (-0.25, -0.25, 1.5),
        ];
        for (w0, w1, w2) in weights {
            let target = w0 * p0 + w1 * p1 + w2 * p2;
            for from in FROM {
                let ray = Ray::new(target + from, -from);
                assert!(
                    t.intersect(&ray).is_none(),
                    "({w0}, {w1}, {w2}) from {from}"
                );
            }
        }
    }

    #[test]
    fn a_ray_through_a_shared_vertex_is_never_lost() {
        // Four triangles around the origin, with the shared vertex first, second or third: in
        // each position it zeroes two other edge functions exactly. From either side, a ray
        // through it meets the fan.
        let rim = [Vec3::X, Vec3::Y, -Vec3::X, -Vec3::Y];
        for position in 0..3 {
            let fan: Vec<Triangle> = (0..4)
                .map(|i| {
                    let mut corners = [rim[i], rim[(i + 1) % 4]].to_vec();
                    corners.insert(position, Vec3::ZERO);
                    Triangle::new(corners[0], corners[1], corners[2]).expect("a valid triangle")
                })
                .collect();
            for side in [1.0, -1.0] {
                let ray = Ray::new(Vec3::new(0.0, 0.0, side), Vec3::new(0.0, 0.0, -side));
                let hits = fan.iter().filter(|t| t.intersect(&ray).is_some()).count();
                assert!(hits > 0, "vertex at position {position}, from side {side}");
            }
        }
    }

    #[test]
    fn a_ray_past_a_shared_edge_by_less_than_f32_resolves_hits_only_its_side() {
        // Along +z from the origin the sheared coordinates are the corners' (x, y). The line
        // through a and b passes the origin at about 2⁻⁴⁷: a.x·b.y − a.y·b.x is exactly 2⁻⁴⁶,
        // but both products round to 1 + 2⁻²² in f32. In f64 the origin is on c's side of the
        // edge, so of the two triangles sharing it exactly one is hit.
        let e = 2f32.powi(-23);
        let a = Vec3::new(-(1.0 + e), -(1.0 + 2.0 * e), 1.0);
        let b = Vec3::new(1.0, 1.0 + e, 1.0);
        let c = Vec3::new(1.0, -1.0, 1.0);
        let d = Vec3::new(-1.0, 1.0, 1.0);
        let near = Triangle::new(a, b, c).expect("a valid triangle");
        let far = Triangle::new(b, a, d).expect("a valid triangle");
        let ray = Ray::new(Vec3::ZERO, Vec3::Z);
        assert_eq!(near.intersect(&ray).map(|c| c.t), Some(1.0));
        assert_eq!(far.intersect(&ray), None);
    }

    #[test]
    fn a_bounded_ray_hits_a_large_triangle_before_its_end() {
        // A large triangle has a large determinant U + V + W (64 here): the range test must
        // scale t_max by it.
        let t = Triangle::new(Vec3::ZERO, 8.0 * Vec3::X, 8.0 * Vec3::Y).expect("a triangle");
        let ray = Ray::new(Vec3::new(1.0, 1.0, 3.0), -Vec3::Z).with_t_max(3.5);
        assert_eq!(t.intersect(&ray).map(|c| c.t), Some(3.0));
    }

    #[test]
    fn a_ray_bounded_at_its_own_hit_distance_reports_nothing() {
        // 0 < t < t_max holds after rounding too: with t_max set to the t the unbounded ray
        // found, no hit may come back, whichever way the division by U + V + W rounded.
        let t = general();
        let mut rng = stream_rng(0x7e57, &[0]);
        let mut unit = || rng.unit_f32();
        let mut rays = 0;
        for _ in 0..2_000 {
            let (u, v) = (0.9 * unit(), 0.9 * unit());
            let (u, v) = if u + v < 1.0 {
                (u, v)
            } else {
                (1.0 - u, 1.0 - v)
            };
            let from = 3.0 * (Vec3::new(unit(), unit(), unit()) - 0.5);
            let ray = Ray::new(point_of(&t, u, v) + from, -from);
            let Some(crossing) = t.intersect(&ray) else {
                continue;
            };
            rays += 1;
            let bounded = ray.with_t_max(crossing.t);
            assert_eq!(t.intersect(&bounded), None, "{bounded:?}");
            // Four ulps past t: more than the two roundings of t and the one of t_max·(U + V + W).
            let just_past = ray.with_t_max(crossing.t.next_up().next_up().next_up().next_up());
            assert_eq!(t.intersect(&just_past).map(|c| c.t), Some(crossing.t));
        }
        assert!(rays > 1_500, "{rays} rays hit");
    }

    #[test]
    fn shading_normals_interpolate_the_unit_vertex_normals() {
        let normals = [
            Vec3::new(0.2, -0.1, 1.0),
            Vec3::new(-0.5, 0.3, 2.0),
            Vec3::new(0.1, 0.6, 0.5),
        ];
        let t = tri().with_normals(normals).expect("valid normals");
        let [n0, n1, n2] = normals.map(Vec3::normalize);
        for (u, v) in [(0.2, 0.3), (0.6, 0.1), (0.05, 0.8)] {
            let ray = Ray::new(Vec3::new(u, v, 1.0), -Vec3::Z);
            let hit = t.hit(&ray, t.intersect(&ray).expect("a hit"));
            let expected = ((1.0 - u - v) * n0 + u * n1 + v * n2).normalize();
            assert!(
                (hit.shading_normal - expected).length() < 1e-6,
                "({u}, {v})"
            );
            // Normals that point below the surface are flipped, not dropped.
            let below = tri()
                .with_normals(normals.map(|n| -n))
                .expect("valid normals");
            let flipped = below.hit(&ray, below.intersect(&ray).expect("a hit"));
            assert!(
                (flipped.shading_normal - expected).length() < 1e-6,
                "({u}, {v})"
            );
        }
    }

    #[test]
    fn a_crossing_too_near_to_represent_is_not_reported_at_t_zero() {
        // 1e-38 above a large triangle along a direction of length 1e8, t = 1e-46 is below half
        // the smallest f32 and rounds to 0, though t·(U + V + W) does not; t = 0 is no hit.
        let t = Triangle::new(Vec3::ZERO, 8.0 * Vec3::X, 8.0 * Vec3::Y).expect("a triangle");
        let ray = Ray::new(Vec3::new(1.0, 1.0, 1e-38), Vec3::new(0.0, 0.0, -1e8));
        assert_eq!(t.intersect(&ray), None);
    }
}
