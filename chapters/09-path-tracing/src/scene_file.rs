//! Chapter 09's scene files: chapter 08's, and a `[path]` table that path traces the scene:
//! `estimator` (`bsdf`, `nee` or `mis`, the last when absent) and `roulette_depth`, the depth
//! from which Russian roulette may end a path (0 when absent: from the camera ray's hit on, as
//! chapter 06's roulette). `[integrator] max_depth` is the depth cap, counted as chapter 08
//! counts it; `[tracing] termination = "depth"` turns roulette off, and `rays` chooses glass's
//! ray as in chapter 06 (a path follows one: `both` is refused).
//!
//! A scene without `[path]` is chapter 08's, built and traced as there, and renders bit for bit
//! as there.

use std::path::Path;

use ch03_antialiasing::scene_file::{RenderOverrides, max_depth};
use ch05_motion_blur::render::render_motion;
use ch05_motion_blur::scene_file::build_motion_world;
use ch05_motion_blur::world::MotionWorld;
use ch06_refraction::integrator::{Termination, Tracing};
use ch06_refraction::scene_file::{TracingDescription as GlassTracing, render_paths};
use ch07_fuzzy::scene_file::{TracingDescription, build_tracer};
use ch08_area_lights::AreaLights;
use ch08_area_lights::scene_file::with_light_surfaces_of;
use ch08_area_lights::scene_light::SceneLight;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::{
    DescriptionError, Keys, ReadError, Scene, SceneDescription, SceneFormat, Table, Tables,
    build_lights,
};

use crate::PathTracing;
use crate::estimator::Estimator;
use crate::integrator::PathSettings;
use crate::light_surface::LightSurface;
use crate::material::TracedMaterial;
use crate::tracer::PathTracer;

/// The `[path]` table: the scene is path traced, by `estimator`, roulette from `roulette_depth`.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PathDescription {
    /// Which strategies find the light arriving straight from the lights; MIS when absent.
    pub estimator: Estimator,
    /// The depth of the first vertex at which roulette may end a path; 0 when absent.
    pub roulette_depth: u32,
}

impl Table for PathDescription {
    const NAME: &'static str = "path";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            estimator: keys.optional_by_name("estimator")?.unwrap_or_default(),
            roulette_depth: keys.optional("roulette_depth")?.unwrap_or(0),
        })
    }
}

// ANCHOR: format
/// Chapter 09's scene files: chapter 08's, and a `[path]` table that path traces the scene with
/// [`PathTracer`]; each area light's surface knows its light.
impl SceneFormat for PathTracing {
    type Tables = (<AreaLights as SceneFormat>::Tables, PathDescription);
    type Material = TracedMaterial;
    type Materials = <AreaLights as SceneFormat>::Materials;
    type Light = SceneLight;
    type Lights = <AreaLights as SceneFormat>::Lights;
    type World = MotionWorld<Self>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        build_tracer(&description.tables)?;
        path_tracer(&description.tables)?;
        build_lights(&description.lights, file)?;
        let described = with_light_surfaces_of(description, |light, area| LightSurface {
            emitter: area.emitter(),
            light,
        });
        build_motion_world(&described, file)
    }

    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        let tables = &scene.description.tables;
        match path_tracer(tables)? {
            Some(tracer) => render_motion(tables, &scene.world, &tracer, overrides, progress),
            None => render_paths(scene, &build_tracer(tables)?, overrides, progress),
        }
    }
}
// ANCHOR_END: format

/// The path tracer `[path]` asks for, with `[tracing]`'s ray choice and termination; `None`
/// without `[path]`, for a scene traced as chapter 08 traces it.
///
/// # Errors
/// [`DescriptionError`] for the ray tree (`[tracing] rays = "both"`) or split rays
/// (`perturbations` above 1), which a path does not follow, and for a `roulette_depth` beyond
/// `max_depth`, which no path would reach.
pub fn path_tracer(tables: &Tables) -> Result<Option<PathTracer>, DescriptionError> {
    let Some(path) = tables.get::<PathDescription>().copied() else {
        return Ok(None);
    };
    let TracingDescription {
        glass: GlassTracing { rays, termination },
        perturbations,
        ..
    } = tables
        .get::<TracingDescription>()
        .copied()
        .unwrap_or_default();
    let choice = match rays {
        Tracing::Choose(choice) => choice,
        Tracing::Both => {
            return Err(DescriptionError::of_table_key(
                "tracing",
                "rays",
                "a path follows one ray at glass: choose it with rays = \"half\" or \"fresnel\" \
                 (the ray tree, \"both\", is chapter 06's)"
                    .into(),
            ));
        }
    };
    if perturbations > 1 {
        return Err(DescriptionError::of_table_key(
            "tracing",
            "perturbations",
            format!(
                "{perturbations} perturbed rays: a path follows one ray at a fuzzy surface, and \
                 its samples estimate the blur (splitting is chapter 07's)"
            ),
        ));
    }
    let depth = max_depth(tables);
    let roulette_depth = (termination == Termination::Roulette).then_some(path.roulette_depth);
    if let Some(from) = roulette_depth
        && from > depth
    {
        return Err(DescriptionError::of_table_key(
            "path",
            "roulette_depth",
            format!(
                "roulette from depth {from}, beyond max_depth = {depth}: no path reaches it; \
                 lower it, or end paths at the cap alone with [tracing] termination = \"depth\""
            ),
        ));
    }
    Ok(Some(PathTracer {
        settings: PathSettings {
            estimator: path.estimator,
            choice,
            roulette_depth,
        },
    }))
}
