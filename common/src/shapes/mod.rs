//! The shapes a scene is made of, and [`Primitive`], the enum over those with a bounding box.
//!
//! Every shape intersects in two steps: `intersect(&ray) -> Option<Intersection>` finds the
//! nearest crossing with `0 < t < ray.t_max` (never NaN or infinite, from either side), and
//! `hit(&ray, crossing) -> Hit` builds the full record for the one crossing a query keeps.
//! Constructors refuse degenerate or non-finite input with a [`ShapeError`].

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
