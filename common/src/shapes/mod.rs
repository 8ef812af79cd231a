//! The shapes a scene is made of, and [`Primitive`], the enum over those with a bounding box.
//!
//! Every shape intersects in two steps: `intersect(&ray) -> Option<Intersection>` finds the
//! nearest crossing with `0 < t < ray.t_max` (never NaN or infinite, from either side), and
//! `hit(&ray, crossing) -> Hit` builds the full record for the one crossing a query keeps.
//! Constructors refuse degenerate or non-finite input with a [`ShapeError`].
//!
//! [`BoundedShape`] is what a BVH needs of a shape: [`Primitive`] implements it for the static
//! shapes, and a chapter whose shapes do more (move, say) implements it for its own.

mod disc;
mod error;
mod mesh;
mod obj;
mod parallelogram;
mod plane;
mod sphere;
mod triangle;

pub use disc::Disc;
pub use error::ShapeError;
pub use mesh::TriangleMesh;
pub use obj::ObjError;
pub use parallelogram::Parallelogram;
pub use plane::Plane;
pub use sphere::Sphere;
pub use triangle::Triangle;

use crate::geometry::{Bounds3, Hit, Intersection, Ray};

/// What a [`crate::accel::Bvh`] needs of the shapes it holds: a box, and the two steps of an
/// intersection.
pub trait BoundedShape: Sync {
    /// A box that holds the shape, for every ray it can be hit by.
    fn bounds(&self) -> Bounds3;

    /// The nearest crossing with `0 < t < ray.t_max`; run for every candidate the traversal
    /// meets, so it computes no more than the hit record needs.
    fn intersect(&self, ray: &Ray) -> Option<Intersection>;

    /// The full hit record of `crossing` (its `primitive` and `material` are 0; the scene sets
    /// them); run once, for the closest crossing.
    fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit;
}

impl BoundedShape for Primitive {
    #[inline]
    fn bounds(&self) -> Bounds3 {
        Primitive::bounds(self)
    }

    #[inline]
    fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        Primitive::intersect(self, ray)
    }

    fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        Primitive::hit(self, ray, crossing)
    }
}

/// A shape with a bounding box, as the BVH stores it: an enum, so the traversal dispatches
/// with a `match` rather than through a vtable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Primitive {
    /// A sphere.
    Sphere(Sphere),
    /// A triangle, possibly with vertex normals.
    Triangle(Triangle),
    /// A parallelogram.
    Parallelogram(Parallelogram),
    /// A disc.
    Disc(Disc),
}

impl Primitive {
    /// The nearest crossing with `0 < t < ray.t_max`.
    #[must_use]
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<Intersection> {
        match self {
            Self::Sphere(s) => s.intersect(ray),
            Self::Triangle(s) => s.intersect(ray),
            Self::Parallelogram(s) => s.intersect(ray),
            Self::Disc(s) => s.intersect(ray),
        }
    }

    /// The full hit record of `crossing` (its `primitive` and `material` are 0; the scene sets
    /// them).
    #[must_use]
    pub fn hit(&self, ray: &Ray, crossing: Intersection) -> Hit {
        match self {
            Self::Sphere(s) => s.hit(ray, crossing),
            Self::Triangle(s) => s.hit(ray, crossing),
            Self::Parallelogram(s) => s.hit(ray, crossing),
            Self::Disc(s) => s.hit(ray, crossing),
        }
    }

    /// The nearest full hit with `0 < t < ray.t_max`.
    #[must_use]
    pub fn intersect_hit(&self, ray: &Ray) -> Option<Hit> {
        self.intersect(ray).map(|crossing| self.hit(ray, crossing))
    }

    /// The same shape moved by `offset`.
    #[must_use]
    #[inline]
    pub fn translated(&self, offset: glam::Vec3) -> Self {
        match self {
            Self::Sphere(s) => Self::Sphere(s.translated(offset)),
            Self::Triangle(s) => Self::Triangle(s.translated(offset)),
            Self::Parallelogram(s) => Self::Parallelogram(s.translated(offset)),
            Self::Disc(s) => Self::Disc(s.translated(offset)),
        }
    }

    /// The bounding box.
    #[must_use]
    pub fn bounds(&self) -> Bounds3 {
        match self {
            Self::Sphere(s) => s.bounds(),
            Self::Triangle(s) => s.bounds(),
            Self::Parallelogram(s) => s.bounds(),
            Self::Disc(s) => s.bounds(),
        }
    }
}

impl From<Sphere> for Primitive {
    fn from(shape: Sphere) -> Self {
        Self::Sphere(shape)
    }
}

impl From<Triangle> for Primitive {
    fn from(shape: Triangle) -> Self {
        Self::Triangle(shape)
    }
}

impl From<Parallelogram> for Primitive {
    fn from(shape: Parallelogram) -> Self {
        Self::Parallelogram(shape)
    }
}

impl From<Disc> for Primitive {
    fn from(shape: Disc) -> Self {
        Self::Disc(shape)
    }
}

#[cfg(test)]
mod tests {
    use glam::Vec3;

    use super::*;

    #[test]
    fn a_translated_shape_is_hit_by_the_translated_ray_at_the_same_distance() {
        let offset = Vec3::new(0.5, -0.25, 2.0); // exact in f32, so the moved points are too
        let shapes: [Primitive; 4] = [
            Sphere::new(Vec3::new(0.0, 0.0, -3.0), 1.0)
                .expect("sphere")
                .into(),
            Triangle::new(
                Vec3::new(-1.0, -1.0, -3.0),
                Vec3::new(1.0, -1.0, -3.0),
                Vec3::Y,
            )
            .expect("triangle")
            .into(),
            Parallelogram::new(
                Vec3::new(-1.0, -1.0, -3.0),
                Vec3::new(1.0, -1.0, -3.0),
                Vec3::Y,
            )
            .expect("parallelogram")
            .into(),
            Disc::new(Vec3::new(0.0, 0.0, -3.0), Vec3::Z, 1.0)
                .expect("disc")
                .into(),
        ];
        let ray = Ray::new(Vec3::new(0.125, 0.0625, 1.0), -Vec3::Z);
        let moved_ray = Ray::new(ray.origin + offset, ray.direction);
        for shape in shapes {
            let moved = shape.translated(offset);
            let hit = shape.intersect_hit(&ray).expect("a hit");
            let moved_hit = moved
                .intersect_hit(&moved_ray)
                .expect("a hit of the moved shape");
            assert_eq!(moved_hit.t, hit.t, "{shape:?}");
            assert_eq!(moved_hit.point, hit.point + offset, "{shape:?}");
            assert_eq!(
                moved_hit.geometric_normal, hit.geometric_normal,
                "{shape:?}"
            );
            assert_eq!(moved.bounds().min, shape.bounds().min + offset, "{shape:?}");
        }
    }
}
