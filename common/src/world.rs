//! The world: what a scene file describes, built for rendering — shapes, materials, lights,
//! background and the depth a path may reach.

use crate::accel::{Geometry, RayQueries};
use crate::light::Background;

/// A scene built for rendering: its shapes in `G`, its materials `M` by the index the shapes
/// refer to them by, its lights `L`, its background and how deep a path may go.
///
/// Generic rather than `dyn`: materials, lights and geometry are matched or called statically
/// per ray, and a chapter extends the scene by choosing its own enums for `M` and `L`, or its
/// own [`RayQueries`] for `G` (static scenes keep the plain [`Geometry`]). Built by
/// [`World::new`], which checks that every shape's material index has a material. An
/// integrator borrows it: [`crate::integrator::Whitted`], or a chapter's own.
#[derive(Debug, Clone)]
pub struct World<M, L, G = Geometry> {
    geometry: G,
    materials: Vec<M>,
    lights: Vec<L>,
    background: Background,
    max_depth: u32,
}

/// A shape refers to a material the scene does not have.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("the shapes use material indices up to {needed}, but the scene has {available} materials")]
pub struct MissingMaterial {
    /// The largest material index a shape uses.
    pub needed: u32,
    /// How many materials there are.
    pub available: usize,
}

impl<M, L, G: RayQueries> World<M, L, G> {
    /// The world of `geometry`, whose shapes' material indices point into `materials`,
    /// lit by `lights` (empty costs nothing) in front of `background`. `max_depth` is how many
    /// times a path may continue after the camera ray's hit (mirror bounces): a path that has
    /// reached it still gets its last surface's emission and direct light, but what would come
    /// back along the next bounce counts as black; 0 means no reflections.
    ///
    /// # Errors
    /// [`MissingMaterial`] when a shape's material index is not below `materials.len()`.
    pub fn new(
        geometry: G,
        materials: Vec<M>,
        lights: Vec<L>,
        background: Background,
        max_depth: u32,
    ) -> Result<Self, MissingMaterial> {
        let bound = geometry.material_bound();
        if bound as usize > materials.len() {
            return Err(MissingMaterial {
                needed: bound - 1,
                available: materials.len(),
            });
        }
        Ok(Self {
            geometry,
            materials,
            lights,
            background,
            max_depth,
        })
    }

    /// The same materials, lights, background and depth over other `geometry` (a chapter's
    /// own, whose shapes move, say).
    ///
    /// # Errors
    /// [`MissingMaterial`] when a shape of `geometry` has a material index the scene lacks.
    pub fn with_geometry<H: RayQueries>(
        &self,
        geometry: H,
    ) -> Result<World<M, L, H>, MissingMaterial>
    where
        M: Clone,
        L: Clone,
    {
        World::new(
            geometry,
            self.materials.clone(),
            self.lights.clone(),
            self.background,
            self.max_depth,
        )
    }

    /// The same shapes, materials, background and depth, lit by `lights` instead (a chapter's
    /// own lights, areas say).
    #[must_use]
    pub fn with_lights<K>(self, lights: Vec<K>) -> World<M, K, G> {
        World {
            geometry: self.geometry,
            materials: self.materials,
            lights,
            background: self.background,
            max_depth: self.max_depth,
        }
    }

    /// The scene's shapes.
    #[must_use]
    pub fn geometry(&self) -> &G {
        &self.geometry
    }

    /// The materials, by the index the shapes refer to them by.
    #[must_use]
    pub fn materials(&self) -> &[M] {
        &self.materials
    }

    /// The lights.
    #[must_use]
    pub fn lights(&self) -> &[L] {
        &self.lights
    }

    /// The background.
    #[must_use]
    pub fn background(&self) -> &Background {
        &self.background
    }

    /// How many bounces a path may take after the camera ray's hit.
    #[must_use]
    pub fn max_depth(&self) -> u32 {
        self.max_depth
    }
}
