//! obvhs's traversal alone: the same triangles in a CWBVH built as the renderer's geometry builds
//! its own (the padded boxes, PLOC with obvhs's `medium_build` parameters), traversed with the
//! same watertight triangle test in the callback, and nothing else — no camera, no pattern, no
//! film, no hit record. The renderer's primary-ray throughput measured against it is the cost of
//! everything the renderer adds to the traversal.

use std::time::Duration;

use drt_common::geometry::Ray;
use drt_common::shapes::Triangle;
use obvhs::BvhBuildParams;
use obvhs::aabb::Aabb;
use obvhs::cwbvh::CwBvh;
use obvhs::ray::RayHit;

/// Below this magnitude a direction component gets the reciprocal `±1/TINY`, as in the
/// renderer's BVH (obvhs's own clamp at `1/f32::EPSILON` ends slabs too early).
const TINY: f32 = 1e-30;

/// A CWBVH over triangles, traversed with nothing around it.
#[derive(Debug, Clone)]
pub struct RawTraversal {
    bvh: CwBvh,
    triangles: Vec<Triangle>,
}

impl RawTraversal {
    /// The CWBVH over `triangles`, indexed in their order.
    #[must_use]
    pub fn build(triangles: &[Triangle]) -> Self {
        let boxes: Vec<Aabb> = triangles
            .iter()
            .map(|t| {
                let padded = t.bounds().padded();
                Aabb::new(padded.min.into(), padded.max.into())
            })
            .collect();
        let mut build_time = Duration::ZERO;
        let params = BvhBuildParams::medium_build();
        let bvh = obvhs::cwbvh::builder::build_cwbvh(&boxes, params, &mut build_time);
        Self {
            bvh,
            triangles: triangles.to_vec(),
        }
    }

    /// The closest triangle `ray` hits with `0 < t < ray.t_max`: its index and `t`.
    #[must_use]
    #[inline]
    pub fn closest(&self, ray: &Ray) -> Option<(u32, f32)> {
        let mut record = RayHit::none();
        let hit = self
            .bvh
            .ray_traverse(to_obvhs(ray), &mut record, |r, slot| {
                let index = self.bvh.primitive_indices[slot] as usize;
                self.triangles[index]
                    .intersect(&ray.with_t_max(r.tmax))
                    .map_or(f32::INFINITY, |crossing| crossing.t)
            });
        hit.then(|| {
            (
                self.bvh.primitive_indices[record.primitive_id as usize],
                record.t,
            )
        })
    }
}

/// obvhs's ray for ours, with the renderer's two repairs: `+0.0` turns a `−0.0` direction
/// component into `+0.0` (the CWBVH takes the octant from `d < 0` but the slab from `1/d`), and
/// tiny components get the reciprocal `±1/TINY`.
fn to_obvhs(ray: &Ray) -> obvhs::ray::Ray {
    let direction = ray.direction + glam::Vec3::ZERO;
    let mut traversed = obvhs::ray::Ray::new(ray.origin.into(), direction.into(), 0.0, ray.t_max);
    let reciprocal = |d: f32| {
        if d.abs() < TINY {
            1.0f32.copysign(d) / TINY
        } else {
            1.0 / d
        }
    };
    traversed.inv_direction = direction.to_array().map(reciprocal).into();
    traversed
}
