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
use drt_common::light::PointLight;
use drt_common::limits::check_coordinates;
use drt_common::material::WhittedMaterial;
use drt_common::output::LinearImage;
use drt_common::sampler::Sampler;
use drt_common::scene::{
    DescriptionError, KeyPath, MaterialTable, PointLightDescription, Scene, SceneDescription,
    SceneFormat, Tables, WhittedMaterials,
};
use drt_common::shapes::BoundedShape;
use glam::Vec3;

use crate::MotionBlur;
use crate::geometry::SweptGeometry;
use crate::moving::MovingPrimitive;
use crate::render::render_motion;
use crate::shutter::Shutter;
use crate::tracer::WhittedTracer;
use crate::world::MotionWorld;

pub use crate::tables::{
    MovingDescription, ShutterDescription, check_images, shutter, strobe_instants, strobed_images,
};

// ANCHOR: format
/// Chapter 05's scene files: chapter 04's, with a `[shutter]` and `[[moving]]` shapes, rendered
/// with a time per ray or strobed.
impl SceneFormat for MotionBlur {
    type Tables = (
        <DepthOfField as SceneFormat>::Tables,
        ShutterDescription,
        Vec<MovingDescription>,
    );
    type Material = WhittedMaterial;
    type Materials = WhittedMaterials;
    type Light = PointLight;
    type Lights = PointLightDescription;
    type World = MotionWorld<Self>;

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
    let path = KeyPath::item("moving", index);
    let mut builder = GeometryBuilder::new();
    let shape = &moving.shape;
    shape.build_into(&mut builder, materials, file, path.clone().key("shape"))?;
    if builder.planes_len() > 0 {
        let message = "a plane is unbounded and cannot move: a keyframe needs a sphere, triangle, \
                       parallelogram, disc or mesh";
        let shape_path = path.key("shape");
        let kind = Some(shape.shape.kind());
        return Err(DescriptionError::new(shape_path, kind, message.into()).at_key("type"));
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
                DescriptionError::new(path.clone(), None, e.to_string()).at_key("translate")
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
) -> Result<MotionWorld<F>, DescriptionError> {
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
    let materials = MaterialTable::build(&description.materials, file)?;
    let mut still = description.clone();
    let mut moving = Vec::new();
    for (index, shape) in tables.list::<MovingDescription>().iter().enumerate() {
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
        .map_err(|e| DescriptionError::of_table("moving", e.to_string()))?;
    Ok(MotionWorld::Moving(moving))
}
