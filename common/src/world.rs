//! The world: what a scene file describes, built for rendering — shapes, materials, lights,
//! background and the depth a path may reach.

use std::fmt;

use crate::accel::{Geometry, RayQueries};
use crate::light::{Background, Light};
use crate::material::Material;
use crate::scene::SceneFormat;

/// What a world is made of: the type of its materials and the type of its lights. A chapter's
/// scene format is one (`World<Refraction>` holds chapter 06's materials and lights), and so is
/// a pair of types (`World<(WhittedMaterial, PointLight)>`).
pub trait Palette: 'static {
    /// The materials: an enum a chapter's integrator matches statically per ray.
    type Material: Material + Clone + fmt::Debug;
    /// The lights.
    type Light: Light + Clone + fmt::Debug;
}

impl<F: SceneFormat> Palette for F {
    type Material = F::Material;
    type Light = F::Light;
}

impl<M, L> Palette for (M, L)
where
    M: Material + Clone + fmt::Debug + 'static,
    L: Light + Clone + fmt::Debug + 'static,
{
    type Material = M;
    type Light = L;
}

/// A scene built for rendering: its shapes in `G`, its materials and lights (of `P`), the
/// materials by the index the shapes refer to them by, its background and how deep a path may
/// go.
///
/// Generic rather than `dyn`: materials, lights and geometry are matched or called statically
/// per ray, and a chapter extends the scene by choosing its own materials and lights, or its
/// own [`RayQueries`] for `G` (static scenes keep the plain [`Geometry`]). Built by
/// [`World::new`], which checks that every shape's material index has a material. An
/// integrator borrows it: [`crate::integrator::Whitted`], or a chapter's own.
pub struct World<P: Palette, G = Geometry> {
    geometry: G,
    materials: Vec<P::Material>,
    lights: Vec<P::Light>,
    background: Background,
    max_depth: u32,
}

impl<P: Palette, G: Clone> Clone for World<P, G> {
    fn clone(&self) -> Self {
        Self {
            geometry: self.geometry.clone(),
            materials: self.materials.clone(),
            lights: self.lights.clone(),
            background: self.background,
            max_depth: self.max_depth,
        }
    }
}

impl<P: Palette, G: fmt::Debug> fmt::Debug for World<P, G> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("World")
            .field("geometry", &self.geometry)
            .field("materials", &self.materials)
            .field("lights", &self.lights)
            .field("background", &self.background)
            .field("max_depth", &self.max_depth)
            .finish()
    }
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

impl<P: Palette, G: RayQueries> World<P, G> {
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
        materials: Vec<P::Material>,
        lights: Vec<P::Light>,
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
    ) -> Result<World<P, H>, MissingMaterial> {
        World::new(
            geometry,
            self.materials.clone(),
            self.lights.clone(),
            self.background,
            self.max_depth,
        )
    }

    /// The scene's shapes.
    #[must_use]
    pub fn geometry(&self) -> &G {
        &self.geometry
    }

    /// The materials, by the index the shapes refer to them by.
    #[must_use]
    pub fn materials(&self) -> &[P::Material] {
        &self.materials
    }

    /// The lights.
    #[must_use]
    pub fn lights(&self) -> &[P::Light] {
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
