//! Whitted-style ray tracing: Whitted, "An Improved Illumination Model for Shaded Display",
//! Communications of the ACM 23(6), 1980.
//!
//! At the closest hit a ray collects the surface's emission, the light of every light source
//! that a shadow ray finds unblocked, weighted by the BRDF and `cos θ`, and what comes back along
//! the one direction the material may send the ray on (a mirror's reflection), to a fixed depth.
//! A ray that hits nothing sees the background. There is no indirect diffuse light: that is what
//! distribution ray tracing adds.

use glam::Vec3;

use super::direct::direct_light;
use crate::accel::{Geometry, RayQueries};
use crate::geometry::{Ray, spawn_ray};
use crate::material::Material;
use crate::render::Integrator;
use crate::sampler::SampleStream;
use crate::world::{Palette, World};

/// Whitted's integrator over a world of the materials and lights of `P`, its shapes in `G`:
/// `Whitted(&world)` renders it.
pub struct Whitted<'w, P: Palette, G = Geometry>(pub &'w World<P, G>);

impl<P: Palette, G: RayQueries> Integrator for Whitted<'_, P, G> {
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        let world = self.0;
        let mut radiance = Vec3::ZERO;
        let mut throughput = Vec3::ONE;
        let mut ray = *ray;
        let mut depth = 0;
        loop {
            let Some(hit) = world.geometry().intersect(&ray) else {
                return radiance + throughput * world.background().radiance();
            };
            // A direction too short to normalise in f32 has no defined outgoing direction.
            let Some(wo) = (-ray.direction).try_normalize() else {
                return radiance;
            };
            let material = &world.materials()[hit.material as usize];
            let emitted = material.emitted(&hit, wo);
            let hit = hit.oriented_towards(wo);
            let local = emitted
                + direct_light(
                    world.geometry(),
                    world.lights(),
                    material,
                    &hit,
                    wo,
                    ray.time,
                    samples,
                );
            radiance += throughput * local;
            if depth == world.max_depth() {
                return radiance;
            }
            let Some(scatter) = material.scatter(&hit, wo, samples.rng()) else {
                return radiance;
            };
            throughput *= scatter.weight;
            if throughput == Vec3::ZERO {
                return radiance;
            }
            ray = spawn_ray(&hit, scatter.direction).with_time(ray.time);
            depth += 1;
        }
    }
}
