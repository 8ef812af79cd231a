//! The shapes a light can have, and a point drawn uniformly on each by area, with chapter 02's
//! samplers: the unit square mapped onto a parallelogram, barycentrics uniform in a triangle, the
//! concentric disc, the uniform sphere, and for a mesh a triangle chosen in proportion to its
//! area (its power, the radiance being the same everywhere) and a point in it.

use ch02_sampling::shapes::{
    sample_uniform_disk_concentric, sample_uniform_sphere, sample_uniform_triangle,
};
use drt_common::shapes::{Disc, Parallelogram, Sphere, Triangle};
use glam::{Vec2, Vec3};

/// A point of a light's surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfacePoint {
    /// Where.
    pub point: Vec3,
    /// The unit normal of the light's front face there.
    pub normal: Vec3,
}

/// Several triangles lit as one light.
#[derive(Debug, Clone, PartialEq)]
pub struct TriangleSet {
    triangles: Vec<Triangle>,
    /// The running sums of the triangles' areas, the last one the total.
    cumulative: Vec<f32>,
}

/// Why a set of triangles cannot be a light.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("a mesh light needs at least one triangle")]
pub struct NoTriangles;

impl TriangleSet {
    /// The light of `triangles` (each non-degenerate, as [`Triangle::new`] ensures).
    ///
    /// # Errors
    /// [`NoTriangles`] for an empty set.
    pub fn new(triangles: Vec<Triangle>) -> Result<Self, NoTriangles> {
        if triangles.is_empty() {
            return Err(NoTriangles);
        }
        let mut total = 0.0;
        let cumulative = triangles
            .iter()
            .map(|t| {
                total += triangle_area(t);
                total
            })
            .collect();
        Ok(Self {
            triangles,
            cumulative,
        })
    }

    /// The triangles.
    #[must_use]
    pub fn triangles(&self) -> &[Triangle] {
        &self.triangles
    }

    /// The total area.
    #[must_use]
    pub fn area(&self) -> f32 {
        *self.cumulative.last().expect("at least one triangle")
    }

    /// A point uniform by area: `u.x` picks the triangle whose share of the area covers it, and,
    /// rescaled to its share, is reused with `u.y` for the point inside.
    fn sample(&self, u: Vec2) -> SurfacePoint {
        let total = self.area();
        let target = u.x * total;
        let index = self
            .cumulative
            .partition_point(|&c| c <= target)
            .min(self.triangles.len() - 1);
        let start = if index == 0 {
            0.0
        } else {
            self.cumulative[index - 1]
        };
        let share = self.cumulative[index] - start;
        let reused = ((target - start) / share).clamp(0.0, drt_common::rng::ONE_MINUS_EPSILON);
        sample_triangle(&self.triangles[index], Vec2::new(reused, u.y))
    }
}

/// The shape of an area light.
#[derive(Debug, Clone, PartialEq)]
pub enum AreaShape {
    /// A parallelogram, its front the side of `(p1 − p0) × (p2 − p0)`.
    Parallelogram(Parallelogram),
    /// A triangle, its front the side of `(p1 − p0) × (p2 − p0)`.
    Triangle(Triangle),
    /// A disc, its front the side of its normal.
    Disc(Disc),
    /// A sphere, its front the outside.
    Sphere(Sphere),
    /// Triangles, each with its own front.
    Mesh(TriangleSet),
}

fn triangle_area(t: &Triangle) -> f32 {
    let [p0, p1, p2] = t.vertices();
    0.5 * (p1 - p0).cross(p2 - p0).length()
}

fn sample_triangle(t: &Triangle, u: Vec2) -> SurfacePoint {
    let [p0, p1, p2] = t.vertices();
    let b = sample_uniform_triangle(u);
    SurfacePoint {
        point: p0 + b.x * (p1 - p0) + b.y * (p2 - p0),
        normal: (p1 - p0).cross(p2 - p0).normalize(),
    }
}

impl AreaShape {
    /// The area.
    #[must_use]
    pub fn area(&self) -> f32 {
        match self {
            Self::Parallelogram(p) => {
                let [p0, p1, p2] = p.corners();
                (p1 - p0).cross(p2 - p0).length()
            }
            Self::Triangle(t) => triangle_area(t),
            Self::Disc(d) => std::f32::consts::PI * d.radius() * d.radius(),
            Self::Sphere(s) => 4.0 * std::f32::consts::PI * s.radius() * s.radius(),
            Self::Mesh(m) => m.area(),
        }
    }

    /// A point uniform by area for `u ∈ [0, 1)²`, and the front normal there.
    #[must_use]
    pub fn sample(&self, u: Vec2) -> SurfacePoint {
        match self {
            Self::Parallelogram(p) => {
                let [p0, p1, p2] = p.corners();
                SurfacePoint {
                    point: p.point_at(u),
                    normal: (p1 - p0).cross(p2 - p0).normalize(),
                }
            }
            Self::Triangle(t) => sample_triangle(t, u),
            Self::Disc(d) => {
                let (s, t) = d.normal().any_orthonormal_pair();
                let z = sample_uniform_disk_concentric(u) * d.radius();
                SurfacePoint {
                    point: d.centre() + z.x * s + z.y * t,
                    normal: d.normal(),
                }
            }
            Self::Sphere(s) => {
                let n = sample_uniform_sphere(u);
                SurfacePoint {
                    point: s.centre() + s.radius() * n,
                    normal: n,
                }
            }
            Self::Mesh(m) => m.sample(u),
        }
    }
}
