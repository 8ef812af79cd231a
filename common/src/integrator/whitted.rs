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
use crate::light::{Background, Light};
use crate::material::Material;
use crate::render::Integrator;
use crate::sampler::SampleStream;

/// The Whitted integrator over a scene of materials `M` and lights `L`, its shapes in `G`.
///
/// Generic rather than `dyn`: materials, lights and geometry are matched or called statically
/// per ray, and a chapter extends the scene by choosing its own enums for `M` and `L`, or its
/// own [`RayQueries`] for `G` (static scenes keep the plain [`Geometry`]). Built by
/// [`Whitted::new`], which checks that every shape's material index has a material.
#[derive(Debug, Clone)]
pub struct Whitted<M, L, G = Geometry> {
    geometry: G,
    materials: Vec<M>,
    lights: Vec<L>,
    background: Background,
    max_depth: u32,
}

/// A shape refers to a material the scene does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the shapes use material indices up to {needed}, but the scene has {available} materials")]
pub struct MissingMaterial {
    /// The largest material index a shape uses.
    pub needed: u32,
    /// How many materials there are.
    pub available: usize,
}

impl<M, L, G: RayQueries> Whitted<M, L, G> {
    /// The integrator over `geometry`, whose shapes' material indices point into `materials`,
    /// lit by `lights` (empty costs nothing) in front of `background`. `max_depth` is how many
    /// times a path may continue after the camera ray's hit (mirror bounces): a path that has
    /// reached it still gets its last surface's emission and direct light, but what would come
    /// back along the next bounce counts as black; 0 means no reflections.
    ///
    /// # Errors
    /// [`MissingMaterial`] when a shape's material index is not below `materials.len()`.
    pub fn new(
        geometry: G,
        materials: Vec<M>,
        lights: Vec<L>,
        background: Background,
        max_depth: u32,
    ) -> Result<Self, MissingMaterial> {
        let bound = geometry.material_bound();
        if bound as usize > materials.len() {
            return Err(MissingMaterial {
                needed: bound - 1,
                available: materials.len(),
            });
        }
        Ok(Self {
            geometry,
            materials,
            lights,
            background,
            max_depth,
        })
    }

    /// The same materials, lights, background and depth over other `geometry` (a chapter's
    /// own, whose shapes move, say).
    ///
    /// # Errors
    /// [`MissingMaterial`] when a shape of `geometry` has a material index the scene lacks.
    pub fn with_geometry<H: RayQueries>(
        &self,
        geometry: H,
    ) -> Result<Whitted<M, L, H>, MissingMaterial>
    where
        M: Clone,
        L: Clone,
    {
        Whitted::new(
            geometry,
            self.materials.clone(),
            self.lights.clone(),
            self.background,
            self.max_depth,
        )
    }

    /// The same shapes, materials, background and depth, lit by `lights` instead (a chapter's
    /// own lights, areas say).
    #[must_use]
    pub fn with_lights<K>(self, lights: Vec<K>) -> Whitted<M, K, G> {
        Whitted {
            geometry: self.geometry,
            materials: self.materials,
            lights,
            background: self.background,
            max_depth: self.max_depth,
        }
    }

    /// The scene's shapes.
    #[must_use]
    pub fn geometry(&self) -> &G {
        &self.geometry
    }

    /// The materials, by the index the shapes refer to them by.
    #[must_use]
    pub fn materials(&self) -> &[M] {
        &self.materials
    }

    /// The lights.
    #[must_use]
    pub fn lights(&self) -> &[L] {
        &self.lights
    }

    /// The background.
    #[must_use]
    pub fn background(&self) -> &Background {
        &self.background
    }

    /// How many bounces a path may take after the camera ray's hit.
    #[must_use]
    pub fn max_depth(&self) -> u32 {
        self.max_depth
    }
}

impl<M: Material, L: Light, G: RayQueries> Integrator for Whitted<M, L, G> {
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        let mut radiance = Vec3::ZERO;
        let mut throughput = Vec3::ONE;
        let mut ray = *ray;
        let mut depth = 0;
        loop {
            let Some(hit) = self.geometry.intersect(&ray) else {
                return radiance + throughput * self.background.radiance();
            };
            // A direction too short to normalise in f32 has no defined outgoing direction.
            let Some(wo) = (-ray.direction).try_normalize() else {
                return radiance;
            };
            let material = &self.materials[hit.material as usize];
            let emitted = material.emitted(&hit, wo);
            let hit = hit.oriented_towards(wo);
            let local = emitted
                + direct_light(
                    &self.geometry,
                    &self.lights,
                    material,
                    &hit,
                    wo,
                    ray.time,
                    samples,
                );
            radiance += throughput * local;
            if depth == self.max_depth {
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
