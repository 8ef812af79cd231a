//! Chapter 07's scene files: chapter 06's, with fuzzy surfaces among the materials (`fuzz` on a
//! `mirror` or a `dielectric`, and `type = "microfacet"`) and two more keys in `[tracing]`:
//! `wrong_side` (`ignore`, the lecture's rule, or `resample`) and `perturbations`, the rays a
//! camera ray's first fuzzy hit splits into. `rays` may be left out there: the Fresnel choice.
//!
//! A scene with neither glass nor fuzz is traced by Whitted's integrator, as chapter 05 traces
//! it; one with glass and no fuzz as chapter 06 traces it. Both render bit for bit as there.

use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch05_motion_blur::MotionBlur;
use ch05_motion_blur::render::render_motion;
use ch05_motion_blur::scene_file::build_motion_world;
use ch05_motion_blur::tracer::WhittedTracer;
use ch05_motion_blur::world::MotionWorld;
use ch06_refraction::Refraction;
use ch06_refraction::integrator::{Termination, Tracing};
use ch06_refraction::scene_file::needs_paths;
use ch06_refraction::tracer::GlassTracer;
use drt_common::cli::Progress;
use drt_common::light::PointLight;
use drt_common::output::LinearImage;
use drt_common::scene::{
    DescriptionError, PointLightDescription, Scene, SceneDescription, SceneFormat, Table, Tables,
    optional_by_name,
};
use serde::Deserialize;

use crate::Fuzzy;
use crate::fuzz::WrongSide;
use crate::material::FuzzyMaterial;
use crate::material_description::{
    FuzzyDielectricDescription, FuzzyMirrorDescription, MicrofacetDescription,
};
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
    pub rays: Option<Tracing>,
    /// How paths end; Russian roulette when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub termination: Option<Termination>,
    /// What a perturbed ray on the wrong side does; ignored when absent.
    #[serde(default, deserialize_with = "optional_by_name")]
    pub wrong_side: Option<WrongSide>,
    /// The rays a camera ray's first fuzzy hit splits into; 1 when absent.
    pub perturbations: Option<u32>,
}

impl Table for TracingDescription {
    const NAME: &'static str = "tracing";
}

// ANCHOR: format
/// Chapter 07's scene files: chapter 06's, with fuzzy surfaces among the materials and two more
/// keys in `[tracing]` (chapter 05's tables, and `[tracing]` read with them), fuzzy surfaces and
/// glass traced by [`FuzzyTracer`].
impl SceneFormat for Fuzzy {
    type Tables = (<MotionBlur as SceneFormat>::Tables, TracingDescription);
    type Material = FuzzyMaterial;
    type Materials = (
        <Refraction as SceneFormat>::Materials,
        FuzzyMirrorDescription,
        FuzzyDielectricDescription,
        MicrofacetDescription,
    );
    type Light = PointLight;
    type Lights = PointLightDescription;
    type World = MotionWorld<Self>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        build_tracer(description.table())?;
        build_motion_world(&with_wrong_side(description), file)
    }

    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        let tables = &scene.description.tables;
        if needs_paths(scene.world.materials()) {
            let tracer = build_tracer(tables.get())?;
            render_motion(tables, &scene.world, &tracer, overrides, progress)
        } else {
            render_motion(tables, &scene.world, &WhittedTracer, overrides, progress)
        }
    }
}
// ANCHOR_END: format

/// `description` with its fuzzy materials' perturbed rays on the wrong side handled as
/// `[tracing] wrong_side` says.
#[must_use]
pub fn with_wrong_side<F: SceneFormat>(description: &SceneDescription<F>) -> SceneDescription<F> {
    let wrong_side = wrong_side(&description.tables);
    let mut described = description.clone();
    for material in described.materials.values_mut() {
        if let Some(mirror) = material.get_mut::<FuzzyMirrorDescription>() {
            mirror.wrong_side = wrong_side;
        }
        if let Some(glass) = material.get_mut::<FuzzyDielectricDescription>() {
            glass.wrong_side = wrong_side;
        }
    }
    described
}

/// What a perturbed ray on the wrong side does: `[tracing] wrong_side`, or ignored.
#[must_use]
pub fn wrong_side(tables: &Tables) -> WrongSide {
    tables
        .get::<TracingDescription>()
        .and_then(|t| t.wrong_side)
        .unwrap_or_default()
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
    if perturbations > 1 && rays == Tracing::Both {
        return refuse(
            "the ray tree already traces every branch: split only single paths (rays = \"half\" \
             or \"fresnel\")"
                .to_owned(),
        );
    }
    Ok(FuzzyTracer {
        glass: GlassTracer {
            tracing: rays,
            termination: tracing.and_then(|t| t.termination).unwrap_or_default(),
        },
        perturbations,
    })
}
