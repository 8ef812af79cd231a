//! The path tracer: Kajiya's rendering equation estimated by one path per camera sample.
//!
//! `L(x, ω_o) = L_e(x, ω_o) + ∫ f(x, ω_o, ω_i) L(x', −ω_i) cos θ_i dω_i`: the light leaving a
//! surface is what it emits and what it reflects of the light arriving from every direction,
//! which is itself light leaving another surface. A path estimates the nested integrals by one
//! direction at each surface, drawn from the surface's lobe; the throughput `β`, the product of
//! each bounce's `f·cos θ / p`, carries what the camera sees of each emitter the path meets.
//!
//! Where the path meets a smooth surface, the light arriving straight from the light sources is
//! estimated as the [`Estimator`] says: by the lobe's ray alone, by chapter 08's light samples
//! (next-event estimation), or by both weighed by the power heuristic. Singular surfaces (mirror,
//! glass, the blur disc) send the path on along their own ray, as chapter 06 does.
//!
//! **Depth** counts what chapter 08 counts: the bounces after the camera ray's hit. A path at
//! `max_depth` still gathers the light arriving straight from the light sources — by light
//! samples, or under the lobe-only estimator by one more ray that counts a light source alone —
//! and nothing from beyond. Every estimator so counts the same paths, and at `max_depth = 0` next
//! event estimation and MIS are chapter 08's direct light, bit for bit.
//!
//! **Russian roulette** from `roulette_depth` on: a path goes on with probability
//! `q = min(1, max β)` and divides what it brings back by `q` (chapter 06's); the expectation is
//! unchanged, and no throughput is clamped.
//!
//! **Dimensions**: each vertex draws from dimensions of its own — vertex `k` from
//! `first + k·stride` on, `stride` the most one vertex draws — so that a dimension of the sampler
//! is the same draw (the light sample of the second bounce, say) in every sample of the pixel,
//! and stratified or Sobol′ dimensions stratify each bounce as Cook padded them.

use ch06_refraction::choice::RayChoice;
use drt_common::accel::{Geometry, RayQueries};
use drt_common::geometry::{Hit, Ray, spawn_ray};
use drt_common::light::Light;
use drt_common::material::Material;
use drt_common::render::Integrator;
use drt_common::sampler::SampleStream;
use drt_common::world::{Palette, World};
use glam::Vec3;

use crate::estimator::Estimator;
use crate::light_density::LightDensity;
use crate::mis::power_heuristic;
use crate::next_event::{LightSampling, next_event};
use crate::roulette::go_on;
use crate::scattering::{Lobe, Scattering};

/// How paths are traced: the estimator, glass's ray choice, and where roulette starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathSettings {
    /// Which strategies find the light arriving straight from the light sources.
    pub estimator: Estimator,
    /// How a path chooses its ray at glass.
    pub choice: RayChoice,
    /// The depth of the first vertex from which a path may end by Russian roulette; `None` for
    /// the depth cap alone.
    pub roulette_depth: Option<u32>,
}

/// The smooth bounce a path's ray was drawn by: where, and with what density.
#[derive(Debug, Clone, Copy)]
struct Bounce {
    point: Vec3,
    density: f32,
}

/// The path tracer over a world of the materials and lights of `P` and shapes `G`.
#[derive(Debug)]
pub struct PathIntegrator<'w, P: Palette, G = Geometry> {
    world: &'w World<P, G>,
    settings: PathSettings,
    stride: u32,
}

impl<P: Palette, G> Clone for PathIntegrator<'_, P, G> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P: Palette, G> Copy for PathIntegrator<'_, P, G> {}

/// The dimensions a vertex draws besides its light samples, at most: a lobe's direction, or a
/// ray choice and a perturbation at frosted glass, and a roulette draw.
const VERTEX_DIMENSIONS: u32 = 3;

impl<'w, P: Palette, G: RayQueries> PathIntegrator<'w, P, G>
where
    P::Material: Scattering,
    P::Light: LightDensity,
{
    /// The path tracer of `world` (its shapes, materials, lights, background and depth cap)
    /// with `settings`.
    #[must_use]
    pub fn new(world: &'w World<P, G>, settings: PathSettings) -> Self {
        let light_dimensions: u32 = world
            .lights()
            .iter()
            .filter(|light| !light.is_delta())
            .map(Light::sample_count)
            .sum();
        Self {
            world,
            settings,
            stride: light_dimensions + VERTEX_DIMENSIONS,
        }
    }

    /// Which light samples a smooth vertex draws, at the depth cap or before it.
    fn light_sampling(&self, at_cap: bool) -> LightSampling {
        match self.settings.estimator {
            Estimator::Bsdf => LightSampling::DeltaOnly,
            Estimator::Nee => LightSampling::Whole,
            // At the cap no lobe's ray follows to weigh a light sample against.
            Estimator::Mis if at_cap => LightSampling::Whole,
            Estimator::Mis => LightSampling::Weighed,
        }
    }

    // ANCHOR: emission_weight
    /// The weight of what `material` emits at `hit` (unoriented), found along the unit
    /// `direction`, when the path's ray was drawn by `bounce` (`None` for a camera ray or a
    /// singular surface's ray, which only they find).
    fn emission_weight(
        &self,
        material: &P::Material,
        hit: &Hit,
        direction: Vec3,
        bounce: Option<Bounce>,
    ) -> f32 {
        // SOLUTION: the weight of a light that the lobe's ray found: 1, 0 or the power heuristic
        // Only a light's surface reached by a smooth bounce is weighed: camera rays and singular
        // rays find it alone. Light samples alone: it was counted; both: weigh against them.
        // DETAIL: 1 unless the material is a light (light() is Some) and bounce is Some. Then by
        // the estimator: bsdf 1, nee 0, mis power_heuristic(1, the bounce's density, the light's
        // sample count, its density_toward(the bounce's point, direction, hit.point, its normal)).
        let (Some(index), Some(Bounce { point, density })) = (material.light(), bounce) else {
            return 1.0;
        };
        match self.settings.estimator {
            Estimator::Bsdf => 1.0,
            // The light sample at the bounce counted this light.
            Estimator::Nee => 0.0,
            Estimator::Mis => {
                let light = &self.world.lights()[index];
                let found = light.density_toward(point, direction, hit.point, hit.geometric_normal);
                power_heuristic(1, density, light.sample_count(), found)
            }
        }
        // END SOLUTION
    }
    // ANCHOR_END: emission_weight

    /// Under the lobe-only estimator, the light arriving at the depth cap's `hit` (oriented
    /// toward `wo`) straight from a light source, by one more ray of the lobe.
    fn light_by_lobe(
        &self,
        material: &P::Material,
        hit: &Hit,
        wo: Vec3,
        time: f32,
        samples: &mut SampleStream<'_>,
    ) -> Vec3 {
        let Some(sample) = material.sample_lobe(hit, wo, samples) else {
            return Vec3::ZERO;
        };
        let ray = spawn_ray(hit, sample.direction).with_time(time);
        let Some(found) = self.world.geometry().intersect(&ray) else {
            return Vec3::ZERO;
        };
        let emitter = &self.world.materials()[found.material as usize];
        if emitter.light().is_none() {
            return Vec3::ZERO;
        }
        sample.weight * emitter.emitted(&found, -sample.direction)
    }
}

impl<P: Palette, G: RayQueries> Integrator for PathIntegrator<'_, P, G>
where
    P::Material: Scattering,
    P::Light: LightDensity,
{
    // ANCHOR: path
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        let world = self.world;
        let first = samples.dimension();
        let (mut radiance, mut throughput, mut ray) = (Vec3::ZERO, Vec3::ONE, *ray);
        let mut bounce = None;
        let mut depth = 0;
        loop {
            samples.skip_to(first + depth * self.stride);
            let Some(hit) = world.geometry().intersect(&ray) else {
                return radiance + throughput * world.background().radiance();
            };
            let Some(wo) = (-ray.direction).try_normalize() else {
                return radiance;
            };
            let material = &world.materials()[hit.material as usize];
            let at_cap = depth == world.max_depth();
            let (direction, weight) = match material.lobe() {
                // Drawn before the cap is tested, as chapter 06 draws it.
                Lobe::Singular => {
                    bounce = None;
                    match material.follow_singular(&hit, -wo, self.settings.choice, samples) {
                        Some(onward) => onward,
                        None => return radiance,
                    }
                }
                lobe => {
                    let emitted = material.emitted(&hit, wo)
                        * self.emission_weight(material, &hit, -wo, bounce);
                    let hit = hit.oriented_towards(wo);
                    let direct = if lobe == Lobe::Smooth {
                        let sampling = self.light_sampling(at_cap);
                        let lights = world.lights();
                        next_event(
                            world.geometry(),
                            lights,
                            material,
                            &hit,
                            wo,
                            ray.time,
                            sampling,
                            samples,
                        )
                    } else {
                        Vec3::ZERO
                    };
                    radiance += throughput * (emitted + direct);
                    if lobe == Lobe::Absorbing {
                        return radiance;
                    }
                    if at_cap {
                        if self.settings.estimator == Estimator::Bsdf {
                            let found = self.light_by_lobe(material, &hit, wo, ray.time, samples);
                            radiance += throughput * found;
                        }
                        return radiance;
                    }
                    let Some(sample) = material.sample_lobe(&hit, wo, samples) else {
                        return radiance;
                    };
                    bounce = Some(Bounce {
                        point: hit.point,
                        density: sample.density,
                    });
                    (sample.direction, sample.weight)
                }
            };
            throughput *= weight;
            if at_cap || throughput == Vec3::ZERO {
                return radiance;
            }
            match go_on(throughput, depth, self.settings.roulette_depth, samples) {
                Some(factor) => throughput *= factor,
                None => return radiance,
            }
            ray = spawn_ray(&hit, direction).with_time(ray.time);
            depth += 1;
        }
    }
    // ANCHOR_END: path
}
