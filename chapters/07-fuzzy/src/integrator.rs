//! Chapter 06's integrator over fuzzy surfaces, with one more strategy: several perturbed rays
//! where a camera ray first meets a fuzzy surface, instead of one.
//!
//! A fuzzy surface sends each path on along one perturbed ray, so its blur is estimated by the
//! pixel's samples, one perturbation each. Splitting traces `n` perturbations from the one hit
//! of a camera ray, each on as a single path, and averages them: the camera ray, its lens and
//! time are paid once for `n` estimates of the blur. Only the first hit splits — splitting at
//! every fuzzy hit would grow as `n^depth`, the ray tree's fault — and only a single path does
//! (the ray tree already traces every branch).

use ch06_refraction::choice::RayChoice;
use ch06_refraction::integrator::GlassIntegrator;
use ch06_refraction::surface::{PathMaterial, Surface};
use drt_common::accel::{Geometry, RayQueries};
use drt_common::geometry::{Ray, spawn_ray};
use drt_common::render::Integrator;
use drt_common::sampler::SampleStream;
use drt_common::world::Palette;
use glam::Vec3;

use crate::material::Fuzzy;

/// Chapter 06's glass integrator over materials `M` with fuzzy surfaces among them (chapter 07's
/// [`FuzzyMaterial`](crate::material::FuzzyMaterial), or a later chapter's set), splitting into `perturbations` rays at a camera
/// ray's first fuzzy hit.
#[derive(Debug)]
pub struct FuzzyIntegrator<'w, P: Palette, G = Geometry> {
    glass: GlassIntegrator<'w, P, G>,
    split: Option<(RayChoice, u32)>,
}

impl<P: Palette, G> Clone for FuzzyIntegrator<'_, P, G> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<P: Palette, G> Copy for FuzzyIntegrator<'_, P, G> {}

impl<'w, P: Palette, G: RayQueries> FuzzyIntegrator<'w, P, G>
where
    P::Material: PathMaterial + Fuzzy,
{
    /// `glass`, unchanged.
    #[must_use]
    pub fn new(glass: GlassIntegrator<'w, P, G>) -> Self {
        Self { glass, split: None }
    }

    /// `glass`, whose single paths choose by `choice`, splitting into `perturbations ≥ 2` rays
    /// at a camera ray's first fuzzy hit.
    #[must_use]
    pub fn splitting(
        glass: GlassIntegrator<'w, P, G>,
        choice: RayChoice,
        perturbations: u32,
    ) -> Self {
        Self {
            glass,
            split: (perturbations > 1).then_some((choice, perturbations)),
        }
    }

    // ANCHOR: split
    /// The radiance along the camera ray `ray`, split into `n` perturbed rays if its first hit is
    /// fuzzy.
    fn split_radiance(
        &self,
        ray: &Ray,
        choice: RayChoice,
        n: u32,
        samples: &mut SampleStream<'_>,
    ) -> Vec3 {
        let world = self.glass.world();
        let first = world.geometry().intersect(ray).filter(|hit| {
            world.max_depth() > 0 && world.materials()[hit.material as usize].is_fuzzy()
        });
        let (Some(hit), Some(direction)) = (first, ray.direction.try_normalize()) else {
            return self.glass.path_from(ray, Vec3::ONE, 0, choice, samples);
        };
        let material = &world.materials()[hit.material as usize];
        let mut sum = Vec3::ZERO;
        for _ in 0..n {
            if let Surface::Onward(Some((d, weight))) =
                material.follow(&hit, direction, choice, samples)
            {
                let next = spawn_ray(&hit, d).with_time(ray.time);
                sum += self.glass.path_from(&next, weight, 1, choice, samples);
            }
        }
        sum / n as f32
    }
    // ANCHOR_END: split
}

impl<P: Palette, G: RayQueries> Integrator for FuzzyIntegrator<'_, P, G>
where
    P::Material: PathMaterial + Fuzzy,
{
    fn radiance(&self, ray: &Ray, samples: &mut SampleStream<'_>) -> Vec3 {
        match self.split {
            None => self.glass.radiance(ray, samples),
            Some((choice, n)) => self.split_radiance(ray, choice, n, samples),
        }
    }
}
