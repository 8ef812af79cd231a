//! Chapter 05's worlds traced with glass: the [`Tracer`] that turns each into a
//! [`GlassIntegrator`].

use ch05_motion_blur::tracer::Tracer;
use drt_common::accel::RayQueries;
use drt_common::light::Light;
use drt_common::world::World;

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

impl<M: PathMaterial, L: Light> Tracer<M, L> for GlassTracer {
    type Integrator<'w, G: RayQueries + 'w>
        = GlassIntegrator<'w, M, L, G>
    where
        M: 'w,
        L: 'w;

    fn integrator<'w, G: RayQueries + 'w>(
        &'w self,
        world: &'w World<M, L, G>,
    ) -> Self::Integrator<'w, G> {
        GlassIntegrator::new(world, self.tracing, self.termination)
    }
}
