//! Chapter 05's worlds path traced: the [`Tracer`] that turns each into a [`PathIntegrator`], so
//! that still, moving and strobed scenes are all path traced by chapter 05's renders.

use ch05_motion_blur::tracer::Tracer;
use drt_common::accel::RayQueries;
use drt_common::world::{Palette, World};

use crate::integrator::{PathIntegrator, PathSettings};
use crate::light_density::LightDensity;
use crate::scattering::Scattering;

/// Path traces as `settings` say.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathTracer {
    /// The estimator, glass's ray choice and where roulette starts.
    pub settings: PathSettings,
}

impl<P: Palette> Tracer<P> for PathTracer
where
    P::Material: Scattering,
    P::Light: LightDensity,
{
    type Integrator<'w, G: RayQueries + 'w> = PathIntegrator<'w, P, G>;

    fn integrator<'w, G: RayQueries + 'w>(
        &'w self,
        world: &'w World<P, G>,
    ) -> Self::Integrator<'w, G> {
        PathIntegrator::new(world, self.settings)
    }
}
