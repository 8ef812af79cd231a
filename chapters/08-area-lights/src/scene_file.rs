//! Chapter 08's scene files: chapter 07's, with area lights among the `[[lights]]`
//! (`type = "parallelogram"`, `"triangle"`, `"disc"`, `"sphere"` or `"mesh"`, a `radiance`, and
//! optional `two_sided`, `samples` and `sampling`). An area light is both a light that shading
//! points sample and a surface that cameras and mirrors see.
//!
//! A scene of point lights only is chapter 07's, built and traced as there, and renders bit for
//! bit as there.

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
use ch06_refraction::material::GlassMaterial;
use ch07_fuzzy::material::FuzzyMaterial;
use ch07_fuzzy::scene_file::{TracingDescription, build_tracer};
use ch07_fuzzy::tracer::FuzzyTracer;
use drt_common::cli::{Progress, SceneFormat};
use drt_common::output::LinearImage;
use drt_common::scene::describe::{array_of_tables, material_map, shape_list};
use drt_common::scene::{
    BackgroundDescription, DescriptionError, SceneFileError, ShapeDescription, name_the_item,
    parse_toml,
};
use serde::Deserialize;

use crate::emitter::Emitter;
use crate::light_description::SceneLightDescription;
use crate::material::LitMaterial;
use crate::material_description::LitMaterialDescription;
use crate::scene_light::SceneLight;

/// Reads the `[[moving]]` shapes of a scene file.
fn moving_list<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<MovingDescription>, D::Error> {
    array_of_tables(deserializer, "moving")
}

/// Reads the `[[lights]]` of a scene file, points and areas.
fn light_list<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<SceneLightDescription>, D::Error> {
    array_of_tables(deserializer, "lights")
}

/// A chapter 08 scene file, as written: chapter 07's tables with area lights.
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
    /// The materials, by name.
    #[serde(default, deserialize_with = "material_map")]
    pub materials: BTreeMap<String, LitMaterialDescription>,
    /// The static shapes.
    #[serde(default, deserialize_with = "shape_list")]
    pub shapes: Vec<ShapeDescription>,
    /// The shapes that move during the shutter.
    #[serde(default, deserialize_with = "moving_list")]
    pub moving: Vec<MovingDescription>,
    /// The lights, points and areas.
    #[serde(default, deserialize_with = "light_list")]
    pub lights: Vec<SceneLightDescription>,
    /// The background; black when absent.
    pub background: Option<BackgroundDescription>,
}

/// A loaded scene: chapter 05's over chapter 08's materials and lights, and how glass and fuzzy
/// surfaces are traced.
#[derive(Debug, Clone)]
pub struct Scene08 {
    /// The camera, lens, shutter, film and worlds, as chapter 05 builds them.
    pub base: Scene05<LitMaterial, SceneLight>,
    /// How glass and fuzzy surfaces are traced.
    pub tracer: FuzzyTracer,
}

impl Scene08 {
    /// Whether any material is glass or fuzzy: only then is the scene traced with
    /// [`FuzzyTracer`].
    #[must_use]
    pub fn needs_paths(&self) -> bool {
        let materials = self.base.base.base.world.materials();
        materials.iter().any(|m| match m {
            LitMaterial::Fuzzy(m) => {
                m.is_fuzzy() || matches!(m, FuzzyMaterial::Smooth(GlassMaterial::Dielectric(_)))
            }
            LitMaterial::Emitter(_) => false,
        })
    }
}

/// The name of the material of the `index`-th light's surface: not a name a file can give a
/// material of its own, which is a bare key.
fn emitter_name(index: usize) -> String {
    format!("lights[{index}]")
}

impl SceneDescription {
    /// Builds the scene; meshes are read from paths relative to `file`.
    ///
    /// # Errors
    /// [`DescriptionError`] for anything chapter 07 refuses, and an area light whose shape has
    /// no area, whose radiance is negative or whose mesh has no triangles.
    pub fn build(self, file: &Path) -> Result<Scene08, DescriptionError> {
        let tracer = build_tracer(self.tracing.as_ref())?;
        let wrong_side = self
            .tracing
            .as_ref()
            .and_then(|t| t.wrong_side)
            .unwrap_or_default();
        let mut materials: BTreeMap<String, LitMaterialDescription> = self
            .materials
            .into_iter()
            .map(|(name, material)| match material {
                LitMaterialDescription::File(m) => (
                    name,
                    LitMaterialDescription::File(m.with_wrong_side(wrong_side)),
                ),
                emitter @ LitMaterialDescription::Emitter(_) => (name, emitter),
            })
            .collect();
        let mut shapes = self.shapes;
        let mut lights = Vec::with_capacity(self.lights.len());
        for (index, description) in self.lights.iter().enumerate() {
            lights.push(description.build(index, file)?);
            if let SceneLightDescription::Area {
                shape,
                radiance,
                two_sided,
                ..
            } = description
            {
                let emitter = Emitter {
                    radiance: radiance.vec3(),
                    two_sided: *two_sided,
                };
                materials.insert(
                    emitter_name(index),
                    LitMaterialDescription::Emitter(emitter),
                );
                shapes.push(shape.shape_description(emitter_name(index)));
            }
        }
        let base = chapter05::SceneDescription {
            camera: self.camera,
            lens: self.lens,
            shutter: self.shutter,
            film: self.film,
            sampler: self.sampler,
            integrator: self.integrator,
            materials,
            shapes,
            moving: self.moving,
            lights: Vec::new(),
            background: self.background,
        }
        .build(file)?
        .with_lights(lights);
        Ok(Scene08 { base, tracer })
    }
}

/// Parses and builds the scene in `text`, the contents of the scene file `file`.
///
/// # Errors
/// [`SceneFileError::Invalid`] at the file, line and column of what is wrong.
pub fn parse_scene(file: &Path, text: &str) -> Result<Scene08, SceneFileError> {
    let description: SceneDescription =
        parse_toml(file, text).map_err(|e| name_the_item(e, text))?;
    description.build(file).map_err(|e| e.locate(file, text))
}

/// Reads, parses and builds the scene file at `path`.
///
/// # Errors
/// When the file cannot be read, or as [`parse_scene`].
pub fn load_scene(path: &Path) -> anyhow::Result<Scene08> {
    let text = drt_common::input::read_text(path).map_err(SceneFileError::from)?;
    Ok(parse_scene(path, &text)?)
}

/// Renders `scene` with `overrides`: glass and fuzzy surfaces by its tracer, a scene with neither
/// by Whitted's integrator, stepping `progress` once per tile.
///
/// # Errors
/// As chapter 05's `render_scene`.
pub fn render_scene(
    scene: &Scene08,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    if scene.needs_paths() {
        render_scene_with(&scene.base, &scene.tracer, overrides, progress)
    } else {
        render_scene_with(&scene.base, &WhittedTracer, overrides, progress)
    }
}

/// Chapter 08's scene-file format, for the shared `render` command.
#[derive(Debug, Clone, Copy)]
pub struct Format;

impl SceneFormat for Format {
    type Scene = Scene08;

    fn load(path: &Path) -> anyhow::Result<Scene08> {
        load_scene(path)
    }

    fn render(
        scene: &Scene08,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        render_scene(scene, overrides, progress)
    }
}
