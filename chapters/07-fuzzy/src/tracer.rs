//! Chapter 05's worlds traced with fuzzy surfaces: the [`Tracer`] that turns each into a
//! [`FuzzyIntegrator`].

use ch05_motion_blur::tracer::Tracer;
use ch06_refraction::integrator::{GlassIntegrator, Tracing};
use ch06_refraction::surface::PathMaterial;
use ch06_refraction::tracer::GlassTracer;
use drt_common::accel::RayQueries;
use drt_common::world::{Palette, World};

use crate::integrator::FuzzyIntegrator;
use crate::material::Fuzzy;

/// Traces as chapter 06's `glass` tracer does, splitting into `perturbations` rays at a camera
/// ray's first fuzzy hit when its paths are single.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FuzzyTracer {
    /// Which rays a dielectric hit traces, and how paths end.
    pub glass: GlassTracer,
    /// The perturbed rays at a camera ray's first fuzzy hit; 1 for none.
    pub perturbations: u32,
}

impl<P: Palette> Tracer<P> for FuzzyTracer
where
    P::Material: PathMaterial + Fuzzy,
{
    type Integrator<'w, G: RayQueries + 'w> = FuzzyIntegrator<'w, P, G>;

    fn integrator<'w, G: RayQueries + 'w>(
        &'w self,
        world: &'w World<P, G>,
    ) -> Self::Integrator<'w, G> {
        let glass = GlassIntegrator::new(world, self.glass.tracing, self.glass.termination);
        match self.glass.tracing {
            Tracing::Choose(choice) => {
                FuzzyIntegrator::splitting(glass, choice, self.perturbations)
            }
            Tracing::Both => FuzzyIntegrator::new(glass),
        }
    }
}
