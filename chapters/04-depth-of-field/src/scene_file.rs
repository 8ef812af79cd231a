//! Chapter 04's scene files: chapter 03's, plus an optional `[lens]` (the aperture radius and the
//! disc sampler of the lens point) and an optional `[sampler]` (how the dimensions after the
//! pixel's are drawn); [`DepthOfField`] is the format.
//!
//! A chapter 03 file has neither table: its lens is closed, so it renders through this chapter
//! exactly as through chapter 03, bit for bit. Without `[sampler]`, the dimensions follow the
//! film's pattern: stratified strata for the `stratified` pattern, Sobol′ points for `halton`,
//! independent uniforms for `uniform` and `center`.

use drt_common::integrator::Whitted;
use std::path::Path;

use ch03_antialiasing::AntiAliasing;
use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::pinhole::Pinhole;
use ch03_antialiasing::scene_file::{
    CameraDescription, DEFAULT_SEED, FilmDescription, RenderOverrides, build_world, check_view,
    pinhole, render_world,
};
use drt_common::cli::Progress;
use drt_common::light::PointLight;
use drt_common::limits::{MAX_COORDINATE, check_size};
use drt_common::material::WhittedMaterial;
use drt_common::output::LinearImage;
use drt_common::render::Integrator;
use drt_common::sampler::{Dimensions, Sampler};
use drt_common::scene::{
    DescriptionError, Keys, PointLightDescription, ReadError, Scene, SceneDescription, SceneFormat,
    Table, Tables, WhittedMaterials,
};
use drt_common::world::World;

use crate::DepthOfField;
use crate::lens::LensSampler;
use crate::thin_lens::{LensError, ThinLens};

/// The lens as a scene file describes it.
#[derive(Debug, Clone, PartialEq)]
pub struct LensDescription {
    /// The aperture radius `r`, from 0 (the pinhole) to `MAX_COORDINATE`.
    pub aperture: f32,
    /// The disc map of the lens point, by its command-line name; concentric when absent.
    pub sampler: Option<LensSampler>,
}

/// The sampler as a scene file describes it.
#[derive(Debug, Clone, PartialEq)]
pub struct SamplerDescription {
    /// How the dimensions after the pixel's are drawn, by its command-line name.
    pub dimensions: Dimensions,
}

impl Table for LensDescription {
    const NAME: &'static str = "lens";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            aperture: keys.required("aperture")?,
            sampler: keys.optional_by_name("sampler")?,
        })
    }
}

impl Table for SamplerDescription {
    const NAME: &'static str = "sampler";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            dimensions: keys.required_by_name("dimensions")?,
        })
    }
}

// ANCHOR: format
/// Chapter 04's scene files: chapter 03's, with a `[lens]` and a `[sampler]`, rendered through
/// the thin lens.
impl SceneFormat for DepthOfField {
    type Tables = (
        <AntiAliasing as SceneFormat>::Tables,
        LensDescription,
        SamplerDescription,
    );
    type Material = WhittedMaterial;
    type Materials = WhittedMaterials;
    type Light = PointLight;
    type Lights = PointLightDescription;
    type World = World<Self>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        check_view(&description.tables)?;
        let world = build_world(description, file)?;
        check_lens(&description.tables)?;
        Ok(world)
    }

    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        let tables = &scene.description.tables;
        render_through_lens(tables, overrides, &Whitted(&scene.world), progress)
    }
}
// ANCHOR_END: format

/// The aperture radius and the disc map of the lens point: `[lens]`, or the pinhole.
#[must_use]
pub fn lens(tables: &Tables) -> (f32, LensSampler) {
    match tables.get::<LensDescription>() {
        Some(lens) => (lens.aperture, lens.sampler.unwrap_or_default()),
        None => (0.0, LensSampler::default()),
    }
}

/// The scene's thin lens over `pinhole` (the scene's camera at the size rendered).
///
/// # Errors
/// [`LensError`] for an aperture the lens refuses (which loading has already checked).
pub fn thin_lens(tables: &Tables, pinhole: Pinhole) -> Result<ThinLens, LensError> {
    let (aperture, sampler) = lens(tables);
    ThinLens::new(pinhole, aperture, sampler)
}

/// How the dimensions after the pixel's are drawn: `[sampler]`, or what the film's pattern goes
/// with.
#[must_use]
pub fn dimensions(tables: &Tables) -> Dimensions {
    tables.get::<SamplerDescription>().map_or_else(
        || default_dimensions(tables.required::<FilmDescription>().pattern),
        |s| s.dimensions,
    )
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

/// Checks `[lens]` and `[sampler]` against the camera and film.
///
/// # Errors
/// [`DescriptionError`] for a negative, non-finite or too large aperture, an open lens whose
/// focal length is below `min_radius` of the camera's origin, or stratified dimensions with a
/// count that is not a square.
pub fn check_lens(tables: &Tables) -> Result<(), DescriptionError> {
    let (aperture, lens_sampler) = lens(tables);
    if aperture > MAX_COORDINATE {
        let message = format!(
            "the aperture radius {aperture:e} lies outside the supported range (at most \
             {MAX_COORDINATE:e})"
        );
        return Err(DescriptionError::of_table_key("lens", "aperture", message));
    }
    let camera: &CameraDescription = tables.required();
    if aperture > 0.0 {
        // The lens focuses on the plane at the focal length from the camera: it must lie well
        // beyond the ray offsets where the camera stands.
        let length = camera.focal.vec3().length();
        check_size("focal length", camera.origin.vec3(), length)
            .map_err(|e| DescriptionError::of_table_key("camera", "focal", e.to_string()))?;
    }
    let film = tables.required::<FilmDescription>();
    let pinhole = pinhole(camera, film.resolution())
        .map_err(|e| DescriptionError::of_table_key("camera", "origin", e.to_string()))?;
    ThinLens::new(pinhole, aperture, lens_sampler)
        .map_err(|e| DescriptionError::of_table_key("lens", "aperture", e.to_string()))?;
    let pattern = film
        .pattern
        .build(film.spp, film.seed.unwrap_or(DEFAULT_SEED))
        .map_err(|e| DescriptionError::of_table_key("film", "spp", e.to_string()))?;
    let named = tables.get::<SamplerDescription>().is_some();
    Sampler::new(pattern, dimensions(tables)).map_err(|e| {
        let (table, key) = if named {
            ("sampler", "dimensions")
        } else {
            ("film", "spp")
        };
        DescriptionError::of_table_key(table, key, e.to_string())
    })?;
    Ok(())
}

/// Renders `world` with `overrides` through the scene's thin lens, stepping `progress` once per
/// tile.
///
/// # Errors
/// As chapter 03's `render_world`, and when stratified dimensions meet a count that is not a
/// square.
pub fn render_through_lens(
    tables: &Tables,
    overrides: &RenderOverrides,
    world: &impl Integrator,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    let lens = |pinhole| Ok(thin_lens(tables, pinhole)?);
    render_world(tables, overrides, dimensions(tables), lens, world, progress)
}
