//! What a feature costs where a scene does not use it: the capstone with its features switched
//! off one after another, newest first, each timed through chapter 08's renderer and through the
//! earliest chapter that can render it. Equal times (and equal images) say that an unused
//! feature costs nothing.
//!
//! Each variant is the loaded capstone changed as a value; the earliest chapter renders it as
//! its own format describes the same scene, in its own materials, lights and tables.

use std::path::Path;
use std::time::Instant;

use anyhow::Context;
use ch03_antialiasing::AntiAliasing;
use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::DepthOfField;
use ch04_depth_of_field::scene_file::{LensDescription, SamplerDescription};
use ch05_motion_blur::MotionBlur;
use ch05_motion_blur::tables::{MovingDescription, ShutterDescription};
use ch06_refraction::Refraction;
use ch06_refraction::material_description::DielectricDescription;
use ch07_fuzzy::Fuzzy;
use ch07_fuzzy::fuzz::WrongSide;
use ch07_fuzzy::material_description::{FuzzyDielectricDescription, FuzzyMirrorDescription};
use ch07_fuzzy::scene_file::TracingDescription as FuzzyTracing;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::describe::{Colour, Coordinates};
use drt_common::scene::{
    Described, LambertianDescription, PointLightDescription, Scene, SceneDescription, SceneFormat,
};
use glam::{UVec2, Vec3};

use crate::AreaLights;
use crate::material::LitMaterial;
use crate::scenes::{CAPSTONE_SCENE, CAPSTONE_SCENE_PATH};

/// A variant of the capstone: its name, the earliest chapter that renders it, its description.
pub type Variant = (&'static str, u32, SceneDescription<AreaLights>);

/// The capstone's variants, each with the features after it switched off, and the chapter
/// that first renders it.
///
/// # Errors
/// When the shipped capstone is refused or lacks a table a variant changes (a bug here).
pub fn variants() -> anyhow::Result<Vec<Variant>> {
    let mut description =
        AreaLights::parse_description(Path::new(CAPSTONE_SCENE_PATH), CAPSTONE_SCENE)?;
    let mut out = vec![("the capstone: every feature", 8, description.clone())];
    // No area lights: one point light above.
    description.lights = vec![Described::new(PointLightDescription {
        position: Coordinates::new(Vec3::new(0.0, 4.0, 0.0)).map_err(anyhow::Error::msg)?,
        intensity: Colour::new(Vec3::new(24.0, 22.0, 20.0)).map_err(anyhow::Error::msg)?,
    })];
    out.push(("no area lights", 7, description.clone()));
    for material in description.materials.values_mut() {
        without_fuzz(material);
    }
    let tracing = description
        .table::<FuzzyTracing>()
        .context("the capstone has a [tracing] table")?;
    let tracing = FuzzyTracing {
        wrong_side: WrongSide::default(),
        ..*tracing
    };
    description.tables.set(tracing);
    out.push(("nor fuzzy surfaces", 6, description.clone()));
    let grey = Colour::grey(0.5).map_err(anyhow::Error::msg)?;
    for material in description.materials.values_mut() {
        if material.get::<DielectricDescription>().is_some() {
            *material = Described::new(LambertianDescription { albedo: grey });
        }
    }
    description.tables.remove::<FuzzyTracing>();
    out.push(("nor glass", 5, description.clone()));
    // The moving shapes stand still where the shutter opens, after the still shapes.
    let moving = description.tables.list::<MovingDescription>();
    anyhow::ensure!(!moving.is_empty(), "the capstone has moving shapes");
    let still = moving.iter().map(|m| m.shape.clone()).collect::<Vec<_>>();
    description.shapes.extend(still);
    description.tables.remove::<MovingDescription>();
    description.tables.remove::<ShutterDescription>();
    out.push(("nor motion", 4, description.clone()));
    description.tables.remove::<LensDescription>();
    description.tables.remove::<SamplerDescription>();
    out.push(("nor a lens or a sampler", 3, description));
    Ok(out)
}

/// A mirror or glass of chapter 07 (fuzzy or not) as the earlier chapter's smooth one, as its
/// table without `fuzz` reads.
fn without_fuzz(material: &mut Described<LitMaterial>) {
    if let Some(fuzzy) = material.get::<FuzzyMirrorDescription>() {
        *material = Described::new(fuzzy.mirror);
    } else if let Some(fuzzy) = material.get::<FuzzyDielectricDescription>() {
        *material = Described::new(fuzzy.glass);
    }
}

/// The variant `description` rendered through chapter `chapter`'s renderer with `overrides`,
/// described as that chapter's format describes the same scene.
///
/// # Errors
/// When the chapter's format cannot describe the scene (it uses a later feature), the scene is
/// refused or the render fails.
pub fn render_through(
    chapter: u32,
    description: &SceneDescription<AreaLights>,
    overrides: &RenderOverrides,
) -> anyhow::Result<LinearImage> {
    fn through<F: SceneFormat>(
        description: &SceneDescription<AreaLights>,
        overrides: &RenderOverrides,
    ) -> anyhow::Result<LinearImage> {
        let description = description.reformat::<F>().map_err(anyhow::Error::msg)?;
        let scene = Scene::build(description, Path::new(CAPSTONE_SCENE_PATH))?;
        scene.render(overrides, &Progress::hidden())
    }
    let image = match chapter {
        8 => through::<AreaLights>(description, overrides),
        7 => through::<Fuzzy>(description, overrides),
        6 => through::<Refraction>(&with_glass_tracing(description)?, overrides),
        5 => through::<MotionBlur>(description, overrides),
        4 => through::<DepthOfField>(description, overrides),
        3 => through::<AntiAliasing>(description, overrides),
        _ => anyhow::bail!("chapter {chapter:02} reads no scene files"),
    };
    image.with_context(|| format!("through chapter {chapter:02}"))
}

/// `description` with chapter 07's `[tracing]` as chapter 06's table of the same name, which
/// lacks chapter 07's keys.
fn with_glass_tracing(
    description: &SceneDescription<AreaLights>,
) -> anyhow::Result<SceneDescription<AreaLights>> {
    let mut description = description.clone();
    if let Some(tracing) = description.table::<FuzzyTracing>().copied() {
        anyhow::ensure!(
            tracing
                == FuzzyTracing {
                    glass: tracing.glass,
                    ..FuzzyTracing::default()
                },
            "chapter 06's [tracing] has no wrong_side or perturbations"
        );
        description.tables.set(tracing.glass);
    }
    Ok(description)
}

/// How many times each variant is rendered through each renderer; the best time counts.
const RENDERS: usize = 8;

/// The best seconds through `newest` and through `earliest`, rendered in turns so that a change
/// of the machine's speed falls on both alike, and the two images. Which goes first alternates
/// from turn to turn: the render after another can be faster or slower for it.
fn timed_in_turns(
    earliest: u32,
    description: &SceneDescription<AreaLights>,
    overrides: &RenderOverrides,
) -> anyhow::Result<[(f64, LinearImage); 2]> {
    let mut best = [f64::INFINITY; 2];
    let mut images = [None, None];
    for turn in 0..RENDERS {
        let order = if turn % 2 == 0 { [0, 1] } else { [1, 0] };
        for i in order {
            let chapter = [8, earliest][i];
            let start = Instant::now();
            let rendered = render_through(chapter, description, overrides)?;
            best[i] = best[i].min(start.elapsed().as_secs_f64());
            images[i] = Some(rendered);
        }
    }
    let [newest, earliest] = images.map(|image| image.expect("rendered"));
    Ok([(best[0], newest), (best[1], earliest)])
}

/// The table of every variant: its time through chapter 08 and through the earliest chapter,
/// their ratio, and whether the images are bit for bit the same.
///
/// # Errors
/// When a render fails.
pub fn feature_cost_table() -> anyhow::Result<String> {
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(1),
        resolution: Some(UVec2::new(160, 90)),
        threads: None,
    };
    let mut table = String::from(
        "| the capstone scene | earliest chapter | through it (ms) | through chapter 08 (ms) | ratio | same image |\n\
         |---|---:|---:|---:|---:|---|\n",
    );
    for (name, chapter, description) in variants()? {
        let [(ours, newest), (theirs, earliest)] =
            timed_in_turns(chapter, &description, &overrides)?;
        let same = newest.bits() == earliest.bits();
        table.push_str(&format!(
            "| {name} | {chapter:02} | {:.1} | {:.1} | {:.3} | {} |\n",
            theirs * 1e3,
            ours * 1e3,
            ours / theirs,
            if same { "yes" } else { "no" }
        ));
    }
    Ok(table)
}
