//! Chapter 08's scene files: the Cornell box loads and renders deterministically, every earlier
//! chapter's shipped scene renders bit for bit as there, and bad area lights are refused at their
//! line.

use ch04_depth_of_field::scene_file::lens;
use ch05_motion_blur::scene_file::shutter;
use ch05_motion_blur::world::MotionWorld;
use ch06_refraction::scene_file::needs_paths;
use ch08_area_lights::AreaLights;
use drt_common::scene::SceneFormat;
use std::path::{Path, PathBuf};

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::experiment::{CORNELL_SCENE, CORNELL_SCENE_PATH};

use ch08_area_lights::scene_light::SceneLight;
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

fn tiny(threads: Option<usize>) -> RenderOverrides {
    RenderOverrides {
        spp: Some(4),
        seed: None,
        resolution: Some(UVec2::new(24, 16)),
        threads,
    }
}

fn ours(path: &Path) -> LinearImage {
    let scene = AreaLights::load(path).unwrap_or_else(|e| panic!("{}: {e:#}", path.display()));
    assert!(
        scene
            .world
            .lights()
            .iter()
            .all(|l| matches!(l, SceneLight::Point(_))),
        "{}: expected point lights only in an earlier scene, got {} that are not",
        path.display(),
        scene
            .world
            .lights()
            .iter()
            .filter(|l| !matches!(l, SceneLight::Point(_)))
            .count()
    );
    scene
        .render(&tiny(Some(2)), &Progress::hidden())
        .expect("renders")
}

#[test]
fn every_earlier_scene_renders_bit_identically_through_chapter_08() {
    let (overrides, hidden) = (tiny(Some(2)), Progress::hidden());
    let mut walked = 0;
    let mut check = |path: &Path, old: LinearImage| {
        assert_eq!(
            old.bits(),
            ours(path).bits(),
            "{}: the earlier chapter's image (left) against chapter 08's (right)",
            path.display()
        );
        walked += 1;
    };
    for path in scenes_of("03-antialiasing") {
        let old = ch03_antialiasing::AntiAliasing::load(&path).expect("a chapter 03 scene");
        let old = old.render(&overrides, &hidden);
        check(&path, old.expect("renders"));
    }
    for path in scenes_of("04-depth-of-field") {
        let old = ch04_depth_of_field::DepthOfField::load(&path).expect("a chapter 04 scene");
        let old = old.render(&overrides, &hidden);
        check(&path, old.expect("renders"));
    }
    for path in scenes_of("05-motion-blur") {
        let old = ch05_motion_blur::MotionBlur::load(&path).expect("a chapter 05 scene");
        let old = old.render(&overrides, &hidden);
        check(&path, old.expect("renders"));
    }
    for path in scenes_of("06-refraction") {
        let old = ch06_refraction::Refraction::load(&path).expect("a chapter 06 scene");
        let old = old.render(&overrides, &hidden);
        check(&path, old.expect("renders"));
    }
    for path in scenes_of("07-fuzzy") {
        let old = ch07_fuzzy::Fuzzy::load(&path).expect("a chapter 07 scene");
        let old = old.render(&overrides, &hidden);
        check(&path, old.expect("renders"));
    }
    assert_eq!(
        walked, 9,
        "scenes walked: three of chapter 03, two of 04, one each of 05 and 06, two of 07"
    );
}

#[test]
fn the_cornell_box_renders_the_same_on_any_number_of_threads_and_shows_its_light() {
    let scene = AreaLights::parse(Path::new(CORNELL_SCENE_PATH), CORNELL_SCENE).expect("the box");
    let one = scene
        .render(&tiny(Some(1)), &Progress::hidden())
        .expect("renders");
    let two = scene
        .render(&tiny(Some(2)), &Progress::hidden())
        .expect("renders");
    assert_eq!(
        one.bits(),
        two.bits(),
        "the Cornell box on one thread (left) against two (right)"
    );
    assert!(
        one.pixels().iter().all(|p| p.is_finite()),
        "the Cornell box: expected finite pixels, got {} that are not",
        one.pixels().iter().filter(|p| !p.is_finite()).count()
    );
    // The light, seen from below, is brighter than anything it lights (its radiance is 18.4 in
    // red; a white wall returns at most 0.89·E/π): the brightest pixels are the light's, in the
    // top quarter of a square image, and nothing below it comes near.
    let square = RenderOverrides {
        resolution: Some(UVec2::splat(32)),
        spp: Some(16),
        ..tiny(Some(2))
    };
    let image = scene.render(&square, &Progress::hidden()).expect("renders");
    let red = |y: usize| image.pixels()[y * 32..(y + 1) * 32].iter().map(|p| p.x);
    let top = (0..8).flat_map(red).fold(0.0, f32::max);
    let below = (8..32).flat_map(red).fold(0.0, f32::max);
    assert!(
        top > 5.0 && below < 2.0,
        "the brightest red: expected above 5 in the top quarter and below 2 beneath it, got \
         {top} and {below}"
    );
}

#[test]
fn the_capstone_uses_every_chapter_and_renders_finite() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/capstone.toml");
    let scene = AreaLights::load(&path).expect("the capstone");
    let tables = &scene.description.tables;
    assert!(
        lens(tables).0 > 0.0,
        "depth of field: expected an aperture above 0, got {}",
        lens(tables).0
    );
    let shutter = shutter(tables).expect("a shutter");
    assert!(
        matches!(scene.world, MotionWorld::Moving(_)) && shutter.close() > shutter.open(),
        "motion blur: expected a moving world and a shutter that closes after it opens, got \
         moving {} and a shutter from {} to {}",
        matches!(scene.world, MotionWorld::Moving(_)),
        shutter.open(),
        shutter.close()
    );
    assert!(
        needs_paths(scene.world.materials()),
        "glass and fuzzy surfaces: expected materials that need the path tracer, got none"
    );
    let world = &scene.world;
    assert!(
        world
            .lights()
            .iter()
            .all(|l| matches!(l, SceneLight::Area(_))),
        "expected area lights only, got {} that are not",
        world
            .lights()
            .iter()
            .filter(|l| !matches!(l, SceneLight::Area(_)))
            .count()
    );
    let fuzzy = world.materials().iter().filter(|m| {
        use ch07_fuzzy::material::Fuzzy;
        m.is_fuzzy()
    });
    assert_eq!(
        fuzzy.count(),
        2,
        "fuzzy materials: a brushed metal and a frosted glass"
    );
    let image = scene
        .render(&tiny(Some(2)), &Progress::hidden())
        .expect("renders");
    // Finite (Mitchell–Netravali's negative lobes may take a pixel a little below 0).
    assert!(
        image.pixels().iter().all(|p| p.is_finite()),
        "the capstone: expected finite pixels, got {} that are not",
        image.pixels().iter().filter(|p| !p.is_finite()).count()
    );
}

/// The Cornell box with `from` replaced by `to`, which must occur.
fn edited(from: &str, to: &str) -> String {
    assert!(
        CORNELL_SCENE.contains(from),
        "the Cornell box: expected the text {from:?}, not found"
    );
    CORNELL_SCENE.replacen(from, to, 1)
}

/// The line of the first line of `text` that starts with `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.starts_with(needle))
        .unwrap_or_else(|| panic!("{needle:?} is not in the text"))
}

#[test]
fn bad_area_lights_are_refused_at_their_line_naming_the_key() {
    let light = "radiance = [18.387, 13.9873, 6.75357]";
    let corners = "p0 = [-0.23, 0.99, -0.18]\np1 = [0.23, 0.99, -0.18]\np2 = [-0.23, 0.99, 0.2]";
    let tiny_disc = "type = \"disc\"\ncentre = [0.0, 0.99, 0.0]\nnormal = [0.0, -1.0, 0.0]\n\
                     radius = 1e-6";
    // (from, to, the line's start, the key's path, what the message says)
    let cases = [
        (
            light,
            "radiance = [-1.0, 1.0, 1.0]",
            "radiance",
            "lights[0].radiance (parallelogram)",
            "negative",
        ),
        (
            "p2 = [-0.23, 0.99, 0.2]",
            "p2 = [0.69, 0.99, -0.18]",
            "[[lights]]",
            "lights[0] (parallelogram)",
            "collinear",
        ),
        (
            "p2 = [-0.23, 0.99, 0.2]",
            "p2 = [-0.23, 0.99, -0.17999]",
            "p2",
            "lights[0].p2 (parallelogram)",
            "the side from p0 to p2 1.001358e-5 is too small",
        ),
        (
            "samples = 1 ",
            "samples = 0 ",
            "samples",
            "lights[0].samples (parallelogram)",
            "0 samples per shading point: between 1 and 1024",
        ),
        (
            "samples = 1 ",
            "samples = 1025",
            "samples",
            "lights[0].samples (parallelogram)",
            "between 1 and 1024",
        ),
        (
            light,
            &format!("{light}\nsampling = \"cone\""),
            "sampling",
            "lights[0] (parallelogram)",
            "a parallelogram light has no key `sampling` (its keys: type, p0, p1, p2, radiance, \
             two_sided, samples)",
        ),
        (
            "type = \"parallelogram\"         # light",
            "type = \"spotlight\"",
            "type = \"spotlight\"",
            "lights[0].type (spotlight)",
            "spotlight",
        ),
        (
            &format!("type = \"parallelogram\"         # light\n{corners}"),
            tiny_disc,
            "radius = 1e-6",
            "lights[0].radius (disc)",
            "the radius 1e-6 is too small",
        ),
        (
            &format!("type = \"parallelogram\"         # light\n{corners}"),
            "type = \"sphere\"\ncentre = [9e5, 0.0, 0.0]\nradius = 2e5",
            "[[lights]]",
            "lights[0] (sphere)",
            "a point of the shape at 1.1e6 lies outside the supported range",
        ),
    ];
    for (from, to, at, path, says) in cases {
        let text = edited(from, to);
        let error = AreaLights::parse(Path::new("cornell-box.toml"), &text)
            .expect_err("refused")
            .to_string();
        let expected = format!("cornell-box.toml:{}:", line_of(&text, at));
        assert!(
            error.starts_with(&expected),
            "{to}: expected the error to start with {expected}, got {error}"
        );
        assert!(
            error.contains(&format!(" {path}: ")),
            "{to}: expected the key {path:?} in the error, got {error}"
        );
        assert!(
            error.contains(says),
            "{to}: expected {says:?} in the error, got {error}"
        );
    }
}

#[test]
fn a_mesh_light_without_triangles_is_refused() {
    let dir = tempfile::tempdir().expect("a folder");
    std::fs::write(dir.path().join("empty.obj"), "# no faces\nv 0 0 0\n").expect("written");
    let text = edited(
        "type = \"parallelogram\"         # light\np0 = [-0.23, 0.99, -0.18]\np1 = [0.23, 0.99, -0.18]\np2 = [-0.23, 0.99, 0.2]",
        "type = \"mesh\"\npath = \"empty.obj\"",
    );
    let file = dir.path().join("cornell-box.toml");
    let error = AreaLights::parse(&file, &text)
        .expect_err("refused")
        .to_string();
    assert!(
        error.contains("at least one triangle") || error.contains("no faces"),
        "expected \"at least one triangle\" or \"no faces\" in the error, got {error}"
    );
    assert!(
        error.contains("lights[0].path (mesh)"),
        "expected \"lights[0].path (mesh)\" in the error, got {error}"
    );
}

#[test]
fn a_light_seen_from_behind_is_black_unless_it_is_two_sided() {
    let scene = |two_sided: bool| {
        format!(
            r#"
[camera]
origin = [0.0, 3.0, 0.0]
focal = [0.0, -1.0, 0.0]
up = [0.0, 0.0, -1.0]
fov = 30.0

[film]
width = 8
height = 8
spp = 1
pattern = "center"
filter = "box"

[[lights]]
type = "parallelogram"         # facing down, away from the camera above it
p0 = [-1.0, 0.0, -1.0]
p1 = [1.0, 0.0, -1.0]
p2 = [-1.0, 0.0, 1.0]
radiance = [2.0, 2.0, 2.0]
two_sided = {two_sided}
"#
        )
    };
    for (two_sided, seen) in [(false, 0.0), (true, 2.0)] {
        let scene =
            AreaLights::parse(Path::new("behind.toml"), &scene(two_sided)).expect("a scene");
        let image = scene
            .render(&tiny(Some(1)), &Progress::hidden())
            .expect("renders");
        let centre = image.pixels()[8 * 24 + 12];
        assert_eq!(
            centre,
            glam::Vec3::splat(seen),
            "the centre pixel, two-sided {two_sided}"
        );
    }
}
