//! The scene's geometry and its queries: the closest hit and occlusion.
//!
//! [`Geometry`] keeps the bounded primitives in a BVH (see the `bvh` module: obvhs's PLOC build,
//! our own watertight primitive tests inside its traversal) and the unbounded planes beside it,
//! tested one by one. [`GeometryBuilder`] collects both. [`RayQueries`] is what an integrator
//! asks of a scene's geometry, so that a chapter can bring geometry of its own (shapes that move).

mod bvh;

use std::ops::Range;

pub use bvh::{Bvh, BvhLayout, build_params, obvhs_aabb, obvhs_ray};

use crate::geometry::{Hit, Intersection, Ray};
use crate::shapes::{Plane, Primitive, ShapeError, TriangleMesh};

/// The queries an integrator makes of a scene's geometry.
pub trait RayQueries: Sync {
    /// The closest hit with `0 < t < ray.t_max`, its `primitive` and `material` set; none for a
    /// ray that is not [`Ray::is_traceable`].
    fn intersect(&self, ray: &Ray) -> Option<Hit>;

    /// Whether anything lies on `ray` with `0 < t < ray.t_max` (a shadow ray's test).
    fn occluded(&self, ray: &Ray) -> bool;

    /// One past the largest material index any shape was given (0 for an empty scene).
    fn material_bound(&self) -> u32;
}

/// Collects a scene's shapes and their material indices, then builds its [`Geometry`].
///
/// Every shape gets the next id in the order of the `push` calls, primitives and planes alike;
/// [`Hit::primitive`] is that id.
///
/// The shapes must lie in the supported cube of [`crate::limits`], as the scene descriptions
/// check: obvhs's builder indexes out of bounds on boxes whose surface areas overflow f32 (a
/// sphere of radius 1e19).
#[derive(Debug, Clone, Default)]
pub struct GeometryBuilder {
    primitives: Vec<Primitive>,
    planes: Vec<Plane>,
    ids: Ids,
}

/// Per shape, its id and material, for primitives and planes apart.
#[derive(Debug, Clone, Default)]
struct Ids {
    next: u32,
    primitives: Vec<(u32, u32)>,
    planes: Vec<(u32, u32)>,
}

impl GeometryBuilder {
    /// An empty scene.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a bounded shape with `material`; returns its id.
    pub fn push(&mut self, primitive: impl Into<Primitive>, material: u32) -> u32 {
        self.primitives.push(primitive.into());
        let id = self.ids.next;
        self.ids.primitives.push((id, material));
        self.ids.next += 1;
        id
    }

    /// Adds an infinite plane with `material`; returns its id.
    pub fn push_plane(&mut self, plane: Plane, material: u32) -> u32 {
        self.planes.push(plane);
        let id = self.ids.next;
        self.ids.planes.push((id, material));
        self.ids.next += 1;
        id
    }

    /// Adds every triangle of `mesh` with `material`; returns their ids.
    ///
    /// # Errors
    /// [`ShapeError`] for a degenerate triangle or a bad index; nothing is added then.
    pub fn push_mesh(
        &mut self,
        mesh: &TriangleMesh,
        material: u32,
    ) -> Result<Range<u32>, ShapeError> {
        let triangles = mesh.shapes()?;
        let first = self.ids.next;
        for triangle in triangles {
            self.push(triangle, material);
        }
        Ok(first..self.ids.next)
    }

    /// How many bounded primitives have been added.
    #[must_use]
    pub fn primitives_len(&self) -> usize {
        self.primitives.len()
    }

    /// The bounded primitives added so far, each with its material, in the order of the `push`
    /// calls.
    pub fn primitives(&self) -> impl ExactSizeIterator<Item = (Primitive, u32)> + '_ {
        let materials = self.ids.primitives.iter().map(|&(_, material)| material);
        self.primitives.iter().copied().zip(materials)
    }

    /// How many planes have been added.
    #[must_use]
    pub fn planes_len(&self) -> usize {
        self.planes.len()
    }

    /// The geometry, traversed with the default layout.
    #[must_use]
    pub fn build(self) -> Geometry {
        self.build_with(BvhLayout::default())
    }

    /// The geometry, traversed with `layout`.
    #[must_use]
    pub fn build_with(self, layout: BvhLayout) -> Geometry {
        Geometry {
            bvh: Bvh::build(&self.primitives, layout),
            primitives: self.primitives,
            planes: self.planes,
            ids: self.ids,
        }
    }
}

/// Which shape a crossing belongs to: an index into the primitives or the planes.
#[derive(Clone, Copy)]
enum Shape {
    Primitive(usize),
    Plane(usize),
}

/// A scene's shapes, ready for ray queries.
#[derive(Debug, Clone)]
pub struct Geometry {
    primitives: Vec<Primitive>,
    planes: Vec<Plane>,
    ids: Ids,
    bvh: Bvh,
}

impl Geometry {
    /// The bounded primitives, in the order they were added.
    #[must_use]
    pub fn primitives(&self) -> &[Primitive] {
        &self.primitives
    }

    /// The planes, in the order they were added.
    #[must_use]
    pub fn planes(&self) -> &[Plane] {
        &self.planes
    }

    /// How many shapes it holds, primitives and planes: the id the next shape of a scene
    /// would get.
    #[must_use]
    pub fn shape_count(&self) -> u32 {
        self.ids.next
    }

    /// One past the largest material index any shape was given (0 for an empty scene): a
    /// material list must be at least this long to serve every hit.
    #[must_use]
    pub fn material_bound(&self) -> u32 {
        let ids = self.ids.primitives.iter().chain(&self.ids.planes);
        ids.map(|&(_, material)| material + 1).max().unwrap_or(0)
    }

    /// The closest hit with `0 < t < ray.t_max`, through the BVH.
    ///
    /// A ray that is not finite, has a zero direction or an empty range hits nothing.
    #[must_use]
    pub fn intersect(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_traceable() {
            return None;
        }
        let (mut closest, bounded) = self.closest_plane(ray);
        if let Some((index, crossing)) = self.bvh.closest(&self.primitives, &bounded) {
            closest = Some((Shape::Primitive(index), crossing));
        }
        closest.map(|(shape, crossing)| self.hit(shape, ray, crossing))
    }

    /// Whether anything lies on `ray` with `0 < t < ray.t_max` (a shadow ray's test); stops at
    /// the first primitive found.
    #[must_use]
    pub fn occluded(&self, ray: &Ray) -> bool {
        ray.is_traceable()
            && (self.planes.iter().any(|p| p.intersect(ray).is_some())
                || self.bvh.occluded(&self.primitives, ray))
    }

    /// The closest hit found by testing every shape, without the BVH.
    ///
    /// The reference the BVH is checked against in the tests and benches; linear in the number
    /// of shapes, so not for rendering.
    #[must_use]
    pub fn intersect_brute_force(&self, ray: &Ray) -> Option<Hit> {
        if !ray.is_traceable() {
            return None;
        }
        let (mut closest, mut bounded) = self.closest_plane(ray);
        for (index, primitive) in self.primitives.iter().enumerate() {
            if let Some(crossing) = primitive.intersect(&bounded) {
                bounded.t_max = crossing.t;
                closest = Some((Shape::Primitive(index), crossing));
            }
        }
        closest.map(|(shape, crossing)| self.hit(shape, ray, crossing))
    }

    /// Whether anything lies on `ray`, by testing every shape without the BVH; the reference for
    /// [`Geometry::occluded`] in tests.
    #[must_use]
    pub fn occluded_brute_force(&self, ray: &Ray) -> bool {
        ray.is_traceable()
            && (self.planes.iter().any(|p| p.intersect(ray).is_some())
                || self.primitives.iter().any(|p| p.intersect(ray).is_some()))
    }

    /// The closest plane crossing, and the ray bounded to it.
    fn closest_plane(&self, ray: &Ray) -> (Option<(Shape, Intersection)>, Ray) {
        let mut bounded = *ray;
        let mut closest = None;
        for (index, plane) in self.planes.iter().enumerate() {
            if let Some(crossing) = plane.intersect(&bounded) {
                bounded.t_max = crossing.t;
                closest = Some((Shape::Plane(index), crossing));
            }
        }
        (closest, bounded)
    }

    /// The full hit record of `crossing` on `shape`, with the shape's id and material.
    fn hit(&self, shape: Shape, ray: &Ray, crossing: Intersection) -> Hit {
        let (hit, (primitive, material)) = match shape {
            Shape::Primitive(i) => (
                self.primitives[i].hit(ray, crossing),
                self.ids.primitives[i],
            ),
            Shape::Plane(i) => (self.planes[i].hit(ray, crossing), self.ids.planes[i]),
        };
        Hit {
            primitive,
            material,
            ..hit
        }
    }
}

impl RayQueries for Geometry {
    fn intersect(&self, ray: &Ray) -> Option<Hit> {
        Geometry::intersect(self, ray)
    }

    fn occluded(&self, ray: &Ray) -> bool {
        Geometry::occluded(self, ray)
    }

    fn material_bound(&self) -> u32 {
        Geometry::material_bound(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::{Disc, Sphere, Triangle};
    use glam::Vec3;

    fn scene(layout: BvhLayout) -> Geometry {
        let mut builder = GeometryBuilder::new();
        builder.push_plane(Plane::new(-Vec3::Y, Vec3::Y).expect("plane"), 7);
        builder.push(Sphere::new(Vec3::ZERO, 0.5).expect("sphere"), 3);
        builder.push(
            Disc::new(Vec3::new(0.0, 0.0, -2.0), Vec3::Z, 1.0).expect("disc"),
            5,
        );
        builder.build_with(layout)
    }

    #[test]
    fn hits_carry_the_id_and_material_of_their_shape() {
        for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
            let geometry = scene(layout);
            let sphere = geometry.intersect(&Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z));
            assert_eq!(sphere.map(|h| (h.primitive, h.material)), Some((1, 3)));
            let disc = geometry.intersect(&Ray::new(Vec3::new(0.7, 0.0, 5.0), -Vec3::Z));
            assert_eq!(disc.map(|h| (h.primitive, h.material)), Some((2, 5)));
            let plane = geometry.intersect(&Ray::new(Vec3::new(3.0, 0.0, 0.0), -Vec3::Y));
            assert_eq!(plane.map(|h| (h.primitive, h.material)), Some((0, 7)));
        }
    }

    #[test]
    fn occlusion_respects_the_range() {
        let geometry = scene(BvhLayout::default());
        let ray = Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
        assert!(geometry.occluded(&ray.with_t_max(4.6)));
        assert!(!geometry.occluded(&ray.with_t_max(4.4)));
    }

    #[test]
    fn untraceable_rays_and_empty_scenes_hit_nothing() {
        let geometry = scene(BvhLayout::default());
        for ray in [
            Ray::new(Vec3::NAN, -Vec3::Z),
            Ray::new(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO),
            Ray::new(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z).with_t_max(0.0),
        ] {
            assert!(geometry.intersect(&ray).is_none());
            assert!(!geometry.occluded(&ray));
        }
        let empty = GeometryBuilder::new().build();
        assert!(empty.intersect(&Ray::new(Vec3::ZERO, Vec3::X)).is_none());
    }

    #[test]
    fn an_axis_parallel_ray_just_inside_a_box_face_still_hits() {
        let triangle = Triangle::new(Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0)).expect("tri");
        for layout in [BvhLayout::Cwbvh, BvhLayout::Bvh2] {
            let mut builder = GeometryBuilder::new();
            builder.push(triangle, 0);
            let geometry = builder.build_with(layout);
            for height in [1.0, 10.0, 1e3] {
                let ray = Ray::new(Vec3::new(1.0 - 1e-7, 0.5, height), -Vec3::Z);
                assert!(geometry.intersect_brute_force(&ray).is_some());
                assert!(
                    geometry.intersect(&ray).is_some(),
                    "{layout:?} from {height}"
                );
            }
        }
    }

    #[test]
    fn every_shape_gets_the_next_id_in_push_order() {
        let mut builder = GeometryBuilder::new();
        let floor = Plane::new(-Vec3::Y, Vec3::Y).expect("plane");
        let wall = Plane::new(Vec3::new(0.0, 0.0, -10.0), Vec3::Z).expect("plane");
        let square = TriangleMesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::new(1.0, 1.0, 0.0), Vec3::Y],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
            ..TriangleMesh::default()
        };
        let ids = (
            builder.push_plane(floor, 0),
            builder.push(
                Sphere::new(Vec3::new(5.0, 0.0, 0.0), 0.5).expect("sphere"),
                0,
            ),
            builder.push_mesh(&square, 0).expect("a valid mesh"),
            builder.push_plane(wall, 0),
        );
        assert_eq!(ids, (0, 1, 2..4, 4));
        assert_eq!(
            builder.primitives_len(),
            3,
            "planes are not bounded primitives"
        );
        let geometry = builder.build();
        assert_eq!(geometry.primitives().len(), 3);
        assert_eq!(geometry.planes(), [floor, wall]);
        let on_square = Ray::new(Vec3::new(0.75, 0.25, 1.0), -Vec3::Z);
        assert_eq!(geometry.intersect(&on_square).map(|h| h.primitive), Some(2));
    }

    #[test]
    fn a_geometry_shows_which_tree_it_holds() {
        assert!(format!("{:?}", GeometryBuilder::new().build()).contains("bvh: Empty"));
        for (layout, name) in [
            (BvhLayout::Cwbvh, "bvh: Cwbvh"),
            (BvhLayout::Bvh2, "bvh: Bvh2"),
        ] {
            let shown = format!("{:?}", scene(layout));
            assert!(
                shown.contains(name) && shown.contains(" nodes }"),
                "{shown}"
            );
        }
    }
}
