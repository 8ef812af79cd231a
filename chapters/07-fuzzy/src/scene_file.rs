//! Chapter 07's scene files: chapter 06's, with fuzzy surfaces among the materials (`fuzz` on a
//! `mirror` or a `dielectric`, and `type = "microfacet"`) and two more keys in `[tracing]`:
//! `wrong_side` (`ignore`, the lecture's rule, or `resample`) and `perturbations`, the rays a
//! camera ray's first fuzzy hit splits into. `rays` may be left out there: the Fresnel choice.
//!
//! A scene with neither glass nor fuzz is traced by Whitted's integrator, as chapter 05 traces
//! it; one with glass and no fuzz as chapter 06 traces it. Both render bit for bit as there.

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
use ch06_refraction::integrator::{Termination, Tracing};
use ch06_refraction::material::GlassMaterial;
use ch06_refraction::scene_file::Rays;
use ch06_refraction::tracer::GlassTracer;
use drt_common::cli::{Progress, SceneFormat};
use drt_common::output::LinearImage;
use drt_common::scene::describe::{array_of_tables, light_list, material_map, shape_list};
use drt_common::scene::{
    BackgroundDescription, DescriptionError, LightDescription, SceneFileError, ShapeDescription,
    name_the_item, optional_by_name, parse_toml,
};
use serde::Deserialize;

use crate::fuzz::WrongSide;
use crate::material::FuzzyMaterial;
use crate::material_description::FuzzyMaterialDescription;
use crate::tracer::FuzzyTracer;

/// The most perturbed rays a first fuzzy hit may split into.
pub const MAX_PERTURBATIONS: u32 = 64;

/// The `[tracing]` table: chapter 06's keys, and the fuzzy surfaces'.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "the [tracing] table: optional rays, termination, wrong_side and perturbations"
)]
pub struct TracingDescription {
    /// Which rays a dielectric hit traces; the Fresnel choice when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub rays: Option<Rays>,
    /// How paths end; Russian roulette when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub termination: Option<Termination>,
    /// What a perturbed ray on the wrong side does; ignored when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub wrong_side: Option<WrongSide>,
    /// The rays a camera ray's first fuzzy hit splits into; 1 when absent.
    pub perturbations: Option<u32>,
}

/// Reads the `[[moving]]` shapes of a scene file.
fn moving_list<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<MovingDescription>, D::Error> {
    array_of_tables(deserializer, "moving")
}

/// A chapter 07 scene file, as written: chapter 06's tables with fuzzy materials.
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
    /// How glass and fuzzy surfaces are traced.
    pub tracing: Option<TracingDescription>,
    /// The materials, glass and fuzzy ones among them, by name.
    #[serde(default, deserialize_with = "material_map")]
    pub materials: BTreeMap<String, FuzzyMaterialDescription>,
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

/// A loaded scene: chapter 05's over fuzzy materials, and how they are traced.
#[derive(Debug, Clone)]
pub struct Scene07 {
    /// The camera, lens, shutter, film and worlds, as chapter 05 builds them.
    pub base: Scene05<FuzzyMaterial>,
    /// How glass and fuzzy surfaces are traced.
    pub tracer: FuzzyTracer,
}

impl Scene07 {
    /// Whether any material is glass or fuzzy: only then is the scene traced with
    /// [`FuzzyTracer`].
    #[must_use]
    pub fn needs_paths(&self) -> bool {
        let materials = self.base.base.base.world.materials();
        materials.iter().any(|m| {
            m.is_fuzzy() || matches!(m, FuzzyMaterial::Smooth(GlassMaterial::Dielectric(_)))
        })
    }
}

/// The tracer `[tracing]` asks for.
///
/// # Errors
/// [`DescriptionError`] at `[tracing] perturbations` when it is out of range, or above 1 for
/// the ray tree.
pub fn build_tracer(tracing: Option<&TracingDescription>) -> Result<FuzzyTracer, DescriptionError> {
    let rays = tracing.and_then(|t| t.rays).unwrap_or_default();
    let perturbations = tracing.and_then(|t| t.perturbations).unwrap_or(1);
    let refuse = |message| {
        Err(DescriptionError::of_table_key(
            "tracing",
            "perturbations",
            message,
        ))
    };
    if !(1..=MAX_PERTURBATIONS).contains(&perturbations) {
        return refuse(format!(
            "{perturbations} perturbed rays: between 1 and {MAX_PERTURBATIONS}"
        ));
    }
    if perturbations > 1 && rays == Rays::Both {
        return refuse(
            "the ray tree already traces every branch: split only single paths (rays = \"half\" \
             or \"fresnel\")"
                .to_owned(),
        );
    }
    let tracing_of: Tracing = rays.tracing();
    Ok(FuzzyTracer {
        glass: GlassTracer {
            tracing: tracing_of,
            termination: tracing.and_then(|t| t.termination).unwrap_or_default(),
        },
        perturbations,
    })
}

impl SceneDescription {
    /// Builds the scene; meshes are read from paths relative to `file`.
    ///
    /// # Errors
    /// [`DescriptionError`] for anything chapter 06 refuses, a fuzz that is negative or not
    /// finite, and a number of perturbed rays out of range.
    pub fn build(self, file: &Path) -> Result<Scene07, DescriptionError> {
        let tracer = build_tracer(self.tracing.as_ref())?;
        let wrong_side = self
            .tracing
            .as_ref()
            .and_then(|t| t.wrong_side)
            .unwrap_or_default();
        let materials = self
            .materials
            .into_iter()
            .map(|(name, material)| (name, material.with_wrong_side(wrong_side)))
            .collect();
        let base = chapter05::SceneDescription {
            camera: self.camera,
            lens: self.lens,
            shutter: self.shutter,
            film: self.film,
            sampler: self.sampler,
            integrator: self.integrator,
            materials,
            shapes: self.shapes,
            moving: self.moving,
            lights: self.lights,
            background: self.background,
        }
        .build(file)?;
        Ok(Scene07 { base, tracer })
    }
}

/// Parses and builds the scene in `text`, the contents of the scene file `file`.
///
/// # Errors
/// [`SceneFileError::Invalid`] at the file, line and column of what is wrong.
pub fn parse_scene(file: &Path, text: &str) -> Result<Scene07, SceneFileError> {
    let description: SceneDescription =
        parse_toml(file, text).map_err(|e| name_the_item(e, text))?;
    description.build(file).map_err(|e| e.locate(file, text))
}

/// Reads, parses and builds the scene file at `path`.
///
/// # Errors
/// When the file cannot be read, or as [`parse_scene`].
pub fn load_scene(path: &Path) -> anyhow::Result<Scene07> {
    let text = drt_common::input::read_text(path).map_err(SceneFileError::from)?;
    Ok(parse_scene(path, &text)?)
}

/// Renders `scene` with `overrides`: fuzzy surfaces and glass by its tracer, a scene with neither
/// as chapter 05 renders it, stepping `progress` once per tile.
///
/// # Errors
/// As chapter 05's `render_scene`.
pub fn render_scene(
    scene: &Scene07,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    if scene.needs_paths() {
        render_scene_with(&scene.base, &scene.tracer, overrides, progress)
    } else {
        render_scene_with(&scene.base, &WhittedTracer, overrides, progress)
    }
}

/// Chapter 07's scene-file format, for the shared `render` command.
#[derive(Debug, Clone, Copy)]
pub struct Format;

impl SceneFormat for Format {
    type Scene = Scene07;

    fn load(path: &Path) -> anyhow::Result<Scene07> {
        load_scene(path)
    }

    fn render(
        scene: &Scene07,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        render_scene(scene, overrides, progress)
    }
}
