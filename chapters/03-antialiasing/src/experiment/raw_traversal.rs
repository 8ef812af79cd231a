//! obvhs's traversal alone: the same triangles in a CWBVH built as the renderer's geometry builds
//! its own (the padded boxes, PLOC with obvhs's `medium_build` parameters), traversed with the
//! same watertight triangle test in the callback, and nothing else — no camera, no pattern, no
//! film, no hit record. The renderer's primary-ray throughput measured against it is the cost of
//! everything the renderer adds to the traversal.

use std::time::Duration;

use drt_common::accel::{build_params, obvhs_aabb, obvhs_ray};
use drt_common::geometry::Ray;
use drt_common::shapes::Triangle;
use obvhs::aabb::Aabb;
use obvhs::cwbvh::CwBvh;
use obvhs::ray::RayHit;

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
        let boxes: Vec<Aabb> = triangles.iter().map(|t| obvhs_aabb(t.bounds())).collect();
        let mut build_time = Duration::ZERO;
        let bvh = obvhs::cwbvh::builder::build_cwbvh(&boxes, build_params(), &mut build_time);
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
            .ray_traverse(obvhs_ray(ray), &mut record, |r, slot| {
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
