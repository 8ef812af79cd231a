//! Chapter 04's scene files: chapter 03's, plus an optional `[lens]` (the aperture radius and the
//! disc sampler of the lens point) and an optional `[sampler]` (how the dimensions after the
//! pixel's are drawn).
//!
//! A chapter 03 file has neither table: its lens is closed, so it renders through this chapter
//! exactly as through chapter 03, bit for bit. Without `[sampler]`, the dimensions follow the
//! film's pattern: stratified strata for the `stratified` pattern, Sobol′ points for `halton`,
//! independent uniforms for `uniform` and `center`.

use std::collections::BTreeMap;
use std::path::Path;

use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::pinhole::Pinhole;
use ch03_antialiasing::scene_file::{
    self as chapter03, CameraDescription, FilmDescription, IntegratorDescription, RenderOverrides,
    Scene03, render_through,
};
use drt_common::cli::{Progress, SceneFormat};
use drt_common::light::{Light, PointLight};
use drt_common::limits::MAX_COORDINATE;
use drt_common::material::{Material, WhittedMaterial};
use drt_common::output::LinearImage;
use drt_common::sampler::{Dimensions, Sampler};
use drt_common::scene::describe::{light_list, material_map, shape_list};
use drt_common::scene::{
    BackgroundDescription, BuildMaterial, DescriptionError, LightDescription, MaterialDescription,
    SceneFileError, ShapeDescription, by_name, name_the_item, optional_by_name, parse_toml,
};
use serde::Deserialize;

use crate::lens::LensSampler;
use crate::thin_lens::{LensError, ThinLens};

/// The lens as a scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "the [lens] table: aperture and an optional sampler"
)]
pub struct LensDescription {
    /// The aperture radius `r`, from 0 (the pinhole) to `MAX_COORDINATE`.
    pub aperture: f32,
    /// The disc map of the lens point, by its command-line name; concentric when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub sampler: Option<LensSampler>,
}

/// The sampler as a scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, expecting = "the [sampler] table: dimensions")]
pub struct SamplerDescription {
    /// How the dimensions after the pixel's are drawn, by its command-line name.
    #[serde(deserialize_with = "by_name")]
    pub dimensions: Dimensions,
}

/// A chapter 04 scene file, as written: chapter 03's tables, `[lens]` and `[sampler]`, its
/// materials described by `D`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    bound(deserialize = "D: Deserialize<'de>"),
    deny_unknown_fields,
    expecting = "a scene: [camera], [film] and optional [lens], [sampler], [integrator], \
                 [materials.NAME], [[shapes]], [[lights]], [background]"
)]
pub struct SceneDescription<D = MaterialDescription> {
    /// The pinhole camera the lens sits on.
    pub camera: CameraDescription,
    /// The lens; closed (the pinhole) when absent.
    pub lens: Option<LensDescription>,
    /// The film.
    pub film: FilmDescription,
    /// The sampler; following the film's pattern when absent.
    pub sampler: Option<SamplerDescription>,
    /// The integrator's settings.
    pub integrator: Option<IntegratorDescription>,
    /// The materials, by name.
    #[serde(default, deserialize_with = "material_map")]
    pub materials: BTreeMap<String, D>,
    /// The shapes.
    #[serde(default, deserialize_with = "shape_list")]
    pub shapes: Vec<ShapeDescription>,
    /// The lights.
    #[serde(default, deserialize_with = "light_list")]
    pub lights: Vec<LightDescription>,
    /// The background; black when absent.
    pub background: Option<BackgroundDescription>,
}

/// A loaded scene: chapter 03's, of materials `M`, and the lens and sampler in front of its film.
#[derive(Debug, Clone)]
pub struct Scene04<M = WhittedMaterial, L = PointLight> {
    /// The camera, film and world, as chapter 03 builds them.
    pub base: Scene03<M, L>,
    /// The aperture radius.
    pub aperture: f32,
    /// The disc map of the lens point.
    pub lens_sampler: LensSampler,
    /// How the dimensions after the pixel's are drawn.
    pub dimensions: Dimensions,
}

impl<M, L> Scene04<M, L> {
    /// The same scene lit by `lights` instead (a later chapter's own).
    #[must_use]
    pub fn with_lights<K>(self, lights: Vec<K>) -> Scene04<M, K> {
        Scene04 {
            base: self.base.with_lights(lights),
            aperture: self.aperture,
            lens_sampler: self.lens_sampler,
            dimensions: self.dimensions,
        }
    }

    /// The scene's thin lens over `pinhole` (the scene's camera at the size rendered).
    ///
    /// # Errors
    /// [`LensError`] for an aperture the lens refuses (which loading has already checked).
    pub fn thin_lens(&self, pinhole: Pinhole) -> Result<ThinLens, LensError> {
        ThinLens::new(pinhole, self.aperture, self.lens_sampler)
    }
}

/// The dimensions a film's pattern goes with when the scene names none.
#[must_use]
pub fn default_dimensions(pattern: PatternName) -> Dimensions {
    match pattern {
        PatternName::Stratified => Dimensions::Stratified,
        PatternName::Halton | PatternName::Sobol => Dimensions::Sobol,
        PatternName::Center | PatternName::Uniform => Dimensions::Independent,
    }
}

impl<D: BuildMaterial> SceneDescription<D> {
    /// Builds the scene; meshes are read from paths relative to `file`.
    ///
    /// # Errors
    /// [`DescriptionError`] for anything chapter 03 refuses, a negative, non-finite or too
    /// large aperture, or stratified dimensions with a count that is not a square.
    pub fn build(self, file: &Path) -> Result<Scene04<D::Material>, DescriptionError> {
        let (aperture, lens_sampler) = match &self.lens {
            Some(lens) => (lens.aperture, lens.sampler.unwrap_or_default()),
            None => (0.0, LensSampler::default()),
        };
        let dimensions = self
            .sampler
            .as_ref()
            .map_or(default_dimensions(self.film.pattern), |s| s.dimensions);
        let base = chapter03::SceneDescription {
            camera: self.camera,
            film: self.film,
            integrator: self.integrator,
            materials: self.materials,
            shapes: self.shapes,
            lights: self.lights,
            background: self.background,
        }
        .build(file)?;
        if aperture > MAX_COORDINATE {
            let message = format!(
                "the aperture radius {aperture:e} lies outside the supported range (at most \
                 {MAX_COORDINATE:e})"
            );
            return Err(DescriptionError::of_table_key("lens", "aperture", message));
        }
        let pinhole =
            chapter03::pinhole(&base.camera, base.resolution(&RenderOverrides::default()))
                .map_err(|e| DescriptionError::of_table_key("camera", "origin", e.to_string()))?;
        ThinLens::new(pinhole, aperture, lens_sampler)
            .map_err(|e| DescriptionError::of_table_key("lens", "aperture", e.to_string()))?;
        let pattern = base
            .film
            .pattern
            .build(
                base.film.spp,
                base.film.seed.unwrap_or(chapter03::DEFAULT_SEED),
            )
            .map_err(|e| DescriptionError::of_table_key("film", "spp", e.to_string()))?;
        Sampler::new(pattern, dimensions).map_err(|e| {
            let table = if self.sampler.is_some() {
                "sampler"
            } else {
                "film"
            };
            let key = if self.sampler.is_some() {
                "dimensions"
            } else {
                "spp"
            };
            DescriptionError::of_table_key(table, key, e.to_string())
        })?;
        Ok(Scene04 {
            base,
            aperture,
            lens_sampler,
            dimensions,
        })
    }
}

/// Parses and builds the scene in `text`, the contents of the scene file `file`.
///
/// # Errors
/// [`SceneFileError::Invalid`] at the file, line and column of what is wrong, as chapter 03's.
pub fn parse_scene(file: &Path, text: &str) -> Result<Scene04, SceneFileError> {
    let description: SceneDescription =
        parse_toml(file, text).map_err(|e| name_the_item(e, text))?;
    description.build(file).map_err(|e| e.locate(file, text))
}

/// Reads, parses and builds the scene file at `path`.
///
/// # Errors
/// When the file cannot be read, or as [`parse_scene`].
pub fn load_scene(path: &Path) -> anyhow::Result<Scene04> {
    let text = drt_common::input::read_text(path).map_err(SceneFileError::from)?;
    Ok(parse_scene(path, &text)?)
}

/// Renders `scene` with `overrides` through its thin lens, stepping `progress` once per tile.
///
/// # Errors
/// As chapter 03's `render_scene`, and when stratified dimensions meet a count that is not a
/// square.
pub fn render_scene<M: Material, L: Light>(
    scene: &Scene04<M, L>,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    render_through(
        &scene.base,
        overrides,
        scene.dimensions,
        |pinhole| Ok(scene.thin_lens(pinhole)?),
        progress,
    )
}

/// Chapter 04's scene-file format, for the shared `render` command.
#[derive(Debug, Clone, Copy)]
pub struct Format;

impl SceneFormat for Format {
    type Scene = Scene04;

    fn load(path: &Path) -> anyhow::Result<Scene04> {
        load_scene(path)
    }

    fn render(
        scene: &Scene04,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        render_scene(scene, overrides, progress)
    }
}
