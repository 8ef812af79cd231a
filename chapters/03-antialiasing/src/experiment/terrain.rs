//! The throughput scene: a height field of many small triangles seen by the chapter's pinhole
//! camera, and an integrator that does nothing but find each ray's closest hit.
//!
//! A terrain fills the lower part of the image and leaves the sky above it empty, so the primary
//! rays mix hits (with hills hiding valleys behind them) and misses, as in a real scene.

use drt_common::accel::{BvhLayout, Geometry, GeometryBuilder};
use drt_common::geometry::Ray;
use drt_common::render::Integrator;
use drt_common::sampler::SampleStream;
use drt_common::shapes::{ShapeError, Triangle};
use glam::{UVec2, Vec3};

use crate::pinhole::{CameraError, Pinhole};

// ANCHOR: terrain
/// The terrain's height above the point `(x, z)` of `[−1, 1]²`: two crossed waves and a finer
/// ripple, up to 0.2 high.
#[must_use]
pub fn terrain_height(x: f32, z: f32) -> f32 {
    0.15 * (3.0 * x).sin() * (4.0 * z).cos() + 0.05 * (11.0 * x + 7.0 * z).sin()
}

/// The height field over `[−1, 1]²` in `cells × cells` squares, each split into two triangles:
/// `2·cells²` triangles, row by row.
///
/// # Errors
/// [`ShapeError`] should a triangle be degenerate (none is, for `cells ≥ 1`).
pub fn terrain_triangles(cells: u32) -> Result<Vec<Triangle>, ShapeError> {
    let step = 2.0 / cells as f32;
    let point = |i: u32, j: u32| {
        let (x, z) = (-1.0 + i as f32 * step, -1.0 + j as f32 * step);
        Vec3::new(x, terrain_height(x, z), z)
    };
    let mut triangles = Vec::with_capacity(2 * cells as usize * cells as usize);
    for j in 0..cells {
        for i in 0..cells {
            let (a, b, c, d) = (
                point(i, j),
                point(i + 1, j),
                point(i + 1, j + 1),
                point(i, j + 1),
            );
            triangles.push(Triangle::new(a, c, b)?);
            triangles.push(Triangle::new(a, d, c)?);
        }
    }
    Ok(triangles)
}
// ANCHOR_END: terrain

/// The camera of the throughput scene: above the terrain's near edge, looking down at its
/// centre, so the far edge and the sky beyond it show in the upper part of the image.
///
/// # Errors
/// When the image is empty.
pub fn terrain_camera(resolution: UVec2) -> Result<Pinhole, CameraError> {
    let origin = Vec3::new(0.0, 0.8, 1.45);
    let focal = (Vec3::new(0.0, -0.1, -0.35) - origin).normalize();
    Pinhole::new(origin, focal, Vec3::Y, 50.0, resolution)
}

/// The geometry of `triangles` (ids in order) in a BVH of `layout`.
#[must_use]
pub fn terrain_geometry(triangles: &[Triangle], layout: BvhLayout) -> Geometry {
    let mut builder = GeometryBuilder::new();
    for &triangle in triangles {
        builder.push(triangle, 0);
    }
    builder.build_with(layout)
}

/// What [`ClosestHit`] returns for a ray.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shading {
    /// `(n + 1)/2` of the geometric normal `n` at the hit, black for a miss.
    Normal,
    /// The hit primitive's id plus 1 in every channel (exact in f32 below 2²⁴), 0 for a miss:
    /// an image of which triangle each pixel sees.
    PrimitiveId,
}

/// The integrator that traces the camera ray alone: one closest-hit query, no shadow rays, no
/// bounces, no random numbers.
#[derive(Debug, Clone)]
pub struct ClosestHit {
    /// The scene.
    pub geometry: Geometry,
    /// What a hit returns.
    pub shading: Shading,
}

impl Integrator for ClosestHit {
    fn radiance(&self, ray: &Ray, _samples: &mut SampleStream<'_>) -> Vec3 {
        self.geometry
            .intersect(ray)
            .map_or(Vec3::ZERO, |hit| match self.shading {
                Shading::Normal => 0.5 * (hit.geometric_normal + Vec3::ONE),
                Shading::PrimitiveId => Vec3::splat(hit.primitive as f32 + 1.0),
            })
    }
}
