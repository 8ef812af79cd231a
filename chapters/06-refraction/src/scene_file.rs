//! Chapter 06's scene files: chapter 05's, with glass among the materials
//! (`type = "dielectric"`, `eta`, an optional `fresnel`) and an optional `[tracing]` table that
//! says which rays a dielectric hit traces (`rays`, the Fresnel choice when absent) and how
//! paths end (`termination`, Russian roulette when absent).
//!
//! A scene without glass pays nothing for it: it is traced as chapter 05 traces it, by Whitted's
//! integrator, and renders bit for bit as there. A chapter 05 file has neither glass nor
//! `[tracing]`.

use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch05_motion_blur::MotionBlur;
use ch05_motion_blur::render::render_motion;
use ch05_motion_blur::scene_file::build_motion_world;
use ch05_motion_blur::tracer::{Tracer, WhittedTracer};
use ch05_motion_blur::world::MotionWorld;
use drt_common::cli::Progress;
use drt_common::light::PointLight;
use drt_common::output::LinearImage;
use drt_common::scene::{
    DescriptionError, Keys, PointLightDescription, ReadError, Scene, SceneDescription, SceneFormat,
    Table, Tables,
};

use crate::Refraction;
use crate::integrator::{Termination, Tracing};
use crate::material::GlassMaterial;
use crate::material_description::DielectricDescription;
use crate::surface::PathMaterial;
use crate::tracer::GlassTracer;

/// The `[tracing]` table: which rays a dielectric hit traces, and how paths end.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct TracingDescription {
    /// Which rays a dielectric hit traces; the Fresnel choice when absent.
    pub rays: Tracing,
    /// How paths end; Russian roulette when absent.
    pub termination: Termination,
}

impl Table for TracingDescription {
    const NAME: &'static str = "tracing";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            rays: keys.optional_by_name("rays")?.unwrap_or_default(),
            termination: keys.optional_by_name("termination")?.unwrap_or_default(),
        })
    }
}

// ANCHOR: format
/// Chapter 06's scene files: chapter 05's, with glass among the materials and a `[tracing]`
/// table, glass traced by [`GlassTracer`].
impl SceneFormat for Refraction {
    type Tables = (<MotionBlur as SceneFormat>::Tables, TracingDescription);
    type Material = GlassMaterial;
    type Materials = (
        <MotionBlur as SceneFormat>::Materials,
        DielectricDescription,
    );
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
        let tracer = glass_tracer(&scene.description.tables);
        render_paths(scene, &tracer, overrides, progress)
    }
}
// ANCHOR_END: format

/// Renders `scene` with `tracer` when any of its materials sends paths on, and as chapter 05
/// renders it, by Whitted's integrator, when none does.
///
/// # Errors
/// As chapter 05's render.
pub fn render_paths<F>(
    scene: &Scene<F>,
    tracer: &impl Tracer<F>,
    overrides: &RenderOverrides,
    progress: &Progress,
) -> anyhow::Result<LinearImage>
where
    F: SceneFormat<World = MotionWorld<F>>,
    F::Material: PathMaterial,
{
    let (tables, world) = (&scene.description.tables, &scene.world);
    if needs_paths(world.materials()) {
        render_motion(tables, world, tracer, overrides, progress)
    } else {
        render_motion(tables, world, &WhittedTracer, overrides, progress)
    }
}

/// Whether any of `materials` only sends paths on (glass, and a later chapter's surfaces that
/// blur): only then is a scene traced by a path tracer of this chapter's kind, and a scene
/// without renders as chapter 05 renders it.
#[must_use]
pub fn needs_paths<M: PathMaterial>(materials: &[M]) -> bool {
    materials.iter().any(PathMaterial::sends_paths_on)
}

/// The tracer `[tracing]` asks for: the Fresnel choice with Russian roulette when absent.
#[must_use]
pub fn glass_tracer(tables: &Tables) -> GlassTracer {
    let tracing = tables.get::<TracingDescription>().copied();
    let TracingDescription { rays, termination } = tracing.unwrap_or_default();
    GlassTracer {
        tracing: rays,
        termination,
    }
}
