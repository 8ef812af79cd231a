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
//! [`MotionBlur`] is the format. Its world ([`MotionWorld`]) and render ([`crate::render`]) are
//! generic over the format's materials and lights and over how a world is traced
//! ([`crate::tracer`]), so a later chapter reuses both with materials and tracing of its own.

use std::path::Path;
use std::sync::Arc;

use ch03_antialiasing::scene_file::{
    DEFAULT_SEED, FilmDescription, RenderOverrides, build_world, check_view,
};
use ch04_depth_of_field::DepthOfField;
use ch04_depth_of_field::scene_file::{check_lens, dimensions};
use drt_common::accel::{BvhLayout, GeometryBuilder};
use drt_common::cli::Progress;
use drt_common::limits::check_coordinates;
use drt_common::output::LinearImage;
use drt_common::sampler::Sampler;
use drt_common::scene::describe::{Triple, array_of_tables};
use drt_common::scene::{
    BuildMaterial, DescriptionError, LightDescription, MaterialDescription, MaterialTable, Scene,
    SceneDescription, SceneFormat, ShapeDescription, Table, Tables, optional_by_name,
};
use drt_common::shapes::BoundedShape;
use glam::Vec3;
use serde::{Deserialize, Deserializer};

use crate::MotionBlur;
use crate::geometry::SweptGeometry;
use crate::moving::MovingPrimitive;
use crate::render::render_motion;
use crate::shutter::{Shutter, ShutterError};
use crate::strobe::StrobeInstants;
use crate::tracer::WhittedTracer;
use crate::world::{MotionWorld, MotionWorldOf};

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

/// The `[[moving]]` shapes of a scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct MovingShapes(pub Vec<MovingDescription>);

impl<'de> Deserialize<'de> for MovingShapes {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        array_of_tables(deserializer, "moving").map(Self)
    }
}

impl Table for ShutterDescription {
    const NAME: &'static str = "shutter";
}

impl Table for MovingShapes {
    const NAME: &'static str = "moving";
}

// ANCHOR: format
/// Chapter 05's scene files: chapter 04's, with a `[shutter]` and `[[moving]]` shapes, rendered
/// with a time per ray or strobed.
impl SceneFormat for MotionBlur {
    type Tables = (
        <DepthOfField as SceneFormat>::Tables,
        ShutterDescription,
        MovingShapes,
    );
    type Material = MaterialDescription;
    type Light = LightDescription;
    type World = MotionWorldOf<Self>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        build_motion_world(description, file)
    }

    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        render_motion(
            &scene.description.tables,
            &scene.world,
            &WhittedTracer,
            overrides,
            progress,
        )
    }
}
// ANCHOR_END: format

/// The shutter of a scene: `[shutter]`, or an instant at 0.
///
/// # Errors
/// [`DescriptionError`] at the time at fault, for a time that is not finite or beyond
/// `MAX_TIME`, or a shutter that closes before it opens.
pub fn shutter(tables: &Tables) -> Result<Shutter, DescriptionError> {
    build_shutter(tables.get())
}

/// The number of strobed images, or `None` for a time per ray.
#[must_use]
pub fn strobed_images(tables: &Tables) -> Option<u32> {
    tables.get::<ShutterDescription>().and_then(|s| s.images)
}

/// How the strobed images' instants are chosen: `[shutter] instants`, or the lecture's way.
#[must_use]
pub fn strobe_instants(tables: &Tables) -> StrobeInstants {
    tables
        .get::<ShutterDescription>()
        .and_then(|s| s.instants)
        .unwrap_or_default()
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
pub(crate) fn check_images(images: u32, spp: u32) -> Result<(), String> {
    if images == 0 || !spp.is_multiple_of(images) {
        return Err(format!(
            "{images} strobed images cannot share {spp} samples per pixel: the images must be at \
             least 1 and divide the samples per pixel"
        ));
    }
    Ok(())
}

/// Checks that the pattern and the sampler of the scene accept the `spp/images` samples per pixel
/// of each strobed image.
fn check_image_samples(tables: &Tables, images: u32) -> Result<(), DescriptionError> {
    let film = tables.required::<FilmDescription>();
    let per_image = film.spp / images;
    let seed = film.seed.unwrap_or(DEFAULT_SEED);
    let sampler = film
        .pattern
        .build(per_image, seed)
        .map_err(anyhow::Error::from)
        .and_then(|pattern| Ok(Sampler::new(pattern, dimensions(tables))?));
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

/// Checks and builds the world of `description`: chapter 04's, its moving shapes over the
/// shutter in a swept tree beside the static ones when anything moves; meshes are read from
/// paths relative to `file`.
///
/// Only what moves pays for motion: a shape whose `translate` is zero, or any shape when the
/// shutter opens and closes at once, is a static shape at its first keyframe.
///
/// # Errors
/// [`DescriptionError`] for anything chapter 04 refuses, a shutter time that is not finite or
/// beyond `MAX_TIME`, a shutter that closes before it opens, a strobed image count that does not
/// divide the samples per pixel, instants without images, a moving plane, or a shape that moves
/// out of the supported cube.
pub fn build_motion_world<F: SceneFormat>(
    description: &SceneDescription<F>,
    file: &Path,
) -> Result<MotionWorldOf<F>, DescriptionError>
where
    <F::Material as BuildMaterial>::Material: Clone,
    <F::Light as drt_common::scene::BuildLight>::Light: Clone,
{
    let tables = &description.tables;
    let shutter = shutter(tables)?;
    let images = strobed_images(tables);
    if let Some(images) = images {
        check_images(images, tables.required::<FilmDescription>().spp)
            .map_err(|message| DescriptionError::of_table_key("shutter", "images", message))?;
    }
    let instants = tables.get::<ShutterDescription>().and_then(|s| s.instants);
    if instants.is_some() && images.is_none() {
        let message = "instants only apply to strobed images: add images, or remove instants";
        return Err(DescriptionError::of_table_key(
            "shutter",
            "instants",
            message.into(),
        ));
    }
    let materials = MaterialTable::build(&description.materials)?;
    let mut still = description.clone();
    let mut moving = Vec::new();
    let described = tables.get::<MovingShapes>().map_or(&[][..], |m| &m.0);
    for (index, shape) in described.iter().enumerate() {
        let primitives = build_moving(index, shape, &materials, shutter, file)?;
        // What does not move during the exposure is a static shape at its first keyframe.
        if shutter.is_open() && shape.translate.vec3() != Vec3::ZERO {
            moving.extend(primitives);
        } else {
            still.shapes.push(shape.shape.clone());
        }
    }
    check_view(tables)?;
    let world = build_world(&still, file)?;
    check_lens(tables)?;
    if let Some(images) = images {
        check_image_samples(tables, images)?;
    }
    if moving.is_empty() {
        return Ok(MotionWorld::Still(world));
    }
    let fixed = Arc::new(world.geometry().clone());
    let geometry = SweptGeometry::new(fixed, moving, BvhLayout::default());
    let moving = world
        .with_geometry(geometry)
        .map_err(|e| DescriptionError {
            item: "moving".into(),
            path: vec!["moving".into()],
            key: None,
            message: e.to_string(),
        })?;
    Ok(MotionWorld::Moving(moving))
}
