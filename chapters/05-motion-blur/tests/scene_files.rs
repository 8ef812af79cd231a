//! Chapter 05's scene files: every shipped scene of chapters 03 and 04 loads unchanged and
//! renders bit-identically through this chapter's renderer; a shutter that opens and closes at
//! once, or shapes that do not move, give the static image bit for bit; this chapter's scenes
//! move and render to finite pixels; bad shutters and moving shapes are refused at their line
//! and column.

use ch05_motion_blur::MotionBlur;
use ch05_motion_blur::scene_file::strobe_instants;
use ch05_motion_blur::world::MotionWorld;
use drt_common::scene::SceneFormat;
use std::path::{Path, PathBuf};

use ch03_antialiasing::scene_file::RenderOverrides;
use ch05_motion_blur::gallery::MOVING_SCENE;

use ch05_motion_blur::strobe::StrobeInstants;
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
fn first_difference(expected: &[[u32; 3]], got: &[[u32; 3]], width: u32) -> String {
    let width = width as usize;
    let value = |bits: [u32; 3]| glam::Vec3::from_array(bits.map(f32::from_bits));
    match expected.iter().zip(got).position(|(a, b)| a != b) {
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
fn every_earlier_scene_renders_bit_identically_through_chapter_05() {
    let mut walked = 0;
    for path in scenes_of("03-antialiasing") {
        let old = ch03_antialiasing::AntiAliasing::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let old = old.render(&tiny(), &Progress::hidden()).expect("renders");
        let new = MotionBlur::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        assert!(
            matches!(new.world, MotionWorld::Still(_)),
            "{}: expected a still world (nothing moves), got a moving one",
            path.display()
        );
        let new = new.render(&tiny(), &Progress::hidden()).expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: pixel bits through chapter 03 (left) and chapter 05 (right), {}",
            path.display(),
            first_difference(&old.bits(), &new.bits(), old.width())
        );
        walked += 1;
    }
    for path in scenes_of("04-depth-of-field") {
        let old =
            ch04_depth_of_field::DepthOfField::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let old = old.render(&tiny(), &Progress::hidden()).expect("renders");
        let new = MotionBlur::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let new = new.render(&tiny(), &Progress::hidden()).expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: pixel bits through chapter 04 (left) and chapter 05 (right), {}",
            path.display(),
            first_difference(&old.bits(), &new.bits(), old.width())
        );
        walked += 1;
    }
    assert_eq!(walked, 5, "chapter 03's three scenes and chapter 04's two");
}

fn shipped_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/moving-spheres.toml")
}

/// The shipped scene with `from` replaced by `to` (which must occur).
fn shipped_with(from: &str, to: &str) -> String {
    assert!(
        MOVING_SCENE.contains(from),
        "expected the shipped scene to contain {from:?}, it does not"
    );
    MOVING_SCENE.replace(from, to)
}

/// The shipped scene as a chapter 04 file: no shutter, its moving shapes written where they are
/// at the shutter's opening.
fn frozen_at_opening() -> String {
    let mut text = String::new();
    let mut lines = MOVING_SCENE.lines().peekable();
    while let Some(line) = lines.next() {
        if line == "[shutter]" {
            while lines.next_if(|l| !l.is_empty()).is_some() {}
        } else if line == "[[moving]]" {
            lines.next_if(|l| l.starts_with("translate"));
            lines.next_if(|l| *l == "[moving.shape]");
            text.push_str("[[shapes]]\n");
        } else {
            text.push_str(line);
            text.push('\n');
        }
    }
    let tables = [
        "[shutter]",
        "[[moving]]",
        "[moving.shape]",
        "translate",
        "open",
        "close",
    ];
    assert!(
        !text
            .lines()
            .any(|l| tables.iter().any(|t| l.starts_with(t))),
        "expected no shutter or motion left in the frozen scene, got the line {:?} in\n{text}",
        text.lines()
            .find(|l| tables.iter().any(|t| l.starts_with(t)))
            .unwrap_or_default()
    );
    text
}

fn render_text(text: &str) -> LinearImage {
    let scene = MotionBlur::parse(&shipped_path(), text).unwrap_or_else(|e| panic!("{e}"));
    scene.render(&tiny(), &Progress::hidden()).expect("renders")
}

#[test]
fn a_closed_shutter_or_shapes_that_do_not_move_give_the_static_image_bit_for_bit() {
    let frozen = ch04_depth_of_field::DepthOfField::parse(&shipped_path(), &frozen_at_opening())
        .expect("scene");
    let frozen = frozen
        .render(&tiny(), &Progress::hidden())
        .expect("renders");
    let instant = shipped_with("close = 1.0", "close = 0.0");
    assert_eq!(
        render_text(&instant).bits(),
        frozen.bits(),
        "t0 = t1: pixel bits (left) against the frozen scene's (right), {}",
        first_difference(
            &render_text(&instant).bits(),
            &frozen.bits(),
            frozen.width()
        )
    );
    let mut still = MOVING_SCENE.to_owned();
    for line in MOVING_SCENE.lines().filter(|l| l.starts_with("translate")) {
        still = still.replace(line, "translate = [0.0, 0.0, 0.0]");
    }
    assert_eq!(
        render_text(&still).bits(),
        frozen.bits(),
        "zero velocity: pixel bits (left) against the frozen scene's (right), {}",
        first_difference(&render_text(&still).bits(), &frozen.bits(), frozen.width())
    );
    assert_ne!(
        render_text(MOVING_SCENE).bits(),
        frozen.bits(),
        "the moving scene's pixel bits against the frozen scene's: expected the motion to show"
    );
}

#[test]
fn the_chapter_scenes_move_and_render_to_finite_pixels() {
    let scenes = scenes_of("05-motion-blur");
    assert!(!scenes.is_empty(), "expected chapter 05 scenes, found none");
    for path in scenes {
        let scene = MotionBlur::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let MotionWorld::Moving(world) = &scene.world else {
            panic!(
                "{}: expected a moving world, got a still one",
                path.display()
            );
        };
        assert!(
            !world.geometry().shapes().is_empty(),
            "{}: expected moving shapes, got none",
            path.display()
        );
        let image = scene.render(&tiny(), &Progress::hidden()).expect("renders");
        assert!(
            image.pixels().iter().all(|p| p.is_finite()),
            "{}: expected finite pixels, got {}",
            path.display(),
            non_finite(&image)
        );
        let strobed = render_text(&shipped_with("close = 1.0", "close = 1.0\nimages = 4"));
        assert!(
            strobed.pixels().iter().all(|p| p.is_finite()),
            "the shipped scene strobed with 4 images: expected finite pixels, got {}",
            non_finite(&strobed)
        );
    }
}

#[test]
fn the_shutter_names_the_strobed_instants_the_lecture_s_random_ones_by_default() {
    let path = shipped_path();
    let instants_of = |shutter: &str| {
        let text = shipped_with("close = 1.0", &format!("close = 1.0\n{shutter}"));
        let scene = MotionBlur::parse(&path, &text).unwrap_or_else(|e| panic!("{e}"));
        strobe_instants(&scene.description.tables)
    };
    assert_eq!(
        instants_of("images = 4"),
        StrobeInstants::Random,
        "the instants of 4 strobed images with none named"
    );
    for instants in StrobeInstants::ALL {
        let named = format!("images = 4\ninstants = \"{}\"", instants.name());
        assert_eq!(
            instants_of(&named),
            instants,
            "the instants of a shutter with {named:?}"
        );
    }
    assert_eq!(
        strobe_instants(
            &MotionBlur::parse(&path, MOVING_SCENE)
                .expect("scene")
                .description
                .tables
        ),
        StrobeInstants::Random,
        "a time per ray keeps the default"
    );
    let strobed = |named: &str| {
        let shutter = format!("close = 1.0\nimages = 4{named}");
        render_text(&shipped_with("close = 1.0", &shutter)).bits()
    };
    assert_eq!(
        strobed(""),
        strobed("\ninstants = \"random\""),
        "pixel bits with no instants named (left) and with \"random\" (right), {}",
        first_difference(
            &strobed(""),
            &strobed("\ninstants = \"random\""),
            tiny().resolution.expect("a resolution").x
        )
    );
    assert_ne!(
        strobed(""),
        strobed("\ninstants = \"midpoint\""),
        "pixel bits with no instants named and with \"midpoint\": expected to differ"
    );
}

#[test]
fn bad_shutters_and_moving_shapes_are_refused_at_their_line() {
    let path = shipped_path();
    let shutter_line = 1 + MOVING_SCENE
        .lines()
        .position(|l| l == "[shutter]")
        .expect("shutter");
    let moving_line = 1 + MOVING_SCENE
        .lines()
        .position(|l| l == "[[moving]]")
        .expect("moving");
    let cases = [
        (
            "close = 1.0",
            "close = -1.0",
            shutter_line + 2,
            "the shutter closes at -1 before it opens at 0",
        ),
        (
            "open = 0.0   ",
            "open = nan   ",
            shutter_line + 1,
            "the shutter's opening time NaN lies outside",
        ),
        (
            "close = 1.0",
            "close = 1e7",
            shutter_line + 2,
            "the shutter's closing time 1e7 lies outside",
        ),
        (
            "close = 1.0",
            "close = 1.0\nimages = 3",
            shutter_line + 3,
            "3 strobed images cannot share 64",
        ),
        (
            "close = 1.0",
            "close = 1.0\nimages = 0",
            shutter_line + 3,
            "0 strobed images cannot share",
        ),
        (
            "close = 1.0",
            "close = 1.0\nimages = 2",
            shutter_line + 3,
            "each of the 2 strobed images takes 32 samples per pixel",
        ),
        (
            "close = 1.0",
            "close = 1.0\nimages = 4\ninstants = \"jittered\"",
            shutter_line + 4,
            "unknown name `jittered`, expected one of `random`, `midpoint`",
        ),
        (
            "close = 1.0",
            "close = 1.0\ninstants = \"midpoint\"",
            shutter_line + 3,
            "instants only apply to strobed images: add images, or remove instants",
        ),
        (
            "close = 1.0",
            "close = 1.0\nlength = 2",
            shutter_line + 3,
            "shutter: the table has no key `length` (its keys: open, close, images, instants)",
        ),
        (
            "translate = [0.5, 0.0, 0.0]",
            "translate = [nan, 0.0, 0.0]",
            moving_line + 1,
            "finite",
        ),
        (
            "translate = [0.5, 0.0, 0.0]",
            "translate = [0.5, 0.0]",
            moving_line + 1,
            "three",
        ),
        (
            "translate = [0.5, 0.0, 0.0]",
            "translate = [3e6, 0.0, 0.0]",
            moving_line + 1,
            "lies outside the supported range",
        ),
        (
            "type = \"sphere\"\ncentre = [-0.8, 0.4, 0.4]\nradius = 0.4",
            "type = \"plane\"\npoint = [-0.8, 0.4, 0.4]\nnormal = [0.0, 1.0, 0.0]",
            moving_line + 3,
            "a plane is unbounded and cannot move",
        ),
    ];
    for (from, to, line, expected) in cases {
        let text = shipped_with(from, to);
        let error = MotionBlur::parse(&path, &text).expect_err(to).to_string();
        let at = format!("{}:{line}:", path.display());
        assert!(
            error.starts_with(&at) && error.contains(expected),
            "{to:?}: expected an error at {at:?} containing {expected:?}, got {error:?}"
        );
    }
    // Images that divide the file's samples but not the overridden ones are refused at render.
    let scene = MotionBlur::parse(
        &path,
        &shipped_with("close = 1.0", "close = 1.0\nimages = 4"),
    )
    .expect("scene");
    let overrides = RenderOverrides {
        spp: Some(6),
        ..tiny()
    };
    let error = scene
        .render(&overrides, &Progress::hidden())
        .expect_err("6 spp")
        .to_string();
    assert!(
        error.contains("4 strobed images cannot share 6 samples per pixel"),
        "4 images at 6 spp: expected the error to say that 4 strobed images cannot share 6 \
         samples per pixel, got {error:?}"
    );
}
