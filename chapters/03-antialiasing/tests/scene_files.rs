//! The chapter's scene files: every shipped scene loads and renders to finite, non-negative
//! pixels, identically on one and two threads; bad files are refused at their line and column.

use ch03_antialiasing::AntiAliasing;
use ch03_antialiasing::scene_file::{CameraDescription, FilmDescription};
use drt_common::scene::{Scene, SceneFormat};
use std::path::{Path, PathBuf};

use ch03_antialiasing::pinhole::Pinhole;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::render::Filter;
use drt_common::shapes::Primitive;
use glam::{UVec2, Vec2, Vec3};

fn scenes_folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes")
}

/// Every `.toml` file of the scenes folder, sorted.
fn shipped_scenes() -> Vec<PathBuf> {
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(scenes_folder())
        .expect("the scenes folder exists")
        .map(|e| e.expect("a readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    scenes.sort();
    scenes
}

/// 16 × 12 pixels at 4 samples per pixel (a square, for the stratified pattern).
fn tiny(threads: Option<usize>) -> RenderOverrides {
    RenderOverrides {
        spp: Some(4),
        seed: Some(5),
        resolution: Some(UVec2::new(16, 12)),
        threads,
    }
}

fn render(scene: &Scene<AntiAliasing>, overrides: &RenderOverrides) -> LinearImage {
    scene
        .render(overrides, &Progress::hidden())
        .expect("the scene renders")
}

#[test]
fn the_chapter_ships_the_edge_spheres_and_mesh_scenes() {
    let names: Vec<String> = shipped_scenes()
        .iter()
        .filter_map(|p| p.file_stem()?.to_str().map(str::to_owned))
        .collect();
    assert_eq!(
        names,
        ["edge", "mesh", "spheres"],
        "scenes of the scenes folder"
    );
}

#[test]
fn no_nan_or_inf_in_any_pixel_of_any_shipped_scene() {
    for path in shipped_scenes() {
        let scene = AntiAliasing::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let image = render(&scene, &tiny(None));
        for (i, p) in image.pixels().iter().enumerate() {
            assert!(
                p.is_finite() && p.cmpge(Vec3::ZERO).all(),
                "{}: pixel {i}: expected finite and non-negative, got {p}",
                path.display()
            );
        }
        let lit = image
            .pixels()
            .iter()
            .filter(|p| p.max_element() > 0.0)
            .count();
        assert!(
            lit > 0,
            "{}: expected some lit pixels, got an all-black image",
            path.display()
        );
    }
}

#[test]
fn shipped_scenes_render_bit_identically_on_one_and_two_threads() {
    for path in shipped_scenes() {
        let scene = AntiAliasing::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let one = render(&scene, &tiny(Some(1)));
        let two = render(&scene, &tiny(Some(2)));
        let bits = |image: &LinearImage| -> Vec<[u32; 3]> {
            image
                .pixels()
                .iter()
                .map(|p| p.to_array().map(f32::to_bits))
                .collect()
        };
        assert_eq!(
            bits(&one),
            bits(&two),
            "{}: pixel bits on one thread against two",
            path.display()
        );
    }
}

#[test]
fn the_mesh_scene_reads_its_obj_file_relative_to_the_scene() {
    let scene =
        AntiAliasing::load(&scenes_folder().join("mesh.toml")).expect("the mesh scene loads");
    assert_eq!(
        scene.world.geometry().primitives().len(),
        20,
        "an icosahedron's faces"
    );
    assert_eq!(scene.world.geometry().planes().len(), 1, "the floor");
}

/// Where `camera` sees the point `q`, in film pixels: the inverse of `d = f + p_x·s_x + p_y·s_y`
/// (the screen axes are orthogonal to `f` and to each other).
fn film_point(camera: &Pinhole, q: Vec3) -> Vec2 {
    let d = q - camera.origin();
    let on_focal_plane = d * (camera.focal().length_squared() / d.dot(camera.focal()));
    let p = Vec2::new(
        on_focal_plane.dot(camera.s_x()) / camera.s_x().length_squared(),
        on_focal_plane.dot(camera.s_y()) / camera.s_y().length_squared(),
    );
    (p + 1.0) / 2.0 * camera.resolution().as_vec2()
}

#[test]
fn edge_scene_pixels_off_the_edge_are_exactly_black_or_white() {
    let scene =
        AntiAliasing::load(&scenes_folder().join("edge.toml")).expect("the edge scene loads");
    let overrides = tiny(None);
    let image = render(&scene, &overrides);
    let c = scene.description.required::<CameraDescription>();
    let camera = Pinhole::new(
        c.origin.vec3(),
        c.focal.vec3(),
        c.up.vec3(),
        c.fov,
        scene
            .description
            .required::<FilmDescription>()
            .resolution_with(&overrides),
    )
    .expect("a valid camera");
    // The first shape is the white parallelogram; its side p0 → p1 is the edge.
    let Primitive::Parallelogram(white) = scene.world.geometry().primitives()[0] else {
        panic!("the edge scene starts with a parallelogram");
    };
    let [p0, p1, p2] = white.corners().map(|q| film_point(&camera, q));
    let side = |x: Vec2| (p1 - p0).perp_dot(x - p0);
    let white_side = side(p2).signum();
    let mut grey = 0;
    for y in 0..image.height() {
        for x in 0..image.width() {
            let corners = [(0, 0), (1, 0), (0, 1), (1, 1)].map(|(i, j)| UVec2::new(x + i, y + j));
            // A small margin in pixels keeps corners on the edge out of the exact cases.
            let sides = corners.map(|k| side(k.as_vec2()) * white_side);
            let value = image.get(x, y);
            if sides.iter().all(|&s| s > 1e-3) {
                assert_eq!(value, Vec3::ONE, "pixel ({x}, {y}) lies on the white side");
            } else if sides.iter().all(|&s| s < -1e-3) {
                assert_eq!(value, Vec3::ZERO, "pixel ({x}, {y}) lies on the black side");
            } else if value.x > 0.0 && value.x < 1.0 {
                grey += 1;
            }
        }
    }
    assert!(
        grey > 0,
        "expected grey pixels where the edge crosses, got none: no anti-aliasing"
    );
}

#[test]
fn spheres_at_16_by_12() {
    let scene = AntiAliasing::load(&scenes_folder().join("spheres.toml")).expect("the scene loads");
    insta::assert_snapshot!(render(&scene, &tiny(None)).block_means());
}

/// A valid scene with one sphere, for breaking one line at a time (`[film]` is line 1, the
/// sphere's `material` line 14).
const SCENE: &str = r#"[film]
width = 8
height = 6
spp = 4
pattern = "stratified"
filter = "tent"

[materials.white]
type = "lambertian"
albedo = [0.5, 0.5, 0.5]

[[shapes]]
type = "sphere"
centre = [0.0, 0.0, -3.0]
material = "white"
radius = 1.0

[camera]
origin = [0.0, 0.0, 0.0]
focal = [0.0, 0.0, -1.0]
up = [0.0, 1.0, 0.0]
fov = 40.0
"#;

fn refused(from: &str, to: &str) -> String {
    assert!(
        SCENE.contains(from),
        "expected {from:?} in the test scene, got no such text"
    );
    match AntiAliasing::parse(Path::new("s.toml"), &SCENE.replacen(from, to, 1)) {
        Ok(_) => panic!("{from:?} → {to:?}: expected the scene to be refused, got it accepted"),
        Err(e) => e.to_string(),
    }
}

/// `text`, the test scene with `keys` added to its film, is refused at the film's line with a
/// message that says `says`.
fn assert_film_key_refused(text: &str, keys: &str, says: &str) {
    let e = AntiAliasing::parse(Path::new("s.toml"), text)
        .map(|_| ())
        .expect_err(keys)
        .to_string();
    assert!(
        e.starts_with("s.toml:5:") && e.contains(says),
        "{keys}: expected an error at s.toml:5 that says {says:?}, got \"{e}\""
    );
}

#[test]
fn the_test_scene_is_valid() {
    let scene = AntiAliasing::parse(Path::new("s.toml"), SCENE).expect("the scene parses");
    assert_eq!(scene.world.max_depth(), 5, "max depth of the test scene");
    assert!(
        scene.world.lights().is_empty(),
        "lights of the test scene: expected none, got {}",
        scene.world.lights().len()
    );
}

#[test]
fn unknown_names_of_patterns_filters_and_materials_are_refused_where_written() {
    let e = refused("\"tent\"", "\"triangle\"");
    assert!(
        e.starts_with("s.toml:6:10: "),
        "filter \"triangle\": expected an error at s.toml:6:10, got \"{e}\""
    );
    assert!(
        e.contains("`mitchell`"),
        "filter \"triangle\": expected the error to name `mitchell`, got \"{e}\""
    );
    let e = refused("material = \"white\"", "material = \"snow\"");
    assert!(
        e.starts_with("s.toml:15:12: shapes[0].material (sphere): unknown material"),
        "material \"snow\": expected an error starting \"s.toml:15:12: shapes[0].material \
         (sphere): unknown material\", got \"{e}\""
    );
}

#[test]
fn unknown_keys_are_refused_in_every_table() {
    for (from, to, expected) in [
        (
            "fov = 40.0",
            "fov = 40.0\nzoom = 2.0",
            "camera: the table has no key `zoom` (its keys: origin, focal, up, fov)",
        ),
        (
            "spp = 4",
            "spp = 4\nsamples = 4",
            "film: the table has no key `samples` (its keys: width, height, spp, pattern, \
             filter, filter_sigma, filter_radius, seed, refine)",
        ),
        (
            "albedo",
            "colour = [0.1, 0.1, 0.1]\nalbedo",
            "s.toml:10:1: materials.white (lambertian): a lambertian material has no key \
             `colour` (its keys: type, albedo)",
        ),
        (
            "radius = 1.0",
            "radius = 1.0\nradus = 1.0",
            "shapes[0] (sphere): a sphere shape has no key `radus` (its keys: type, centre, \
             radius, material)",
        ),
        (
            "[camera]",
            "[lens]\nradius = 1.0\n\n[camera]",
            "unknown table `lens`",
        ),
    ] {
        let e = refused(from, to);
        assert!(
            e.contains(expected),
            "{to:?}: expected the error to contain {expected:?}, got \"{e}\""
        );
    }
}

#[test]
fn a_focal_length_below_the_supported_range_is_refused_at_the_focal_vector() {
    let e = refused("focal = [0.0, 0.0, -1.0]", "focal = [0.0, 0.0, -1e-22]");
    // (Its length, through a denormal square, is not quite 1e-22.)
    assert!(
        e.starts_with("s.toml:20:9: camera.focal: the focal length "),
        "focal length 1e-22: expected an error starting \"s.toml:20:9: camera.focal: the focal \
         length \", got \"{e}\""
    );
    assert!(
        e.contains("is too small: it must be at least 1e-4"),
        "focal length 1e-22: expected \"is too small: it must be at least 1e-4\", got \"{e}\""
    );
    let shortest = "focal = [0.0, 0.0, -0.0001]";
    let scene = SCENE.replacen("focal = [0.0, 0.0, -1.0]", shortest, 1);
    assert!(
        AntiAliasing::parse(Path::new("s.toml"), &scene).is_ok(),
        "{shortest}: expected the shortest focal length to be accepted, got {:?}",
        AntiAliasing::parse(Path::new("s.toml"), &scene).err()
    );
}

#[test]
fn a_non_square_stratified_count_is_refused_at_the_spp() {
    let e = refused("spp = 4", "spp = 5");
    assert!(
        e.starts_with("s.toml:4:7: film.spp: stratified"),
        "spp = 5 with the stratified pattern: expected an error starting \"s.toml:4:7: film.spp: \
         stratified\", got \"{e}\""
    );
}

#[test]
fn zero_samples_in_the_file_or_the_overrides_are_refused() {
    let e = refused("spp = 4", "spp = 0");
    assert!(
        e.starts_with("s.toml:4:7: film.spp: "),
        "spp = 0: expected an error starting \"s.toml:4:7: film.spp: \", got \"{e}\""
    );
    let scene = AntiAliasing::parse(Path::new("s.toml"), SCENE).expect("the scene parses");
    for spp in [0, 2] {
        let overrides = RenderOverrides {
            spp: Some(spp),
            ..RenderOverrides::default()
        };
        assert!(
            scene.render(&overrides, &Progress::hidden()).is_err(),
            "spp = {spp} overriding the stratified pattern's 4: expected an error, got an image"
        );
    }
}

#[test]
fn a_camera_looking_along_its_up_vector_is_refused() {
    let e = refused("up = [0.0, 1.0, 0.0]", "up = [0.0, 0.0, -2.0]");
    assert!(
        e.starts_with("s.toml:18:1: camera: "),
        "up along the focal vector: expected an error starting \"s.toml:18:1: camera: \", got \
         \"{e}\""
    );
}

#[test]
fn a_gaussian_takes_its_sigma_and_radius_and_no_other_filter_does() {
    let gaussian = SCENE.replacen("\"tent\"", "\"gaussian\"", 1);
    let with = |keys: &str| gaussian.replacen("spp = 4", &format!("spp = 4\n{keys}"), 1);
    let scene = AntiAliasing::parse(
        Path::new("s.toml"),
        &with("filter_sigma = 0.5\nfilter_radius = 2.0"),
    )
    .expect("a Gaussian of σ 0.5 and radius 2");
    let filter = scene
        .description
        .required::<FilmDescription>()
        .filter()
        .expect("a filter");
    assert_eq!(
        filter.radius(),
        Vec2::splat(2.0),
        "radius of a Gaussian with filter_radius = 2.0"
    );
    // The reference renderer's filter: exp(−x²/2σ²) − exp(−r²/2σ²) per axis, at the centre.
    let floor = (-2.0f32 * 2.0 / (2.0 * 0.25)).exp();
    assert!(
        (filter.evaluate(Vec2::ZERO) - (1.0 - floor).powi(2)).abs() < 1e-6,
        "Gaussian of σ 0.5 and radius 2 at the centre: expected (1 − e^−8)² = {} ± 1e-6, got {}",
        (1.0 - floor).powi(2),
        filter.evaluate(Vec2::ZERO)
    );
    let plain = AntiAliasing::parse(Path::new("s.toml"), &gaussian).expect("the default Gaussian");
    assert_eq!(
        plain
            .description
            .required::<FilmDescription>()
            .filter()
            .expect("a filter"),
        ch03_antialiasing::filter::FilterName::Gaussian.build(),
        "filter of a gaussian without keys against the default Gaussian"
    );
    for (keys, says) in [
        ("filter_sigma = 0.0", "filter_sigma"),
        ("filter_sigma = nan", "filter_sigma"),
        ("filter_radius = -1.0", "filter_radius"),
        ("filter_radius = 9.0", "at most 8"),
    ] {
        assert_film_key_refused(&with(keys), keys, says);
    }
    let e = refused("spp = 4", "spp = 4\nfilter_sigma = 0.5");
    assert!(
        e.contains("only the gaussian filter takes filter_sigma"),
        "filter_sigma with the tent filter: expected \"only the gaussian filter takes \
         filter_sigma\", got \"{e}\""
    );
}

#[test]
fn refine_takes_a_power_of_four_and_a_pattern_that_extends() {
    let sobol = SCENE.replacen("\"stratified\"", "\"sobol\"", 1);
    let with = |text: &str, keys: &str| text.replacen("spp = 4", &format!("spp = 4\n{keys}"), 1);
    for most in [4, 16, 64] {
        AntiAliasing::parse(
            Path::new("s.toml"),
            &with(&sobol, &format!("refine = {most}")),
        )
        .unwrap_or_else(|e| panic!("refine = {most}: {e}"));
    }
    for (text, keys, says) in [
        (&sobol, "refine = 8", "must be 4, 16 or 64, not 8"),
        (&sobol, "refine = 0", "must be 4, 16 or 64, not 0"),
        (&SCENE.to_string(), "refine = 16", "not stratified"),
        (&sobol, "refine = -4", "expected u32"),
    ] {
        assert_film_key_refused(&with(text, keys), keys, says);
    }
}

#[test]
fn a_refined_render_is_the_same_on_one_and_two_threads_and_differs_from_a_plain_one() {
    let path = scenes_folder().join("spheres.toml");
    let text = std::fs::read_to_string(&path).expect("the scene reads");
    let sobol = text.replacen("\"stratified\"", "\"sobol\"", 1);
    let refined = sobol.replacen("seed = 7", "seed = 7\nrefine = 16", 1);
    let plain = AntiAliasing::parse(&path, &sobol).expect("the scene parses");
    let refined = AntiAliasing::parse(&path, &refined).expect("the scene parses");
    let one = render(&refined, &tiny(Some(1)));
    assert_eq!(
        one.bits(),
        render(&refined, &tiny(Some(2))).bits(),
        "bits of the refined render on one thread against two"
    );
    assert_ne!(
        one.bits(),
        render(&plain, &tiny(Some(1))).bits(),
        "bits of the refined render against the plain one: expected them to differ"
    );
    assert!(
        one.pixels()
            .iter()
            .all(|p| p.is_finite() && p.min_element() >= 0.0),
        "refined render: expected finite non-negative pixels, got {:?}",
        one.pixels()
            .iter()
            .find(|p| !(p.is_finite() && p.min_element() >= 0.0))
    );
}
