//! The chapter's figures, with fixed names:
//!
//! - `metals.png`: the shipped metal balls, fuzz 0, 0.1, 0.3 and 0.6 from left to right.
//! - `frosted.png`: the shipped glass balls, fuzz 0, 0.05, 0.15 and 0.3.
//! - `lecture-and-ggx.png`: the metal balls by the lecture's disc (left) and by GGX of the
//!   matched roughness (right).
//! - `grazing.png`: a fuzzy ball of reflectance 1 (g = 0.5) in a furnace of radiance 1, by the
//!   lecture's rule (it darkens toward the rim, where half of the perturbed rays fall below the
//!   surface), by resampling (white throughout) and by GGX (a little darker only at the rim).
//! - `energy.svg`: the energy a fuzzy reflection keeps against the angle of incidence, the
//!   lecture's rule in closed form and GGX measured, for three blur radii.

use std::path::{Path, PathBuf};

use ch03_antialiasing::gallery::side_by_side;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::output::{LinePlot, LinearImage};
use glam::UVec2;

use crate::experiment::{FURNACE_DRAWS, FURNACE_FUZZ, METALS_SCENE, METALS_SCENE_PATH};
use crate::furnace::{Model, kept_by_ignoring, measured_energy};
use anyhow::Context;
use drt_common::scene::{Described, Scene, SceneDescription, SceneFormat};

use crate::Fuzzy;
use crate::fuzz::WrongSide;
use crate::material::FuzzyMaterial;
use crate::material_description::{FuzzyMirrorDescription, MicrofacetDescription};
use crate::scene_file::TracingDescription;

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 5] = [
    "metals.png",
    "frosted.png",
    "lecture-and-ggx.png",
    "grazing.png",
    "energy.svg",
];

/// The shipped glass balls.
pub const FROSTED_SCENE: &str = include_str!("../scenes/frosted.toml");

/// Where they lie.
pub const FROSTED_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/frosted.toml");

/// A ball of reflectance 1 and fuzz 0.5 in a furnace of radiance 1: the lecture's fuzzy mirror,
/// its rays on the wrong side ignored.
const FURNACE_SCENE: &str = r#"
[camera]
origin = [0.0, 0.0, 4.0]
focal = [0.0, 0.0, -4.0]
up = [0.0, 1.0, 0.0]
fov = 32.0

[film]
width = 160
height = 160
spp = 64
pattern = "stratified"
filter = "box"
seed = 5

[tracing]
wrong_side = "ignore"

[materials.ball]
type = "mirror"
reflectance = [1.0, 1.0, 1.0]
fuzz = 0.5

[[shapes]]
type = "sphere"
centre = [0.0, 0.0, 0.0]
radius = 1.0
material = "ball"

[background]
radiance = [1.0, 1.0, 1.0]
"#;

fn render(scene: &Scene<Fuzzy>, size: UVec2, spp: u32) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: None,
        resolution: Some(size),
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// `description` with its fuzzy mirrors turned into GGX metals of the matched roughness.
pub fn as_ggx<F: SceneFormat>(description: &mut SceneDescription<F>)
where
    F::Material: From<FuzzyMaterial>,
{
    for material in description.materials.values_mut() {
        if let Some(&FuzzyMirrorDescription { mirror, fuzz, .. }) = material.get()
            && fuzz != 0.0
        {
            let reflectance = mirror.reflectance;
            *material = Described::new(MicrofacetDescription { reflectance, fuzz });
        }
    }
}

/// The metal balls of the lecture's model turned into GGX metals of the matched roughness.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn metals_as_ggx() -> anyhow::Result<Scene<Fuzzy>> {
    let file = Path::new(METALS_SCENE_PATH);
    let mut description = Fuzzy::parse_description(file, METALS_SCENE)?;
    as_ggx(&mut description);
    Ok(Scene::build(description, file)?)
}

/// The furnace ball of `model`.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn furnace_scene(model: Model) -> anyhow::Result<Scene<Fuzzy>> {
    let file = Path::new("furnace.toml");
    let mut description = Fuzzy::parse_description(file, FURNACE_SCENE)?;
    match model {
        Model::Ignore => {}
        Model::Resample => {
            let tracing = description.table::<TracingDescription>().cloned();
            description.tables.set(TracingDescription {
                wrong_side: WrongSide::Resample,
                ..tracing.context("the furnace has a [tracing] table")?
            });
        }
        Model::Ggx => as_ggx(&mut description),
    }
    Ok(Scene::build(description, file)?)
}

/// Writes the energy plot to `path`.
fn write_energy_plot(path: &Path) -> anyhow::Result<()> {
    let angles: Vec<f32> = (0..=45).map(|k| k as f32 * 2.0).collect();
    let mut plot = LinePlot::new(
        "Energy kept by one fuzzy reflection of reflectance 1",
        ("angle of incidence (degrees)", 0.0..90.0),
        ("energy reflected", 0.4..1.02),
    );
    for g in FURNACE_FUZZ {
        let closed: Vec<(f64, f64)> = angles
            .iter()
            .map(|&a| {
                let kept = kept_by_ignoring(f64::from(g), f64::from(a.to_radians()));
                (f64::from(a), kept)
            })
            .collect();
        plot = plot.series(&format!("lecture, ignore, g = {g}"), closed);
    }
    for g in FURNACE_FUZZ {
        let ggx: Vec<(f64, f64)> = angles
            .iter()
            .step_by(3)
            .map(|&a| {
                let (mean, _) = measured_energy(Model::Ggx, g, a.to_radians(), FURNACE_DRAWS, 7);
                (f64::from(a), mean)
            })
            .collect();
        plot = plot.series(&format!("GGX, matched to g = {g}"), ggx);
    }
    plot.write_svg(path)?;
    Ok(())
}

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a render is refused or a file cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    let wide = UVec2::new(480, 240);
    let metals = Fuzzy::parse(Path::new(METALS_SCENE_PATH), METALS_SCENE)?;
    let lecture = render(&metals, wide, 64)?;
    lecture.write(&paths[0])?;
    progress.step();
    let frosted = Fuzzy::parse(Path::new(FROSTED_SCENE_PATH), FROSTED_SCENE)?;
    render(&frosted, wide, 64)?.write(&paths[1])?;
    progress.step();
    let ggx = metals_as_ggx()?;
    let panels = [lecture, render(&ggx, wide, 64)?];
    side_by_side(
        &panels,
        &["the lecture's disc", "GGX, matched roughness"],
        4,
    )
    .write(&paths[2])?;
    progress.step();
    let mut balls = Vec::new();
    for model in Model::ALL {
        balls.push(render(&furnace_scene(model)?, UVec2::splat(160), 64)?);
    }
    let labels = Model::ALL.map(Model::name);
    side_by_side(&balls, &labels, 4).write(&paths[3])?;
    progress.step();
    write_energy_plot(&paths[4])?;
    progress.step();
    Ok(paths)
}
