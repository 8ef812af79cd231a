//! What a render of a chapter 05 scene traces: chapter 03's world when nothing moves, or its
//! static shapes beside the moving shapes' swept tree.

use std::fmt;

use drt_common::world::{Palette, World};

use crate::geometry::SweptGeometry;

/// The world of a scene whose shapes move: the materials and lights over the static geometry
/// and the moving shapes' swept tree.
pub type MovingWorld<P> = World<P, SweptGeometry>;

/// A scene's world, built once: a static scene keeps chapter 03's, and pays nothing for motion.
pub enum MotionWorld<P: Palette> {
    /// Nothing moves while the shutter is open.
    Still(World<P>),
    /// Some shapes move.
    Moving(MovingWorld<P>),
}

impl<P: Palette> Clone for MotionWorld<P>
where
    World<P>: Clone,
    MovingWorld<P>: Clone,
{
    fn clone(&self) -> Self {
        match self {
            Self::Still(world) => Self::Still(world.clone()),
            Self::Moving(world) => Self::Moving(world.clone()),
        }
    }
}

impl<P: Palette> fmt::Debug for MotionWorld<P>
where
    World<P>: fmt::Debug,
    MovingWorld<P>: fmt::Debug,
{
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Still(world) => f.debug_tuple("Still").field(world).finish(),
            Self::Moving(world) => f.debug_tuple("Moving").field(world).finish(),
        }
    }
}

impl<P: Palette> MotionWorld<P> {
    /// The materials, by the index the shapes refer to them by.
    #[must_use]
    pub fn materials(&self) -> &[P::Material] {
        match self {
            Self::Still(world) => world.materials(),
            Self::Moving(world) => world.materials(),
        }
    }

    /// The lights.
    #[must_use]
    pub fn lights(&self) -> &[P::Light] {
        match self {
            Self::Still(world) => world.lights(),
            Self::Moving(world) => world.lights(),
        }
    }
}
