//! The one mechanism through which a chapter extends the scene format: a [`SceneFormat`] names
//! what the chapter's files add (its tables, its kinds of material and light) and how its scenes
//! are built and rendered; reading, checking and placing errors, and the `render` command, are
//! written once, here and in [`crate::cli`].
//!
//! A chapter names only what it adds. Chapter 04, say, adds `[lens]` and `[sampler]` to chapter
//! 03's files and renders through a thin lens:
//!
//! ```ignore
//! impl SceneFormat for DepthOfField {
//!     // Chapter 03's tables, and the two this chapter adds.
//!     type Tables = (
//!         <AntiAliasing as SceneFormat>::Tables,
//!         LensDescription,
//!         SamplerDescription,
//!     );
//!     // Chapter 03's kinds of material and light.
//!     type Material = MaterialDescription;
//!     type Light = LightDescription;
//!     // What a render traces: chapter 03's world of those materials and lights.
//!     type World = WorldOf<Self>;
//!
//!     fn build(
//!         description: &SceneDescription<Self>,
//!         file: &Path,
//!     ) -> Result<Self::World, DescriptionError> {
//!         check_view(&description.tables)?;
//!         let world = build_world(description, file)?;
//!         check_lens(&description.tables)?;
//!         Ok(world)
//!     }
//!
//!     fn render(
//!         scene: &Scene<Self>,
//!         overrides: &RenderOverrides,
//!         progress: &Progress,
//!     ) -> anyhow::Result<LinearImage> {
//!         let tables = &scene.description.tables;
//!         render_through_lens(tables, overrides, &Whitted(&scene.world), progress)
//!     }
//! }
//! ```
//!
//! (The code itself is `chapters/04-depth-of-field/src/scene_file.rs`, and the book's page
//! *Adding a chapter* walks through chapter 06's.)
//!
//! Every table is read where it is written, so a wrong type or an unknown key is reported at
//! its line and column; a later chapter finds a table by its type
//! (`description.table::<LensDescription>()`), whichever chapter added it.

mod description;
mod table;

use std::fmt;
use std::path::Path;

use serde::de::DeserializeOwned;

pub use description::SceneDescription;
pub use table::{Table, TableList, Tables};

use super::SceneFileError;
use super::describe::{BuildLight, BuildMaterial, DescriptionError, parse_scene_toml};
use crate::cli::Progress;
use crate::output::LinearImage;
use crate::render::RenderOverrides;

/// A chapter's scene-file format: what its files hold beyond the shared sections, and how its
/// scenes are built and rendered.
pub trait SceneFormat: Sized + 'static {
    /// The top-level tables: the earlier chapter's, and those this one adds.
    type Tables: TableList;
    /// A material as the file describes it (`[materials.NAME]`).
    type Material: BuildMaterial + DeserializeOwned + Clone + fmt::Debug + PartialEq;
    /// A light as the file describes it (`[[lights]]`).
    type Light: BuildLight + DeserializeOwned + Clone + fmt::Debug + PartialEq;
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
        parse_scene_toml(file, text)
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
