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
use ch05_motion_blur::scene_file::build_motion_world;
use ch05_motion_blur::world::MotionWorld;
use ch06_refraction::Refraction;
use ch06_refraction::integrator::Tracing;
use ch06_refraction::scene_file::{TracingDescription as GlassTracing, render_paths};
use ch06_refraction::tracer::GlassTracer;
use drt_common::cli::Progress;
use drt_common::light::PointLight;
use drt_common::output::LinearImage;
use drt_common::scene::{
    DescriptionError, Keys, PointLightDescription, ReadError, Scene, SceneDescription, SceneFormat,
    Table, Tables,
};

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
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TracingDescription {
    /// Chapter 06's keys: which rays a dielectric hit traces, and how paths end.
    pub glass: GlassTracing,
    /// What a perturbed ray on the wrong side does; ignored when absent.
    pub wrong_side: WrongSide,
    /// The rays a camera ray's first fuzzy hit splits into; 1 when absent.
    pub perturbations: u32,
}

impl Default for TracingDescription {
    fn default() -> Self {
        Self {
            glass: GlassTracing::default(),
            wrong_side: WrongSide::default(),
            perturbations: 1,
        }
    }
}

impl Table for TracingDescription {
    const NAME: &'static str = "tracing";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            glass: GlassTracing::read(keys)?,
            wrong_side: keys.optional_by_name("wrong_side")?.unwrap_or_default(),
            perturbations: keys.optional("perturbations")?.unwrap_or(1),
        })
    }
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
        build_tracer(&description.tables)?;
        build_motion_world(&with_wrong_side(description), file)
    }

    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        let tracer = build_tracer(&scene.description.tables)?;
        render_paths(scene, &tracer, overrides, progress)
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
        .map(|t| t.wrong_side)
        .unwrap_or_default()
}

/// The tracer `[tracing]` asks for.
///
/// # Errors
/// [`DescriptionError`] at `[tracing] perturbations` when it is out of range, or above 1 for
/// the ray tree.
pub fn build_tracer(tables: &Tables) -> Result<FuzzyTracer, DescriptionError> {
    let tracing = tables.get::<TracingDescription>().copied();
    let TracingDescription {
        glass: GlassTracing { rays, termination },
        perturbations,
        ..
    } = tracing.unwrap_or_default();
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
            termination,
        },
        perturbations,
    })
}
