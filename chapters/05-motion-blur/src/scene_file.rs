//! Chapter 05's scene files: chapter 04's, plus an optional `[shutter]` (when it opens and
//! closes, whether the image is strobed, and at which instants) and `[[moving]]` shapes, each a
//! shape of chapter 03's kinds (`[moving.shape]`) with the `translate` that takes it from its
//! keyframe at `t0` (the shape as written) to its keyframe at `t1`.
//!
//! Only what moves pays for motion. A scene with no `[[moving]]` shape, a shutter that opens and
//! closes at once, or shapes that do not move (`translate = [0, 0, 0]`) is a static scene: its
//! shapes all go into chapter 03's geometry and it renders as chapter 04 renders it — the same
//! lens over the same world, no time drawn — bit for bit. A chapter 04 file has neither table.
//!
//! The description is generic over its materials' description `D`, and the render over how a
//! world is traced ([`crate::tracer`]), so a later chapter reuses both with materials and
//! tracing of its own.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use ch03_antialiasing::scene_file::{
    CameraDescription, DEFAULT_SEED, FilmDescription, IntegratorDescription, RenderOverrides,
    render_world,
};
use ch04_depth_of_field::scene_file::{
    self as chapter04, LensDescription, SamplerDescription, Scene04,
};
use drt_common::accel::{BvhLayout, GeometryBuilder};
use drt_common::cli::{Progress, SceneFormat};
use drt_common::integrator::Whitted;
use drt_common::light::{Light, PointLight};
use drt_common::limits::check_coordinates;
use drt_common::material::{Material, WhittedMaterial};
use drt_common::output::LinearImage;
use drt_common::sampler::Sampler;
use drt_common::scene::describe::{Triple, array_of_tables, light_list, material_map, shape_list};
use drt_common::scene::{
    BackgroundDescription, BuildMaterial, DescriptionError, LightDescription, MaterialDescription,
    MaterialTable, SceneFileError, ShapeDescription, name_the_item, optional_by_name, parse_toml,
};
use drt_common::shapes::BoundedShape;
use glam::Vec3;
use serde::Deserialize;

use crate::camera::ShutterCamera;
use crate::geometry::SweptGeometry;
use crate::moving::MovingPrimitive;
use crate::shutter::{Shutter, ShutterError};
use crate::strobe::{StrobeInstants, render_strobed};
use crate::tracer::{Tracer, WhittedTracer};

/// The shutter as a scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "the [shutter] table: open, close and an optional images and instants"
)]
pub struct ShutterDescription {
    /// When the shutter opens, `t0`.
    pub open: f32,
    /// When it closes, `t1 ≥ t0`.
    pub close: f32,
    /// Strobed: this many images, each at one instant, superimposed; a time per ray when absent.
    pub images: Option<u32>,
    /// How the strobed images' instants are chosen, by name; the lecture's random instants when
    /// absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub instants: Option<StrobeInstants>,
}

/// A moving shape as a scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a moving shape: translate and its shape, written [[moving]] and [moving.shape]"
)]
pub struct MovingDescription {
    /// How far the shape moves from the shutter's opening to its closing.
    pub translate: Triple,
    /// The shape at its keyframe when the shutter opens.
    pub shape: ShapeDescription,
}

/// Reads the `[[moving]]` shapes of a scene file.
fn moving_list<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<MovingDescription>, D::Error> {
    array_of_tables(deserializer, "moving")
}

/// A chapter 05 scene file, as written: chapter 04's tables, `[shutter]` and `[[moving]]`, its
/// materials described by `D`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(
    bound(deserialize = "D: Deserialize<'de>"),
    deny_unknown_fields,
    expecting = "a scene: [camera], [film] and optional [lens], [shutter], [sampler], \
                 [integrator], [materials.NAME], [[shapes]], [[moving]], [[lights]], [background]"
)]
pub struct SceneDescription<D = MaterialDescription> {
    /// The pinhole camera the lens sits on.
    pub camera: CameraDescription,
    /// The lens; closed (the pinhole) when absent.
    pub lens: Option<LensDescription>,
    /// The shutter; an instant at time 0 when absent.
    pub shutter: Option<ShutterDescription>,
    /// The film.
    pub film: FilmDescription,
    /// The sampler; following the film's pattern when absent.
    pub sampler: Option<SamplerDescription>,
    /// The integrator's settings.
    pub integrator: Option<IntegratorDescription>,
    /// The materials, by name.
    #[serde(default, deserialize_with = "material_map")]
    pub materials: BTreeMap<String, D>,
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

/// The world of a scene whose shapes move: chapter 03's materials and lights over the static
/// geometry and the moving shapes' swept tree.
pub type MovingWorld<M = WhittedMaterial, L = PointLight> = Whitted<M, L, SweptGeometry>;

/// A loaded scene: chapter 04's, its shutter, and the moving world when something moves.
#[derive(Debug, Clone)]
pub struct Scene05<M = WhittedMaterial, L = PointLight> {
    /// The camera, lens, film and static world, as chapter 04 builds them.
    pub base: Scene04<M, L>,
    /// The shutter interval.
    pub shutter: Shutter,
    /// The number of strobed images, or `None` for a time per ray.
    pub images: Option<u32>,
    /// How the strobed images' instants are chosen.
    pub instants: StrobeInstants,
    /// The world with its moving shapes, or `None` for a static scene.
    pub motion: Option<MovingWorld<M, L>>,
}

impl<M, L> Scene05<M, L> {
    /// The same scene lit by `lights` instead (a later chapter's own), in the static world and
    /// the moving one alike.
    #[must_use]
    pub fn with_lights<K: Clone>(self, lights: Vec<K>) -> Scene05<M, K> {
        Scene05 {
            motion: self.motion.map(|world| world.with_lights(lights.clone())),
            base: self.base.with_lights(lights),
            shutter: self.shutter,
            images: self.images,
            instants: self.instants,
        }
    }
}

/// The shutter of `description`, or an instant at 0.
fn build_shutter(description: Option<&ShutterDescription>) -> Result<Shutter, DescriptionError> {
    let Some(s) = description else {
        return Shutter::instant(0.0)
            .map_err(|e| DescriptionError::of_table_key("shutter", "open", e.to_string()));
    };
    Shutter::new(s.open, s.close).map_err(|e| {
        let key = match e {
            ShutterError::Time(_) if Shutter::instant(s.open).is_err() => "open",
            _ => "close",
        };
        DescriptionError::of_table_key("shutter", key, e.to_string())
    })
}

/// Checks that `images` strobed images can share `spp` samples per pixel.
fn check_images(images: u32, spp: u32) -> Result<(), String> {
    if images == 0 || !spp.is_multiple_of(images) {
        return Err(format!(
            "{images} strobed images cannot share {spp} samples per pixel: the images must be at \
             least 1 and divide the samples per pixel"
        ));
    }
    Ok(())
}

/// Checks that the pattern and the sampler of `base` accept the `spp/images` samples per pixel
/// of each strobed image.
fn check_image_samples<M, L>(base: &Scene04<M, L>, images: u32) -> Result<(), DescriptionError> {
    let film = &base.base.film;
    let per_image = film.spp / images;
    let seed = film.seed.unwrap_or(DEFAULT_SEED);
    let sampler = film
        .pattern
        .build(per_image, seed)
        .map_err(anyhow::Error::from)
        .and_then(|pattern| Ok(Sampler::new(pattern, base.dimensions)?));
    sampler.map(|_| ()).map_err(|e| {
        let message =
            format!("each of the {images} strobed images takes {per_image} samples per pixel: {e}");
        DescriptionError::of_table_key("shutter", "images", message)
    })
}

/// The primitives of moving shape `index`, each with its material, moving over `shutter`.
fn build_moving<M>(
    index: usize,
    moving: &MovingDescription,
    materials: &MaterialTable<M>,
    shutter: Shutter,
    file: &Path,
) -> Result<Vec<(MovingPrimitive, u32)>, DescriptionError> {
    let item = format!("moving[{index}] ({})", moving.shape.kind());
    let path: Vec<String> = vec!["moving".into(), index.to_string()];
    let shape_path = [path.clone(), vec!["shape".into()]].concat();
    let mut builder = GeometryBuilder::new();
    let shape = &moving.shape;
    shape.build_into(
        &mut builder,
        materials,
        file,
        item.clone(),
        shape_path.clone(),
    )?;
    if builder.planes_len() > 0 {
        return Err(DescriptionError {
            item,
            path: shape_path,
            key: Some("type"),
            message: "a plane is unbounded and cannot move: a keyframe needs a sphere, triangle, \
                      parallelogram, disc or mesh"
                .into(),
        });
    }
    let motion = moving.translate.vec3();
    let primitives: Vec<_> = builder
        .primitives()
        .map(|(primitive, material)| (MovingPrimitive::new(primitive, motion, shutter), material))
        .collect();
    for (primitive, _) in &primitives {
        let swept = primitive.bounds();
        for corner in [swept.min, swept.max] {
            check_coordinates("a point the shape moves through, at", corner).map_err(|e| {
                DescriptionError {
                    item: item.clone(),
                    path: path.clone(),
                    key: Some("translate"),
                    message: e.to_string(),
                }
            })?;
        }
    }
    Ok(primitives)
}

impl<D: BuildMaterial> SceneDescription<D>
where
    D::Material: Clone,
{
    /// Builds the scene; meshes are read from paths relative to `file`.
    ///
    /// # Errors
    /// [`DescriptionError`] for anything chapter 04 refuses, a shutter time that is not finite
    /// or beyond `MAX_TIME`, a shutter that closes before it opens, a strobed image count that
    /// does not divide the samples per pixel, instants without images, a moving plane, or a
    /// shape that moves out of the supported cube.
    pub fn build(self, file: &Path) -> Result<Scene05<D::Material>, DescriptionError> {
        let shutter = build_shutter(self.shutter.as_ref())?;
        let images = self.shutter.as_ref().and_then(|s| s.images);
        if let Some(images) = images {
            check_images(images, self.film.spp)
                .map_err(|message| DescriptionError::of_table_key("shutter", "images", message))?;
        }
        let instants = self.shutter.as_ref().and_then(|s| s.instants);
        if instants.is_some() && images.is_none() {
            let message = "instants only apply to strobed images: add images, or remove instants";
            return Err(DescriptionError::of_table_key(
                "shutter",
                "instants",
                message.into(),
            ));
        }
        let materials = MaterialTable::build(&self.materials)?;
        let mut shapes = self.shapes;
        let mut moving = Vec::new();
        for (index, description) in self.moving.into_iter().enumerate() {
            let primitives = build_moving(index, &description, &materials, shutter, file)?;
            // What does not move during the exposure is a static shape at its first keyframe.
            if shutter.is_open() && description.translate.vec3() != Vec3::ZERO {
                moving.extend(primitives);
            } else {
                shapes.push(description.shape);
            }
        }
        let base = chapter04::SceneDescription {
            camera: self.camera,
            lens: self.lens,
            film: self.film,
            sampler: self.sampler,
            integrator: self.integrator,
            materials: self.materials,
            shapes,
            lights: self.lights,
            background: self.background,
        }
        .build(file)?;
        if let Some(images) = images {
            check_image_samples(&base, images)?;
        }
        let motion = if moving.is_empty() {
            None
        } else {
            let fixed = Arc::new(base.base.world.geometry().clone());
            let geometry = SweptGeometry::new(fixed, moving, BvhLayout::default());
            let world = base.base.world.with_geometry(geometry);
            Some(world.map_err(|e| DescriptionError {
                item: "moving".into(),
                path: vec!["moving".into()],
                key: None,
                message: e.to_string(),
            })?)
        };
        Ok(Scene05 {
            base,
            shutter,
            images,
            instants: instants.unwrap_or_default(),
            motion,
        })
    }
}

/// Parses and builds the scene in `text`, the contents of the scene file `file`.
///
/// # Errors
/// [`SceneFileError::Invalid`] at the file, line and column of what is wrong, as chapter 04's.
pub fn parse_scene(file: &Path, text: &str) -> Result<Scene05, SceneFileError> {
    let description: SceneDescription =
        parse_toml(file, text).map_err(|e| name_the_item(e, text))?;
    description.build(file).map_err(|e| e.locate(file, text))
}

/// Reads, parses and builds the scene file at `path`.
///
/// # Errors
/// When the file cannot be read, or as [`parse_scene`].
pub fn load_scene(path: &Path) -> anyhow::Result<Scene05> {
    let text = drt_common::input::read_text(path).map_err(SceneFileError::from)?;
    Ok(parse_scene(path, &text)?)
}

/// Renders `scene` with `overrides`: a static scene as chapter 04 does, a moving one with a time
/// per ray over the swept tree, or strobed, stepping `progress` once per tile.
///
/// # Errors
/// As chapter 04's `render_scene`, and when the strobed images do not divide the overridden
/// samples per pixel.
pub fn render_scene(
    scene: &Scene05,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    render_scene_with(scene, &WhittedTracer, overrides, progress)
}

/// As [`render_scene`], every world of the scene traced by `tracer`: how a later chapter renders
/// this chapter's scenes its own way.
///
/// # Errors
/// As [`render_scene`].
pub fn render_scene_with<M: Material + Clone, L: Light + Clone, T: Tracer<M, L>>(
    scene: &Scene05<M, L>,
    tracer: &T,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    let (view, dimensions) = (&scene.base.base, scene.base.dimensions);
    let Some(world) = &scene.motion else {
        let lens = |pinhole| Ok(scene.base.thin_lens(pinhole)?);
        let integrator = tracer.integrator(&view.world);
        return render_world(view, overrides, dimensions, lens, &integrator, progress);
    };
    if let Some(images) = scene.images {
        let spp = overrides.spp.unwrap_or(view.film.spp);
        check_images(images, spp).map_err(anyhow::Error::msg)?;
        return render_strobed(scene, world, tracer, images, overrides, progress);
    }
    let camera = |pinhole| {
        Ok(ShutterCamera::new(
            scene.base.thin_lens(pinhole)?,
            scene.shutter,
        ))
    };
    let integrator = tracer.integrator(world);
    render_world(view, overrides, dimensions, camera, &integrator, progress)
}

/// Chapter 05's scene-file format, for the shared `render` command.
#[derive(Debug, Clone, Copy)]
pub struct Format;

impl SceneFormat for Format {
    type Scene = Scene05;

    fn load(path: &Path) -> anyhow::Result<Scene05> {
        load_scene(path)
    }

    fn render(
        scene: &Scene05,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        render_scene(scene, overrides, progress)
    }
}
