//! Shadow rays are most of the rays of a scene with area lights: the workload of the Cornell box's
//! shadow rays, traced by the renderer's geometry (its own watertight tests in obvhs's traversal,
//! stopping at the first blocker) and by obvhs alone (its own triangle test), for the report's
//! throughput and the bench.

use std::time::{Duration, Instant};

use drt_common::accel::{RayQueries, build_params, obvhs_ray};
use drt_common::geometry::{Ray, SHADOW_EPSILON};
use drt_common::rng::{UnitInterval, stream_rng};
use glam::Vec3;
use obvhs::cwbvh::CwBvh;
use obvhs::triangle::Triangle as ObvhsTriangle;

use drt_common::scene::ShapeDescription;

use crate::light_description::AreaLightDescription;
use ch05_motion_blur::world::MotionWorld;
use drt_common::scene::{Scene, SceneDescription};

use crate::AreaLights;
use crate::scene_light::SceneLight;

/// `n` shadow rays of `scene`'s first area light: from points uniform in the box `[−r, r]³`
/// toward points uniform on the light, stopping short of it as the renderer's shadow rays do.
/// `None` when the scene has no area light.
#[must_use]
pub fn shadow_rays(scene: &Scene<AreaLights>, n: usize, r: f32, seed: u64) -> Option<Vec<Ray>> {
    let light = scene.world.lights().iter().find_map(|l| match l {
        SceneLight::Area(area) => Some(area),
        SceneLight::Point(_) => None,
    })?;
    let mut rng = stream_rng(seed, &[0]);
    let rays = (0..n)
        .map(|_| {
            let origin =
                (Vec3::new(rng.unit_f32(), rng.unit_f32(), rng.unit_f32()) * 2.0 - Vec3::ONE) * r;
            let target = light.shape().sample(rng.unit_pair()).point;
            Ray::new(origin, target - origin).with_t_max(1.0 - SHADOW_EPSILON)
        })
        .collect();
    Some(rays)
}

/// The same scene for obvhs alone: every parallelogram as its two triangles in obvhs's own
/// compressed wide tree.
#[derive(Debug, Clone)]
pub struct RawObvhs {
    bvh: CwBvh,
    triangles: Vec<ObvhsTriangle>,
}

impl RawObvhs {
    /// The tree over the triangles of `parallelograms` (corners `p0`, `p1`, `p2`).
    #[must_use]
    pub fn new(parallelograms: &[[Vec3; 3]]) -> Self {
        let triangles: Vec<ObvhsTriangle> = parallelograms
            .iter()
            .flat_map(|&[p0, p1, p2]| {
                let p3 = p1 + p2 - p0;
                [
                    ObvhsTriangle {
                        v0: p0.into(),
                        v1: p1.into(),
                        v2: p3.into(),
                    },
                    ObvhsTriangle {
                        v0: p0.into(),
                        v1: p3.into(),
                        v2: p2.into(),
                    },
                ]
            })
            .collect();
        let mut build_time = Duration::ZERO;
        let bvh = obvhs::cwbvh::builder::build_cwbvh_from_tris(
            &triangles,
            build_params(),
            &mut build_time,
        );
        Self { bvh, triangles }
    }

    /// Whether anything lies on `ray`, by obvhs's traversal and triangle test.
    #[must_use]
    pub fn occluded(&self, ray: &Ray) -> bool {
        !self.bvh.ray_traverse_miss(obvhs_ray(ray), |r, slot| {
            self.triangles[self.bvh.primitive_indices[slot] as usize].intersect(r)
        })
    }
}

/// The corners of every parallelogram of the scene `description`, its shapes and its area
/// lights (its other shapes are left out: the Cornell box has none).
#[must_use]
pub fn parallelograms(description: &SceneDescription<AreaLights>) -> Vec<[Vec3; 3]> {
    let corners = |shape: &ShapeDescription| match *shape {
        ShapeDescription::Parallelogram { p0, p1, p2 } => Some([p0.vec3(), p1.vec3(), p2.vec3()]),
        _ => None,
    };
    let shapes = description.shapes.iter().map(|s| &s.shape);
    let lights = (description.lights.iter())
        .filter_map(|l| l.get::<AreaLightDescription>().map(|area| &area.shape));
    shapes.chain(lights).filter_map(corners).collect()
}

/// Shadow rays per second of `occluded` over `rays`, the best of three passes, and how many it
/// found blocked.
pub fn throughput(rays: &[Ray], occluded: impl Fn(&Ray) -> bool) -> (f64, usize) {
    let mut best = f64::INFINITY;
    let mut blocked = 0;
    for _ in 0..3 {
        let start = Instant::now();
        blocked = rays.iter().filter(|r| occluded(r)).count();
        best = best.min(start.elapsed().as_secs_f64());
    }
    (rays.len() as f64 / best, blocked)
}

/// The renderer's own occlusion test of `scene`.
pub fn renderer_occluded(scene: &Scene<AreaLights>) -> impl Fn(&Ray) -> bool + '_ {
    move |ray| match &scene.world {
        MotionWorld::Still(world) => world.geometry().occluded(ray),
        MotionWorld::Moving(world) => world.geometry().occluded(ray),
    }
}
