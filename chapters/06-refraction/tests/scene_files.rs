//! Chapter 06's scene files: every shipped scene of chapters 03, 04 and 05 loads unchanged and
//! renders bit-identically through this chapter's renderer; the chapter's glass scene renders
//! to finite pixels; bad glass and tracing are refused at their line and column.

use ch06_refraction::Refraction;
use ch06_refraction::scene_file::{glass_tracer, needs_paths};
use drt_common::scene::SceneFormat;
use std::path::{Path, PathBuf};

use ch03_antialiasing::scene_file::RenderOverrides;
use ch06_refraction::integrator::{Termination, Tracing};

use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::UVec2;

/// The `.toml` files of chapter `folder`'s scenes, sorted.
fn scenes_of(folder: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(folder)
        .join("scenes");
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("a scenes folder")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    scenes.sort();
    scenes
}

/// Where two images' pixel bits first differ, for a failure message: the pixel and both values.
fn first_difference(expected: &LinearImage, got: &LinearImage) -> String {
    let width = expected.width() as usize;
    let (expected, got) = (expected.bits(), got.bits());
    let value = |bits: [u32; 3]| glam::Vec3::from_array(bits.map(f32::from_bits));
    match expected.iter().zip(&got).position(|(a, b)| a != b) {
        Some(i) => format!(
            "first at pixel ({}, {}): expected {}, got {}",
            i % width,
            i / width,
            value(expected[i]),
            value(got[i])
        ),
        None => format!("{} pixels against {}", expected.len(), got.len()),
    }
}

/// The pixels of `image` that are not finite, for a failure message: how many, and the first.
fn non_finite(image: &LinearImage) -> String {
    let width = image.width() as usize;
    let bad: Vec<usize> = (0..image.pixels().len())
        .filter(|&i| !image.pixels()[i].is_finite())
        .collect();
    match bad.first() {
        Some(&i) => format!(
            "{} non-finite pixels, the first at ({}, {}): {}",
            bad.len(),
            i % width,
            i / width,
            image.pixels()[i]
        ),
        None => "no non-finite pixel".to_owned(),
    }
}

fn tiny() -> RenderOverrides {
    RenderOverrides {
        spp: Some(4),
        seed: Some(9),
        resolution: Some(UVec2::new(24, 16)),
        threads: Some(2),
    }
}

#[test]
fn every_earlier_scene_renders_bit_identically_through_chapter_06() {
    let hidden = Progress::hidden();
    let mut walked = 0;
    for path in scenes_of("03-antialiasing") {
        let old = ch03_antialiasing::AntiAliasing::load(&path).expect("a chapter 03 scene");
        let old = old.render(&tiny(), &hidden).expect("renders");
        let new = Refraction::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        assert!(
            !needs_paths(new.world.materials()),
            "{}: expected no material that needs paths, got one",
            path.display()
        );
        let new = new.render(&tiny(), &hidden).expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: pixel bits through chapter 03 (left) and chapter 06 (right), {}",
            path.display(),
            first_difference(&old, &new)
        );
        walked += 1;
    }
    for path in scenes_of("04-depth-of-field") {
        let old = ch04_depth_of_field::DepthOfField::load(&path).expect("a chapter 04 scene");
        let old = old.render(&tiny(), &hidden).expect("renders");
        let new = Refraction::load(&path)
            .expect("loads")
            .render(&tiny(), &hidden)
            .expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: pixel bits through chapter 04 (left) and chapter 06 (right), {}",
            path.display(),
            first_difference(&old, &new)
        );
        walked += 1;
    }
    for path in scenes_of("05-motion-blur") {
        let old = ch05_motion_blur::MotionBlur::load(&path).expect("a chapter 05 scene");
        let old = old.render(&tiny(), &hidden).expect("renders");
        let new = Refraction::load(&path)
            .expect("loads")
            .render(&tiny(), &hidden)
            .expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: pixel bits through chapter 05 (left) and chapter 06 (right), {}",
            path.display(),
            first_difference(&old, &new)
        );
        walked += 1;
    }
    assert_eq!(
        walked, 6,
        "three scenes of chapter 03, two of 04, one of 05"
    );
}

fn shipped_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/glass.toml")
}

fn shipped() -> String {
    std::fs::read_to_string(shipped_path()).expect("the shipped scene")
}

#[test]
fn the_glass_scene_is_traced_as_its_tracing_table_says_and_renders_finite_pixels() {
    let scene = Refraction::load(&shipped_path()).unwrap_or_else(|e| panic!("{e:#}"));
    assert!(
        needs_paths(scene.world.materials()),
        "the glass scene: expected a material that needs paths, got none"
    );
    assert_eq!(
        glass_tracer(&scene.description.tables).termination,
        Termination::Roulette,
        "the glass scene's termination"
    );
    assert_eq!(
        glass_tracer(&scene.description.tables).tracing,
        Tracing::Choose(ch06_refraction::choice::RayChoice::Fresnel),
        "the glass scene's tracing"
    );
    for rays in ["both", "half", "fresnel"] {
        let text = shipped().replace("rays = \"fresnel\"", &format!("rays = \"{rays}\""));
        let scene = Refraction::parse(&shipped_path(), &text).expect("a scene");
        let image = scene.render(&tiny(), &Progress::hidden()).expect("renders");
        assert!(
            image.pixels().iter().all(|p| p.is_finite()),
            "rays = {rays:?}: expected finite pixels, got {}",
            non_finite(&image)
        );
    }
    // Without [tracing], the Fresnel choice with roulette.
    let start = shipped().find("[tracing]").expect("a tracing table");
    let end = start + shipped()[start..].find("\n\n").expect("its end");
    let text = format!("{}{}", &shipped()[..start], &shipped()[end + 2..]);
    let without = Refraction::parse(&shipped_path(), &text).expect("a scene");
    assert_eq!(
        glass_tracer(&without.description.tables),
        glass_tracer(&scene.description.tables),
        "the tracer without [tracing] (left) against the shipped scene's, the Fresnel choice \
         with roulette (right)"
    );
}

#[test]
fn bad_glass_and_tracing_are_refused_at_their_line() {
    let text = shipped();
    let line_of = |needle: &str| {
        1 + text
            .lines()
            .position(|l| l.starts_with(needle))
            .expect(needle)
    };
    let eta = line_of("eta = 1.5");
    let cases = [
        (
            "eta = 1.5 ",
            "eta = 0.0 ",
            eta,
            "the index of refraction must be finite and within [0.1, 10], not 0",
        ),
        (
            "eta = 1.5 ",
            "eta = -1.5",
            eta,
            "the index of refraction must be finite and within [0.1, 10], not -1.5",
        ),
        (
            "eta = 1.5 ",
            "eta = 1e-22",
            eta,
            "the index of refraction must be finite and within [0.1, 10], not 1e-22",
        ),
        (
            "eta = 1.5 ",
            "eta = 11.0",
            eta,
            "the index of refraction must be finite and within [0.1, 10], not 11",
        ),
        (
            "eta = 1.5 ",
            "eta = nan ",
            eta,
            "the index of refraction must be finite and within [0.1, 10], not NaN",
        ),
        (
            "eta = 1.5 ",
            "etta = 1.5",
            eta - 2,
            "a dielectric material needs the key `eta` (and has no key `etta`)",
        ),
        (
            "albedo = [0.7, 0.7, 0.7]",
            "albedo = [0.7, 0.7, 0.7]\neta = 1.2",
            line_of("albedo = [0.7, 0.7, 0.7]") + 1,
            "a lambertian material has no key `eta` (its keys: type, albedo)",
        ),
        (
            "albedo = [0.7, 0.7, 0.7]",
            "albedo = [1.7, 0.7, 0.7]",
            line_of("albedo = [0.7, 0.7, 0.7]"),
            "must not exceed 1",
        ),
        (
            "fresnel = \"exact\"",
            "fresnel = \"approximate\"",
            line_of("fresnel ="),
            "unknown name `approximate`",
        ),
        (
            "rays = \"fresnel\"",
            "rays = \"all\"",
            line_of("rays ="),
            "unknown name `all`",
        ),
        (
            "termination = \"roulette\"",
            "termination = \"never\"",
            line_of("termination ="),
            "unknown name `never`",
        ),
    ];
    for (from, to, line, expected) in cases {
        assert!(
            text.contains(from),
            "expected the shipped scene to contain {from:?}, it does not"
        );
        let error = Refraction::parse(&shipped_path(), &text.replacen(from, to, 1))
            .expect_err(to)
            .to_string();
        let at = format!("{}:{line}:", shipped_path().display());
        assert!(
            error.starts_with(&at) && error.contains(expected),
            "{to:?}: expected an error at {at:?} containing {expected:?}, got {error:?}"
        );
    }
}
