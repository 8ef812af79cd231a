//! What a feature costs where a scene does not use it: the capstone with its features switched
//! off one after another, newest first, each timed through chapter 08's renderer and through the
//! earliest chapter that can render it. Equal times (and equal images) say that an unused
//! feature costs nothing.

use std::path::Path;
use std::time::Instant;

use ch03_antialiasing::AntiAliasing;
use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::DepthOfField;
use ch05_motion_blur::MotionBlur;
use ch06_refraction::Refraction;
use ch07_fuzzy::Fuzzy;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::scene::SceneFormat;
use glam::UVec2;

use crate::AreaLights;
use crate::scenes::{CAPSTONE_SCENE, CAPSTONE_SCENE_PATH};

/// The capstone's text with `from` cut out (it must occur).
fn without(text: &str, from: &str) -> String {
    assert!(text.contains(from), "the capstone has changed: {from:?}");
    text.replacen(from, "", 1)
}

/// The text from `start` (which must occur) up to the next table header after it, cut out.
fn without_table(text: &str, start: &str) -> String {
    let begin = text.find(start).expect("the capstone has changed");
    let rest = &text[begin + start.len()..];
    let end = rest
        .find("\n[")
        .map_or(text.len(), |i| begin + start.len() + i + 1);
    format!("{}{}", &text[..begin], &text[end..])
}

/// The capstone's variants, each with the features after it switched off, and the chapter
/// that first renders it.
#[must_use]
pub fn variants() -> Vec<(&'static str, u32, String)> {
    let mut text = CAPSTONE_SCENE.to_owned();
    let mut out = vec![("the capstone: every feature", 8, text.clone())];
    // No area lights: one point light above.
    let lights = text.find("[[lights]]").expect("lights");
    let background = text.find("[background]").expect("a background");
    text = format!(
        "{}[[lights]]\ntype = \"point\"\nposition = [0.0, 4.0, 0.0]\nintensity = [24.0, 22.0, 20.0]\n\n{}",
        &text[..lights],
        &text[background..]
    );
    out.push(("no area lights", 7, text.clone()));
    text = without(&text, "fuzz = 0.2\n");
    text = without(&text, "fuzz = 0.15\n");
    text = without(&text, "wrong_side = \"ignore\"\n");
    out.push(("nor fuzzy surfaces", 6, text.clone()));
    text = text
        .replace(
            "type = \"dielectric\"\neta = 1.5\n",
            "type = \"lambertian\"\nalbedo = [0.5, 0.5, 0.5]\n",
        )
        .replace(
            "type = \"dielectric\"\neta = 0.6667\n",
            "type = \"lambertian\"\nalbedo = [0.5, 0.5, 0.5]\n",
        );
    text = without_table(&text, "[tracing]\n");
    out.push(("nor glass", 5, text.clone()));
    text = text.replace(
        "[[moving]]\ntranslate = [0.3, 0.0, 0.0]    # to the right while the shutter is open\n[moving.shape]",
        "[[shapes]]",
    );
    text = without_table(&text, "[shutter]\n");
    out.push(("nor motion", 4, text.clone()));
    text = without_table(&text, "[lens]\n");
    text = without_table(&text, "[sampler]\n");
    out.push(("nor a lens or a sampler", 3, text.clone()));
    out
}

/// The variant `text` rendered through chapter `chapter`'s renderer with `overrides`.
///
/// # Errors
/// When the scene is refused or the render fails.
pub fn render_through(
    chapter: u32,
    text: &str,
    overrides: &RenderOverrides,
) -> anyhow::Result<LinearImage> {
    fn through<F: SceneFormat>(
        text: &str,
        overrides: &RenderOverrides,
    ) -> anyhow::Result<LinearImage> {
        let scene = F::parse(Path::new(CAPSTONE_SCENE_PATH), text)?;
        scene.render(overrides, &Progress::hidden())
    }
    match chapter {
        3 => through::<AntiAliasing>(text, overrides),
        4 => through::<DepthOfField>(text, overrides),
        5 => through::<MotionBlur>(text, overrides),
        6 => through::<Refraction>(text, overrides),
        7 => through::<Fuzzy>(text, overrides),
        _ => through::<AreaLights>(text, overrides),
    }
}

/// How many times each variant is rendered through each renderer; the best time counts.
const RENDERS: usize = 8;

/// The best seconds through `newest` and through `earliest`, rendered in turns so that a change
/// of the machine's speed falls on both alike, and the two images. Which goes first alternates
/// from turn to turn: the render after another can be faster or slower for it.
fn timed_in_turns(
    earliest: u32,
    text: &str,
    overrides: &RenderOverrides,
) -> anyhow::Result<[(f64, LinearImage); 2]> {
    let mut best = [f64::INFINITY; 2];
    let mut images = [None, None];
    for turn in 0..RENDERS {
        let order = if turn % 2 == 0 { [0, 1] } else { [1, 0] };
        for i in order {
            let chapter = [8, earliest][i];
            let start = Instant::now();
            let rendered = render_through(chapter, text, overrides)?;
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
    for (name, chapter, text) in variants() {
        let [(ours, newest), (theirs, earliest)] = timed_in_turns(chapter, &text, &overrides)?;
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
