//! The geometry of a scene that moves: chapter 03's static geometry as it is, and beside it a
//! second BVH over the moving shapes only.
//!
//! obvhs knows nothing of time; it sees boxes. The lecture's two indexing structures differ
//! only in which boxes it is given:
//! - **swept** ([`SweptGeometry`]): one tree over each moving shape's box swept over the
//!   shutter, built once; a query at the ray's time visits every shape whose sweep the ray
//!   crosses and intersects it where it is at that time. The boxes grow with the motion.
//! - **per frame** ([`FrameGeometry`]): for one instant (one image of the strobed method), a
//!   tree over the shapes frozen where they are then, tight as a static scene's, built again for
//!   every image.
//!
//! The static shapes keep their own tree in both, so they pay nothing for the motion of others,
//! and a scene with no moving shape never builds this at all.

use std::sync::Arc;

use drt_common::accel::{Bvh, BvhLayout, Geometry, RayQueries};
use drt_common::geometry::{Hit, Intersection, Ray};
use drt_common::shapes::{BoundedShape, Primitive};

use crate::moving::MovingPrimitive;

/// The static geometry and a BVH over further shapes `S`: moving ones, or moving ones frozen at
/// one instant.
#[derive(Debug, Clone)]
pub struct MovingGeometry<S> {
    fixed: Arc<Geometry>,
    shapes: Vec<S>,
    /// Per shape, its id (continuing the static geometry's) and its material.
    ids: Vec<(u32, u32)>,
    bvh: Bvh,
}

/// Moving shapes in one tree over their swept boxes, queried at each ray's time.
pub type SweptGeometry = MovingGeometry<MovingPrimitive>;

/// Moving shapes frozen at one instant, in one tree over their boxes then.
pub type FrameGeometry = MovingGeometry<Primitive>;

impl<S: BoundedShape> MovingGeometry<S> {
    /// `fixed` and, in a tree of `layout`, `shapes` with their materials; their ids follow the
    /// static shapes' in order.
    #[must_use]
    pub fn new(fixed: Arc<Geometry>, shapes: Vec<(S, u32)>, layout: BvhLayout) -> Self {
        let first = fixed.shape_count();
        let (shapes, materials): (Vec<S>, Vec<u32>) = shapes.into_iter().unzip();
        let ids = (first..).zip(materials).collect();
        Self {
            bvh: Bvh::build(&shapes, layout),
            fixed,
            shapes,
            ids,
        }
    }

    /// The static geometry.
    #[must_use]
    pub fn fixed(&self) -> &Arc<Geometry> {
        &self.fixed
    }

    /// The further shapes, in the order they were given.
    #[must_use]
    pub fn shapes(&self) -> &[S] {
        &self.shapes
    }

    /// The hit of shape `index` at `crossing`, with its id and material.
    fn hit(&self, index: usize, ray: &Ray, crossing: Intersection) -> Hit {
        let (primitive, material) = self.ids[index];
        Hit {
            primitive,
            material,
            ..self.shapes[index].hit(ray, crossing)
        }
    }

    /// The closest hit found by testing every further shape without their tree (the static
    /// geometry by its brute force too): the reference of the tests.
    #[must_use]
    pub fn intersect_brute_force(&self, ray: &Ray) -> Option<Hit> {
        let mut closest = self.fixed.intersect_brute_force(ray);
        if !ray.is_traceable() {
            return None;
        }
        let mut bounded = ray.with_t_max(closest.map_or(ray.t_max, |h| h.t));
        for (index, shape) in self.shapes.iter().enumerate() {
            if let Some(crossing) = shape.intersect(&bounded) {
                bounded.t_max = crossing.t;
                closest = Some(self.hit(index, ray, crossing));
            }
        }
        closest
    }
}

impl SweptGeometry {
    /// The moving shapes frozen at `time`, in a tree of `layout` of their own: one image's
    /// index for the strobed method.
    #[must_use]
    pub fn frame_at(&self, time: f32, layout: BvhLayout) -> FrameGeometry {
        let frozen = self.shapes.iter().zip(&self.ids);
        let frozen = frozen.map(|(shape, &(_, material))| (shape.at(time), material));
        FrameGeometry::new(Arc::clone(&self.fixed), frozen.collect(), layout)
    }
}

impl<S: BoundedShape> RayQueries for MovingGeometry<S> {
    fn intersect(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_traceable() {
            return None;
        }
        let fixed = self.fixed.intersect(ray);
        let bounded = ray.with_t_max(fixed.map_or(ray.t_max, |h| h.t));
        match self.bvh.closest(&self.shapes, &bounded) {
            Some((index, crossing)) => Some(self.hit(index, ray, crossing)),
            None => fixed,
        }
    }

    fn occluded(&self, ray: &Ray) -> bool {
        self.fixed.occluded(ray) || (ray.is_traceable() && self.bvh.occluded(&self.shapes, ray))
    }

    fn material_bound(&self) -> u32 {
        let moving = self.ids.iter().map(|&(_, material)| material + 1);
        moving.fold(self.fixed.material_bound(), u32::max)
    }
}
