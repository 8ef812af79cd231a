//! What a render of a chapter 05 scene traces: chapter 03's world when nothing moves, or its
//! static shapes beside the moving shapes' swept tree.

use drt_common::light::PointLight;
use drt_common::material::WhittedMaterial;
use drt_common::scene::SceneFormat;
use drt_common::world::World;

use crate::geometry::SweptGeometry;

/// The world of a scene whose shapes move: the materials and lights over the static geometry
/// and the moving shapes' swept tree.
pub type MovingWorld<M = WhittedMaterial, L = PointLight> = World<M, L, SweptGeometry>;

/// A scene's world, built once: a static scene keeps chapter 03's, and pays nothing for motion.
#[derive(Debug, Clone)]
pub enum MotionWorld<M = WhittedMaterial, L = PointLight> {
    /// Nothing moves while the shutter is open.
    Still(World<M, L>),
    /// Some shapes move.
    Moving(MovingWorld<M, L>),
}

/// The world of a scene of format `F`.
pub type MotionWorldOf<F> = MotionWorld<<F as SceneFormat>::Material, <F as SceneFormat>::Light>;

impl<M, L> MotionWorld<M, L> {
    /// The materials, by the index the shapes refer to them by.
    #[must_use]
    pub fn materials(&self) -> &[M] {
        match self {
            Self::Still(world) => world.materials(),
            Self::Moving(world) => world.materials(),
        }
    }

    /// The lights.
    #[must_use]
    pub fn lights(&self) -> &[L] {
        match self {
            Self::Still(world) => world.lights(),
            Self::Moving(world) => world.lights(),
        }
    }
}
