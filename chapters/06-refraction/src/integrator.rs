//! The integrator of scenes with glass: Whitted's at every other surface, and at a dielectric
//! one of the lecture's answers to "which ray to trace?".
//!
//! - **both** ([`Tracing::Both`]): the ray tree. Each dielectric hit traces the reflected ray
//!   weighted by `R` and the refracted one by `1 − R`; the rays of one camera ray grow as
//!   `2^depth`.
//! - **one, chosen** ([`Tracing::Choose`]): a single path, which picks its branch with a uniform
//!   of the sample's next dimension and carries the branch's weight ([`crate::choice`]).
//!
//! The scene is a [`World`] (its shapes, materials, lights, background and depth cap),
//! borrowed, over any [`PathMaterial`]: chapter 06's
//! [`GlassMaterial`](crate::material::GlassMaterial), or a later chapter's set that adds surfaces
//! of its own. Borrowed: whatever builds a world — every chapter's scene files, moving shapes
//! included — builds this integrator's scene, and the integrator adds only how glass is traced.
//!
//! Paths end at a depth cap ([`Termination::Depth`]) or by Russian roulette on their throughput
//! ([`Termination::Roulette`], [`crate::roulette`]), with the same cap as a guard. A capped path
//! brings back nothing from beyond its last surface: the cap biases the image darker, roulette
//! does not.
//!
//! Radiance crossing a boundary is not scaled by `(η_t/η_i)²`: the camera and the lights are in
//! vacuum, so every path that reaches one has crossed each boundary in and out again, and the
//! factors cancel (pbrt-v4 §9.5.2 scales radiance only for the transport of importance). Each
//! object's `η` is relative to vacuum around it; objects do not nest, so a bubble inside glass is
//! an object whose `η` is the bubble's relative to the glass (`1/1.5` for air in glass).

use drt_common::accel::{Geometry, RayQueries};
use drt_common::geometry::{Hit, Ray, spawn_ray};
use drt_common::integrator::direct_light;
use drt_common::material::Material;
use drt_common::render::Integrator;
use drt_common::sampler::SampleStream;
use drt_common::world::{Palette, World};
use glam::Vec3;

use crate::choice::RayChoice;
use crate::roulette::survive;
use crate::surface::{PathMaterial, Surface};

/// Which rays a dielectric hit traces; named in scene files and on the command line `both`,
/// `half` and `fresnel`. The ray a path follows is its [`crate::choice::Branch`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tracing {
    /// Both, weighted by `R` and `1 − R`: the ray tree.
    Both,
    /// One, chosen as the [`RayChoice`] says: a path.
    Choose(RayChoice),
}

/// One ray, chosen with the Fresnel reflectance, weight 1.
impl Default for Tracing {
    fn default() -> Self {
        Self::Choose(RayChoice::Fresnel)
    }
}

impl clap::ValueEnum for Tracing {
    fn value_variants<'a>() -> &'a [Self] {
        &Self::ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.name()))
    }
}

impl Tracing {
    /// Every tracing, in the order the experiment numbers them.
    pub const ALL: [Self; 3] = [
        Self::Both,
        Self::Choose(RayChoice::Half),
        Self::Choose(RayChoice::Fresnel),
    ];

    /// The name scene files and the command line give it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Both => "both",
            Self::Choose(RayChoice::Half) => "half",
            Self::Choose(RayChoice::Fresnel) => "fresnel",
        }
    }
}

/// How paths end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Termination {
    /// At the depth cap.
    Depth,
    /// By Russian roulette at every bounce, the depth cap a guard.
    #[default]
    Roulette,
}

/// The integrator over a world of the materials and lights of `P` — glass and chapter 03's
/// materials, or a later chapter's set — and shapes `G`: the world's scene, traced with glass's
/// choice of
/// rays.
#[derive(Debug)]
pub struct GlassIntegrator<'w, P: Palette, G = Geometry> {
    world: &'w World<P, G>,
    tracing: Tracing,
    termination: Termination,
}

impl<P: Palette, G> Clone for GlassIntegrator<'_, P, G> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P: Palette, G> Copy for GlassIntegrator<'_, P, G> {}

impl<'w, P: Palette, G: RayQueries> GlassIntegrator<'w, P, G>
where
    P::Material: PathMaterial,
{
    /// The scene of `world` (its shapes, materials, lights, background and depth cap), traced as
    /// `tracing` says, its paths ended by `termination` and after the world's `max_depth`
    /// bounces.
    #[must_use]
    pub fn new(world: &'w World<P, G>, tracing: Tracing, termination: Termination) -> Self {
        Self {
            world,
            tracing,
            termination,
        }
    }

    /// The world it traces.
    #[must_use]
    pub fn world(&self) -> &'w World<P, G> {
        self.world
    }

    /// The light reaching `hit` (oriented toward `wo`) directly from the world's lights.
    fn direct(
        &self,
        material: &P::Material,
        hit: &Hit,
        wo: Vec3,
        time: f32,
        samples: &mut SampleStream<'_>,
    ) -> Vec3 {
        let world = self.world;
        direct_light(
            world.geometry(),
            world.lights(),
            material,
            hit,
            wo,
            time,
            samples,
        )
    }

    // ANCHOR: path
    /// The radiance along `ray` of a single path that chooses its branch by `choice`, `ray`
    /// carrying `throughput` of the camera ray's after `depth` bounces.
    pub fn path_from(
        &self,
        ray: &Ray,
        throughput: Vec3,
        depth: u32,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Vec3 {
        let (mut radiance, mut throughput, mut ray, mut depth) =
            (Vec3::ZERO, throughput, *ray, depth);
        loop {
            let Some(hit) = self.world.geometry().intersect(&ray) else {
                return radiance + throughput * self.world.background().radiance();
            };
            let Some(wo) = (-ray.direction).try_normalize() else {
                return radiance;
            };
            let material = &self.world.materials()[hit.material as usize];
            let (direction, weight) = match material.follow(&hit, -wo, choice, samples) {
                Surface::Onward(Some(onward)) => onward,
                Surface::Onward(None) => return radiance,
                Surface::Shaded => {
                    let emitted = material.emitted(&hit, wo);
                    let hit = hit.oriented_towards(wo);
                    let local = emitted + self.direct(material, &hit, wo, ray.time, samples);
                    radiance += throughput * local;
                    match material.scatter(&hit, wo, samples.rng()) {
                        Some(scatter) => (scatter.direction, scatter.weight),
                        None => return radiance,
                    }
                }
            };
            throughput *= weight;
            if depth == self.world.max_depth() || throughput == Vec3::ZERO {
                return radiance;
            }
            if self.termination == Termination::Roulette {
                match survive(throughput, samples.next_1d()) {
                    Some(factor) => throughput *= factor,
                    None => return radiance,
                }
            }
            ray = spawn_ray(&hit, direction).with_time(ray.time);
            depth += 1;
        }
    }
    // ANCHOR_END: path

    // ANCHOR: tree
    /// The radiance along `ray` by the ray tree, `ray` carrying `throughput` of the camera
    /// ray's at `depth` bounces; roulette, when on, prunes branches by their own throughput.
    fn tree(
        &self,
        ray: &Ray,
        throughput: Vec3,
        depth: u32,
        samples: &mut SampleStream<'_>,
    ) -> Vec3 {
        let Some(hit) = self.world.geometry().intersect(ray) else {
            return self.world.background().radiance();
        };
        let Some(wo) = (-ray.direction).try_normalize() else {
            return Vec3::ZERO;
        };
        let mut radiance = Vec3::ZERO;
        let material = &self.world.materials()[hit.material as usize];
        let branches = match material.branches(&hit, -wo, samples) {
            Surface::Onward(branches) => branches,
            Surface::Shaded => {
                let oriented = hit.oriented_towards(wo);
                radiance += material.emitted(&hit, wo)
                    + self.direct(material, &oriented, wo, ray.time, samples);
                let scattered = material
                    .scatter(&oriented, wo, samples.rng())
                    .map(|scatter| (scatter.direction, scatter.weight));
                [scattered, None]
            }
        };
        if depth == self.world.max_depth() {
            return radiance;
        }
        for (direction, weight) in branches.into_iter().flatten() {
            let mut carried = throughput * weight;
            if carried == Vec3::ZERO {
                continue;
            }
            let mut factor = 1.0;
            if self.termination == Termination::Roulette {
                match survive(carried, samples.next_1d()) {
                    Some(f) => factor = f,
                    None => continue,
                }
                carried *= factor;
            }
            let next = spawn_ray(&hit, direction).with_time(ray.time);
            radiance += weight * factor * self.tree(&next, carried, depth + 1, samples);
        }
        radiance
    }
    // ANCHOR_END: tree
}

impl<P: Palette, G: RayQueries> Integrator for GlassIntegrator<'_, P, G>
where
    P::Material: PathMaterial,
{
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        match self.tracing {
            Tracing::Both => self.tree(ray, Vec3::ONE, 0, samples),
            Tracing::Choose(choice) => self.path_from(ray, Vec3::ONE, 0, choice, samples),
        }
    }
}
