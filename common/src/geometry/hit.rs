//! What a ray hits: the surface point, its normals and coordinates, and which primitive it is.

use glam::{Vec2, Vec3};

use super::Ray;

/// Where a ray crosses a shape, before anything else about the surface is computed.
///
/// The acceleration structure keeps only this for the candidates it meets; the full [`Hit`] is
/// built once, for the closest one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Intersection {
    /// The ray parameter of the crossing, `0 < t < ray.t_max`.
    pub t: f32,
    /// What the shape's `hit` needs of the crossing besides `t`: the barycentrics `(u, v)` for a
    /// triangle or parallelogram; zero for a sphere or disc, whose coordinates (an `atan2`) are
    /// computed by `hit` for the one crossing kept, not for every candidate.
    pub uv: Vec2,
}

/// A ray's hit on a surface.
///
/// # Orientation
/// `geometric_normal` is the unit normal *as the shape defines it* — outward for a sphere,
/// `(p1 − p0) × (p2 − p0)` normalised for a triangle or parallelogram, the given normal for a disc
/// or plane — and is **not** flipped toward the ray. [`Hit::faces`] says from which side the ray
/// came; [`Hit::oriented_towards`] flips both normals to a chosen side. `shading_normal` is the
/// interpolated vertex normal of a mesh triangle (else the geometric normal), flipped into the
/// geometric normal's hemisphere.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// The ray parameter of the hit.
    pub t: f32,
    /// The hit point, computed from the surface (barycentrics, re-projection), not as `o + t·d`.
    pub point: Vec3,
    /// The unit surface normal as the shape defines it.
    pub geometric_normal: Vec3,
    /// The unit normal for shading, in the geometric normal's hemisphere.
    pub shading_normal: Vec3,
    /// The surface coordinates: barycentrics `(u, v)` of `p1`, `p2` for a triangle, the lecture's
    /// `(u, v)` for a parallelogram, `(φ/2π, r/R)` for a disc, `(φ/2π, θ/π)` for a sphere, and
    /// distances along the plane's own orthonormal pair for a plane.
    pub uv: Vec2,
    /// The index of the primitive in its scene ([`crate::accel::Geometry`] numbers them).
    pub primitive: u32,
    /// The material index the scene gave the primitive.
    pub material: u32,
}

impl Hit {
    /// Whether the ray arrived on the side the geometric normal points to (`d · n < 0`): a
    /// front-face hit. A ray grazing the surface exactly (`d · n = 0`) counts as a back-face hit.
    #[must_use]
    pub fn faces(&self, ray: &Ray) -> bool {
        ray.direction.dot(self.geometric_normal) < 0.0
    }

    /// The same hit with both normals flipped, if needed, so that the geometric normal has a
    /// non-negative dot product with `direction` (pass `−ray.direction` for the side the ray came
    /// from).
    #[must_use]
    pub fn oriented_towards(self, direction: Vec3) -> Self {
        if direction.dot(self.geometric_normal) < 0.0 {
            Self {
                geometric_normal: -self.geometric_normal,
                shading_normal: -self.shading_normal,
                ..self
            }
        } else {
            self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hit_with_normal(n: Vec3) -> Hit {
        Hit {
            t: 1.0,
            point: Vec3::ZERO,
            geometric_normal: n,
            shading_normal: n,
            uv: Vec2::ZERO,
            primitive: 0,
            material: 0,
        }
    }

    #[test]
    fn a_ray_against_the_normal_sees_the_front_face() {
        let hit = hit_with_normal(Vec3::Z);
        assert!(hit.faces(&Ray::new(Vec3::Z, -Vec3::Z)));
        assert!(!hit.faces(&Ray::new(-Vec3::Z, Vec3::Z)));
    }

    #[test]
    fn orienting_flips_both_normals_only_when_needed() {
        let hit = hit_with_normal(Vec3::Z);
        let flipped = hit.oriented_towards(-Vec3::Z);
        assert_eq!(flipped.geometric_normal, -Vec3::Z);
        assert_eq!(flipped.shading_normal, -Vec3::Z);
        assert_eq!(hit.oriented_towards(Vec3::Z), hit);
    }

    #[test]
    fn a_grazing_ray_sees_the_back_face() {
        let hit = hit_with_normal(Vec3::Z);
        assert!(!hit.faces(&Ray::new(Vec3::Z, Vec3::X)));
    }

    #[test]
    fn a_direction_in_the_tangent_plane_needs_no_flip() {
        // The dot product is already 0, which is non-negative.
        let hit = hit_with_normal(Vec3::Z);
        assert_eq!(hit.oriented_towards(Vec3::X), hit);
    }
}
