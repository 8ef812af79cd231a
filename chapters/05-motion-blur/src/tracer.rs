//! How a scene's world is traced: as Whitted traces it, or, in a later chapter, its own way over
//! the same world.
//!
//! Chapter 05 renders three kinds of world from one scene — the static one, the one whose shapes
//! move, and one per strobed image — and a later chapter that traces differently (glass, say)
//! needs all three traced its way. A [`Tracer`] turns a borrowed world of any geometry into the
//! integrator the render loop runs, so the render functions of this chapter serve it unchanged.

use drt_common::accel::RayQueries;
use drt_common::integrator::Whitted;
use drt_common::render::Integrator;
use drt_common::world::{Palette, World};

/// Turns a world of the materials and lights of `P` into the integrator that renders it.
pub trait Tracer<P: Palette>: Sync {
    /// The integrator over a world whose shapes are `G`.
    type Integrator<'w, G: RayQueries + 'w>: Integrator
    where
        Self: 'w;

    /// The integrator that renders `world`.
    fn integrator<'w, G: RayQueries + 'w>(
        &'w self,
        world: &'w World<P, G>,
    ) -> Self::Integrator<'w, G>;
}

/// Whitted's tracing: the world under [`Whitted`]'s integrator.
#[derive(Debug, Clone, Copy, Default)]
pub struct WhittedTracer;

impl<P: Palette> Tracer<P> for WhittedTracer {
    type Integrator<'w, G: RayQueries + 'w> = Whitted<'w, P, G>;

    fn integrator<'w, G: RayQueries + 'w>(
        &'w self,
        world: &'w World<P, G>,
    ) -> Self::Integrator<'w, G> {
        Whitted(world)
    }
}
