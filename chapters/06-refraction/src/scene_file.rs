//! Chapter 06's scene files: chapter 05's, with glass among the materials
//! (`type = "dielectric"`, `eta`, an optional `fresnel`) and an optional `[tracing]` table that
//! says which rays a dielectric hit traces and how paths end.
//!
//! A scene without glass pays nothing for it: it is traced as chapter 05 traces it, by Whitted's
//! integrator, and renders bit for bit as there. A chapter 05 file has neither glass nor
//! `[tracing]`.

use std::collections::BTreeMap;
use std::path::Path;

use ch03_antialiasing::scene_file::{
    CameraDescription, FilmDescription, IntegratorDescription, RenderOverrides,
};
use ch04_depth_of_field::scene_file::{LensDescription, SamplerDescription};
use ch05_motion_blur::scene_file::{
    self as chapter05, MovingDescription, Scene05, ShutterDescription, render_scene_with,
};
use ch05_motion_blur::tracer::WhittedTracer;
use drt_common::cli::{Progress, SceneFormat};
use drt_common::output::LinearImage;
use drt_common::scene::describe::{array_of_tables, light_list, material_map, shape_list};
use drt_common::scene::{
    BackgroundDescription, DescriptionError, LightDescription, SceneFileError, ShapeDescription,
    by_name, name_the_item, optional_by_name, parse_toml,
};
use serde::Deserialize;

use crate::choice::RayChoice;
use crate::integrator::{Termination, Tracing};
use crate::material::GlassMaterial;
use crate::material_description::GlassMaterialDescription;
use crate::tracer::GlassTracer;

/// Which rays a dielectric hit traces, by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Rays {
    /// Both: the ray tree.
    Both,
    /// One, the lecture's way: reflect when `ξ < ½`, weight 2.
    Half,
    /// One, chosen with the Fresnel reflectance, weight 1.
    #[default]
    Fresnel,
}

impl Rays {
    /// The integrator's tracing.
    #[must_use]
    pub fn tracing(self) -> Tracing {
        match self {
            Self::Both => Tracing::Both,
            Self::Half => Tracing::Choose(RayChoice::Half),
            Self::Fresnel => Tracing::Choose(RayChoice::Fresnel),
        }
    }
}

/// The `[tracing]` table.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "the [tracing] table: rays and an optional termination"
)]
pub struct TracingDescription {
    /// Which rays a dielectric hit traces.
    #[serde(deserialize_with = "by_name")]
    pub rays: Rays,
    /// How paths end; Russian roulette when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub termination: Option<Termination>,
}

/// Reads the `[[moving]]` shapes of a scene file.
fn moving_list<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<MovingDescription>, D::Error> {
    array_of_tables(deserializer, "moving")
}

/// A chapter 06 scene file, as written: chapter 05's tables with glass, and `[tracing]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a scene: [camera], [film] and optional [lens], [shutter], [sampler], \
                 [integrator], [tracing], [materials.NAME], [[shapes]], [[moving]], [[lights]], \
                 [background]"
)]
pub struct SceneDescription {
    /// The pinhole camera the lens sits on.
    pub camera: CameraDescription,
    /// The lens; closed when absent.
    pub lens: Option<LensDescription>,
    /// The shutter; an instant at 0 when absent.
    pub shutter: Option<ShutterDescription>,
    /// The film.
    pub film: FilmDescription,
    /// The sampler; following the film's pattern when absent.
    pub sampler: Option<SamplerDescription>,
    /// The integrator's depth cap.
    pub integrator: Option<IntegratorDescription>,
    /// How glass is traced; the Fresnel choice with roulette when absent.
    pub tracing: Option<TracingDescription>,
    /// The materials, glass among them, by name.
    #[serde(default, deserialize_with = "material_map")]
    pub materials: BTreeMap<String, GlassMaterialDescription>,
    /// The static shapes.
    #[serde(default, deserialize_with = "shape_list")]
    pub shapes: Vec<ShapeDescription>,
    /// The shapes that move during the shutter.
    #[serde(default, deserialize_with = "moving_list")]
    pub moving: Vec<MovingDescription>,
    /// The lights.
    #[serde(default, deserialize_with = "light_list")]
    pub lights: Vec<LightDescription>,
    /// The background; black when absent.
    pub background: Option<BackgroundDescription>,
}

/// A loaded scene: chapter 05's over glass materials, and how glass is traced.
#[derive(Debug, Clone)]
pub struct Scene06 {
    /// The camera, lens, shutter, film and worlds, as chapter 05 builds them.
    pub base: Scene05<GlassMaterial>,
    /// How glass is traced.
    pub tracer: GlassTracer,
}

impl Scene06 {
    /// Whether any material is glass: only then is the scene traced with [`GlassTracer`].
    #[must_use]
    pub fn has_glass(&self) -> bool {
        let materials = self.base.base.base.world.materials();
        materials
            .iter()
            .any(|m| matches!(m, GlassMaterial::Dielectric(_)))
    }
}

impl SceneDescription {
    /// Builds the scene; meshes are read from paths relative to `file`.
    ///
    /// # Errors
    /// [`DescriptionError`] for anything chapter 05 refuses, and glass whose index is not finite
    /// and positive.
    pub fn build(self, file: &Path) -> Result<Scene06, DescriptionError> {
        let tracing = self.tracing.as_ref();
        let tracer = GlassTracer {
            tracing: tracing.map_or(Rays::default(), |t| t.rays).tracing(),
            termination: tracing.and_then(|t| t.termination).unwrap_or_default(),
        };
        let base = chapter05::SceneDescription {
            camera: self.camera,
            lens: self.lens,
            shutter: self.shutter,
            film: self.film,
            sampler: self.sampler,
            integrator: self.integrator,
            materials: self.materials,
            shapes: self.shapes,
            moving: self.moving,
            lights: self.lights,
            background: self.background,
        }
        .build(file)?;
        Ok(Scene06 { base, tracer })
    }
}

/// Parses and builds the scene in `text`, the contents of the scene file `file`.
///
/// # Errors
/// [`SceneFileError::Invalid`] at the file, line and column of what is wrong.
pub fn parse_scene(file: &Path, text: &str) -> Result<Scene06, SceneFileError> {
    let description: SceneDescription =
        parse_toml(file, text).map_err(|e| name_the_item(e, text))?;
    description.build(file).map_err(|e| e.locate(file, text))
}

/// Reads, parses and builds the scene file at `path`.
///
/// # Errors
/// When the file cannot be read, or as [`parse_scene`].
pub fn load_scene(path: &Path) -> anyhow::Result<Scene06> {
    let text = drt_common::input::read_text(path).map_err(SceneFileError::from)?;
    Ok(parse_scene(path, &text)?)
}

/// Renders `scene` with `overrides`, glass traced by its tracer and a scene without glass as
/// chapter 05 renders it, stepping `progress` once per tile.
///
/// # Errors
/// As chapter 05's `render_scene`.
pub fn render_scene(
    scene: &Scene06,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    if scene.has_glass() {
        render_scene_with(&scene.base, &scene.tracer, overrides, progress)
    } else {
        render_scene_with(&scene.base, &WhittedTracer, overrides, progress)
    }
}

/// Chapter 06's scene-file format, for the shared `render` command.
#[derive(Debug, Clone, Copy)]
pub struct Format;

impl SceneFormat for Format {
    type Scene = Scene06;

    fn load(path: &Path) -> anyhow::Result<Scene06> {
        load_scene(path)
    }

    fn render(
        scene: &Scene06,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        render_scene(scene, overrides, progress)
    }
}
