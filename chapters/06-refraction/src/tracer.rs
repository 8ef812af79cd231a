//! Chapter 05's worlds traced with glass: the [`Tracer`] that turns each into a
//! [`GlassIntegrator`].

use ch05_motion_blur::tracer::Tracer;
use drt_common::accel::RayQueries;
use drt_common::world::{Palette, World};

use crate::integrator::{GlassIntegrator, Termination, Tracing};
use crate::surface::PathMaterial;

/// Traces glass as `tracing` says and ends paths by `termination`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct GlassTracer {
    /// Which rays a dielectric hit traces.
    pub tracing: Tracing,
    /// How paths end.
    pub termination: Termination,
}

impl<P: Palette> Tracer<P> for GlassTracer
where
    P::Material: PathMaterial,
{
    type Integrator<'w, G: RayQueries + 'w> = GlassIntegrator<'w, P, G>;

    fn integrator<'w, G: RayQueries + 'w>(
        &'w self,
        world: &'w World<P, G>,
    ) -> Self::Integrator<'w, G> {
        GlassIntegrator::new(world, self.tracing, self.termination)
    }
}
