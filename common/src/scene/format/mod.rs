//! The one mechanism through which a chapter extends the scene format: a [`SceneFormat`] names
//! what the chapter's files add (its tables, its kinds of material and light) and how its scenes
//! are built and rendered; reading, checking and placing errors, and the `render` command, are
//! written once, here and in [`crate::cli`].
//!
//! A chapter names only what it adds. Chapter 06, say, adds a `[tracing]` table and glass, a
//! kind of material, to chapter 05's files, and traces glass with a tracer of its own:
//!
//! ```text
//! impl SceneFormat for Refraction {
//!     // Chapter 05's tables, and the one this chapter adds.
//!     type Tables = (<MotionBlur as SceneFormat>::Tables, TracingDescription);
//!     // What its materials build, and their kinds: chapter 05's, and glass.
//!     type Material = GlassMaterial;
//!     type Materials = (<MotionBlur as SceneFormat>::Materials, DielectricDescription);
//!     // Chapter 03's point lights.
//!     type Light = PointLight;
//!     type Lights = PointLightDescription;
//!     // What a render traces: chapter 05's world of those materials and lights.
//!     type World = MotionWorld<Self>;
//!
//!     fn build(description: &SceneDescription<Self>, file: &Path)
//!         -> Result<Self::World, DescriptionError> {
//!         build_motion_world(description, file)
//!     }
//!
//!     fn render(scene: &Scene<Self>, overrides: &RenderOverrides, progress: &Progress)
//!         -> anyhow::Result<LinearImage> {
//!         let tables = &scene.description.tables;
//!         render_motion(tables, &scene.world, &glass_tracer(tables), overrides, progress)
//!     }
//! }
//! ```
//!
//! A kind is a struct of its keys, its `type` name, how it reads its keys and what it builds:
//!
//! ```text
//! impl Kind for DielectricDescription {
//!     const NAME: &'static str = "dielectric";
//!     type Built = GlassMaterial;
//!
//!     fn build(&self, _scene_file: &Path) -> Result<GlassMaterial, Refusal> {
//!         Dielectric::new(self.eta, self.fresnel)
//!             .map(GlassMaterial::Dielectric)
//!             .map_err(|e| (e.to_string(), Some("eta")))
//!     }
//! }
//!
//! impl ReadKind for DielectricDescription {
//!     fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
//!         Ok(Self {
//!             eta: keys.required("eta")?,
//!             fresnel: keys.optional_by_name("fresnel")?.unwrap_or_default(),
//!         })
//!     }
//! }
//! ```
//!
//! A table is read the same way, and a later chapter's may read an earlier one's keys first, as
//! chapter 07's `[tracing]` reads chapter 06's and then two of its own:
//!
//! ```text
//! impl Table for TracingDescription {
//!     const NAME: &'static str = "tracing";
//!
//!     fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
//!         Ok(Self {
//!             glass: GlassTracing::read(keys)?,
//!             wrong_side: keys.optional_by_name("wrong_side")?.unwrap_or_default(),
//!             perturbations: keys.optional("perturbations")?.unwrap_or(1),
//!         })
//!     }
//! }
//! ```
//!
//! (The code itself is `chapters/06-refraction/src/scene_file.rs` and
//! `src/material_description.rs`, and chapter 07's `src/scene_file.rs`; the book's page *Adding
//! a chapter* walks through them.)
//!
//! Every table and every key is read where it is written, so a wrong type or an unknown key is
//! reported at its line and column; a later chapter finds a table by its type
//! (`description.table::<LensDescription>()`) and a material or light by its kind
//! (`material.get::<DielectricDescription>()`), whichever chapter added it.

mod description;
mod table;

use std::fmt;
use std::path::Path;

pub use description::SceneDescription;
pub use table::{Table, TableList, Tables};

use super::SceneFileError;
use super::describe::{DescriptionError, KindList, place_read_error};
use crate::cli::Progress;
use crate::output::LinearImage;
use crate::render::RenderOverrides;

/// A chapter's scene-file format: what its files hold beyond the shared sections, and how its
/// scenes are built and rendered.
pub trait SceneFormat: Sized + 'static {
    /// The top-level tables: the earlier chapter's, and those this one adds.
    type Tables: TableList;
    /// What its materials build: the material its integrator shades with.
    type Material: crate::material::Material + Clone + fmt::Debug + 'static;
    /// The kinds of material its files name (`[materials.NAME] type = …`): the earlier
    /// chapter's, and those this one adds.
    type Materials: KindList<Self::Material>;
    /// What its lights build.
    type Light: crate::light::Light + Clone + fmt::Debug + 'static;
    /// The kinds of light its files name (`[[lights]] type = …`).
    type Lights: KindList<Self::Light>;
    /// What the renders of a loaded scene trace: its shapes, materials and lights, built once.
    type World;

    /// Checks `description` beyond what reading it checked, and builds its world; meshes are
    /// read from paths relative to `file`.
    ///
    /// # Errors
    /// [`DescriptionError`] naming the item or key at fault.
    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError>;

    /// Renders `scene` with `overrides`, stepping `progress` once per tile. The image is a
    /// function of the scene, the overrides' size, samples and seed alone, whatever the thread
    /// count.
    ///
    /// # Errors
    /// When an override is refused, before anything is allocated.
    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage>;

    /// Parses the scene file `file`, whose contents are `text`, without building it.
    ///
    /// # Errors
    /// [`SceneFileError::Invalid`] at the line and column of a syntax error, an unknown key or
    /// table, a wrong type or a value out of range; within a table, the message names the key's
    /// path and its item's type first (`shapes[2].radius (sphere): …`).
    fn parse_description(
        file: &Path,
        text: &str,
    ) -> Result<SceneDescription<Self>, SceneFileError> {
        description::read_description(text).map_err(|e| place_read_error(file, text, &e))
    }

    /// Parses and builds the scene file `file`, whose contents are `text`.
    ///
    /// # Errors
    /// As [`Self::parse_description`], and where building refuses an item, at its line and
    /// column.
    fn parse(file: &Path, text: &str) -> Result<Scene<Self>, SceneFileError> {
        let description = Self::parse_description(file, text)?;
        Scene::build(description, file).map_err(|e| e.locate(file, text))
    }

    /// Reads, parses and builds the scene file at `path`.
    ///
    /// # Errors
    /// When the file cannot be read, or as [`Self::parse`].
    fn load(path: &Path) -> anyhow::Result<Scene<Self>> {
        let text = crate::input::read_text(path).map_err(SceneFileError::from)?;
        Ok(Self::parse(path, &text)?)
    }
}

/// A loaded scene: the file as written, and its world, built once.
pub struct Scene<F: SceneFormat> {
    /// The file as written: the tables a render reads (camera, film, lens, …).
    pub description: SceneDescription<F>,
    /// The shapes, materials and lights.
    pub world: F::World,
}

impl<F: SceneFormat> Scene<F> {
    /// Checks and builds `description`; meshes are read from paths relative to `file`. A variant
    /// of a loaded scene is its description changed, built again.
    ///
    /// # Errors
    /// As [`SceneFormat::build`].
    pub fn build(description: SceneDescription<F>, file: &Path) -> Result<Self, DescriptionError> {
        let world = F::build(&description, file)?;
        Ok(Self { description, world })
    }

    /// The image of the scene with `overrides` (see [`SceneFormat::render`]).
    ///
    /// # Errors
    /// As [`SceneFormat::render`].
    pub fn render(
        &self,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        F::render(self, overrides, progress)
    }
}

impl<F: SceneFormat> Clone for Scene<F>
where
    F::World: Clone,
{
    fn clone(&self) -> Self {
        Self {
            description: self.description.clone(),
            world: self.world.clone(),
        }
    }
}

impl<F: SceneFormat> fmt::Debug for Scene<F>
where
    F::World: fmt::Debug,
{
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Scene")
            .field("description", &self.description)
            .field("world", &self.world)
            .finish()
    }
}
