//! Chapter 08's scene files: chapter 07's, with area lights among the `[[lights]]`
//! (`type = "parallelogram"`, `"triangle"`, `"disc"`, `"sphere"` or `"mesh"`, a `radiance`, and
//! optional `two_sided`, `samples` and `sampling`). An area light is both a light that shading
//! points sample and a surface that cameras and mirrors see.
//!
//! A scene of point lights only is chapter 07's, built and traced as there, and renders bit for
//! bit as there.

use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch05_motion_blur::scene_file::build_motion_world;
use ch05_motion_blur::world::MotionWorld;
use ch06_refraction::scene_file::render_paths;
use ch07_fuzzy::Fuzzy;
use ch07_fuzzy::scene_file::{build_tracer, with_wrong_side};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::{
    Described, DescriptionError, Kind, Scene, SceneDescription, SceneFormat, SceneShape,
    build_lights,
};

use crate::AreaLights;
use crate::light_description::AreaLightDescription;
use crate::material::LitMaterial;
use crate::scene_light::SceneLight;

// ANCHOR: format
/// Chapter 08's scene files: chapter 07's, with area lights among the `[[lights]]`, each also a
/// surface that cameras and mirrors see.
impl SceneFormat for AreaLights {
    type Tables = <Fuzzy as SceneFormat>::Tables;
    type Material = LitMaterial;
    type Materials = <Fuzzy as SceneFormat>::Materials;
    type Light = SceneLight;
    type Lights = (<Fuzzy as SceneFormat>::Lights, AreaLightDescription);
    type World = MotionWorld<Self>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        build_tracer(&description.tables)?;
        // Each light is checked where the file describes it, before its surface is a shape.
        build_lights(&description.lights, file)?;
        build_motion_world(&with_light_surfaces(description), file)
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

/// The name of the material of the `index`-th light's surface: not a name a file can give a
/// material of its own, which is a bare key.
fn emitter_name(index: usize) -> String {
    format!("lights[{index}]")
}

/// `description` with each area light's surface among its shapes, of an emitter of the light's
/// radiance, and its fuzzy materials' perturbed rays on the wrong side handled as `[tracing]`
/// says.
#[must_use]
pub fn with_light_surfaces(
    description: &SceneDescription<AreaLights>,
) -> SceneDescription<AreaLights> {
    with_light_surfaces_of(description, |_, light| light.emitter())
}

/// The same for any format whose lights include area lights: the `index`-th light's surface of
/// the material kind `surface(index, light)`, which a later chapter chooses (one that knows
/// which light it is, say).
#[must_use]
pub fn with_light_surfaces_of<F: SceneFormat, K: Kind>(
    description: &SceneDescription<F>,
    surface: impl Fn(usize, &AreaLightDescription) -> K,
) -> SceneDescription<F>
where
    F::Material: From<K::Built>,
{
    let mut described = with_wrong_side(description);
    for (index, light) in description.lights.iter().enumerate() {
        if let Some(area) = light.get::<AreaLightDescription>() {
            let name = emitter_name(index);
            described.shapes.push(SceneShape {
                shape: area.shape.clone(),
                material: name.clone(),
            });
            described
                .materials
                .insert(name, Described::new(surface(index, area)));
        }
    }
    described
}
