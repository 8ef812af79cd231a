//! The bounding volume hierarchy over a scene's bounded primitives, built and traversed by obvhs.
//!
//! Built with obvhs's PLOC builder (Meister & Bittner, "Parallel Locally-Ordered Clustering for
//! Bounding Volume Hierarchy Construction", IEEE TVCG 2018) and its reinsertion optimiser, then
//! either kept as a binary BVH or compressed into an 8-wide CWBVH (Ylitie, Karras & Laine,
//! "Efficient Incoherent Ray Traversal on GPUs Through Compressed Wide BVHs", HPG 2017).
//! obvhs only sees boxes: the primitives are intersected by our own code in the traversal's
//! callback (obvhs's triangle test is not watertight).
//!
//! Neither traversal allocates per ray: the CWBVH keeps its stack in a fixed array of 32 entries,
//! the BVH2 in a fixed array of 96 or 192 entries chosen from the tree's depth (obvhs's
//! `fast_stack!`; only a tree deeper than 192 would fall back to a heap stack).

use obvhs::bvh2::leaf_collapser::collapse;
use obvhs::bvh2::reinsertion::ReinsertionOptimizer;
use obvhs::cwbvh::bvh2_to_cwbvh::bvh2_to_cwbvh;
use obvhs::ploc::PlocBuilder;
use obvhs::{BvhBuildParams, aabb::Aabb, bvh2::Bvh2, cwbvh::CwBvh, ray::RayHit};

use crate::geometry::{Bounds3, Intersection, Ray};
use crate::shapes::BoundedShape;

/// Which of obvhs's trees a scene is traversed with.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BvhLayout {
    /// The 8-wide compressed BVH, its nodes' children tested four at a time with SIMD: the
    /// default, as it is the faster on `benches/bvh.rs` (100k triangles, one thread: 2 to 3
    /// times the BVH2's rays per second, closest hit and occlusion alike, for about 1.5 times
    /// its build time).
    #[default]
    Cwbvh,
    /// The binary BVH.
    Bvh2,
}

/// A built tree over a slice of shapes, or nothing for an empty one.
///
/// The tree holds indices into the slice it was built over; its queries take that slice again
/// (any [`BoundedShape`]: static primitives, or a chapter's moving ones).
#[derive(Clone)]
pub enum Bvh {
    /// No bounded primitives.
    Empty,
    /// An 8-wide compressed BVH.
    Cwbvh(CwBvh),
    /// A binary BVH.
    Bvh2(Box<Bvh2>),
}

impl std::fmt::Debug for Bvh {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Empty => write!(f, "Empty"),
            Self::Cwbvh(bvh) => write!(f, "Cwbvh {{ {} nodes }}", bvh.nodes.len()),
            Self::Bvh2(bvh) => write!(f, "Bvh2 {{ {} nodes }}", bvh.nodes.len()),
        }
    }
}

/// The parameters every tree of the workspace is built with: obvhs's PLOC at its medium setting.
#[must_use]
pub fn build_params() -> BvhBuildParams {
    BvhBuildParams::medium_build()
}

/// obvhs's box for a primitive's bounds, padded by a few float spacings so that the box test
/// stays conservative.
#[must_use]
pub fn obvhs_aabb(bounds: Bounds3) -> Aabb {
    let padded = bounds.padded();
    Aabb::new(padded.min.into(), padded.max.into())
}

/// Below this magnitude a direction component gets the reciprocal `±1/TINY` instead of `1/d`.
const TINY: f32 = 1e-30;

/// obvhs's ray for ours: same origin, direction and range.
///
/// Two repairs of what obvhs would make of it. Adding `+0.0` turns a direction component of
/// `−0.0` (as in `-Vec3::Z`) into `+0.0`: the CWBVH node test takes the octant from `d < 0` but
/// the slab from `1/d`, which disagree for `−0.0` and would lose every hit of such a ray. And
/// obvhs clamps `1/d` to `±1/f32::EPSILON` (about 8e6) for `|d| ≤ f32::EPSILON`, which makes a
/// slab end too early for an axis-parallel ray whose origin lies within a micron of a box's face:
/// the ray would leave the box at `t ≈ 8e6 · 1e-6` and miss what it hits further on. We clamp at
/// `1/TINY = 1e30` instead, still finite (so no `0 · ∞ = NaN`) yet effectively unbounded.
#[must_use]
pub fn obvhs_ray(ray: &Ray) -> obvhs::ray::Ray {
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

impl Bvh {
    /// The tree of `layout` over the (padded) boxes of `primitives`.
    #[must_use]
    pub fn build<S: BoundedShape>(primitives: &[S], layout: BvhLayout) -> Self {
        if primitives.is_empty() {
            return Self::Empty;
        }
        let boxes: Vec<Aabb> = primitives.iter().map(|p| obvhs_aabb(p.bounds())).collect();
        let params = build_params();
        // The steps of obvhs's `build_cwbvh` and `build_bvh2`, which it offers as examples to
        // adapt: they also time themselves with `Instant`, which panics in a web page (the
        // book's interactive figures). The trees are the same.
        let mut bvh2 = PlocBuilder::with_capacity(boxes.len()).build(
            params.ploc_search_distance,
            &boxes,
            (0..boxes.len() as u32).collect(),
            params.sort_precision,
            params.search_depth_threshold,
        );
        let mut reinsertion = ReinsertionOptimizer::default();
        reinsertion.run(&mut bvh2, params.reinsertion_batch_ratio, None);
        match layout {
            BvhLayout::Cwbvh => Self::Cwbvh(bvh2_to_cwbvh(
                &bvh2,
                params.max_prims_per_leaf.clamp(1, 3),
                true,
                false,
            )),
            BvhLayout::Bvh2 => {
                collapse(
                    &mut bvh2,
                    params.max_prims_per_leaf.clamp(1, 255),
                    params.collapse_traversal_cost,
                );
                let ratio = params.reinsertion_batch_ratio
                    * params.post_collapse_reinsertion_batch_ratio_multiplier;
                reinsertion.run(&mut bvh2, ratio, None);
                Self::Bvh2(Box::new(bvh2))
            }
        }
    }

    /// The closest crossing of `ray` with one of `primitives` (the slice the tree was built
    /// over), with its primitive's index.
    #[must_use]
    pub fn closest<S: BoundedShape>(
        &self,
        primitives: &[S],
        ray: &Ray,
    ) -> Option<(usize, Intersection)> {
        let mut closest = None;
        let mut test = |indices: &[u32], traversed: &obvhs::ray::Ray, slot: usize| {
            let index = indices[slot] as usize;
            let bounded = ray.with_t_max(traversed.tmax);
            match primitives[index].intersect(&bounded) {
                Some(crossing) => {
                    closest = Some((index, crossing));
                    crossing.t
                }
                None => f32::INFINITY,
            }
        };
        let mut record = RayHit::none();
        match self {
            Self::Empty => {}
            Self::Cwbvh(bvh) => {
                bvh.ray_traverse(obvhs_ray(ray), &mut record, |r, slot| {
                    test(&bvh.primitive_indices, r, slot)
                });
            }
            Self::Bvh2(bvh) => {
                bvh.ray_traverse(obvhs_ray(ray), &mut record, |r, slot| {
                    test(&bvh.primitive_indices, r, slot)
                });
            }
        }
        closest
    }

    /// Whether `ray` crosses any of `primitives` (the slice the tree was built over) in
    /// `(0, t_max)`; stops at the first found.
    #[must_use]
    pub fn occluded<S: BoundedShape>(&self, primitives: &[S], ray: &Ray) -> bool {
        let test = |indices: &[u32], slot: usize| {
            primitives[indices[slot] as usize]
                .intersect(ray)
                .map_or(f32::INFINITY, |crossing| crossing.t)
        };
        match self {
            Self::Empty => false,
            Self::Cwbvh(bvh) => {
                !bvh.ray_traverse_miss(obvhs_ray(ray), |_, slot| test(&bvh.primitive_indices, slot))
            }
            Self::Bvh2(bvh) => {
                !bvh.ray_traverse_miss(obvhs_ray(ray), |_, slot| test(&bvh.primitive_indices, slot))
            }
        }
    }
}
