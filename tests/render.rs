//! `drt render SCENE.toml` as a user meets it: the shipped scenes render, the output is
//! deterministic and lands where it should, and every kind of bad input ends with a message
//! that says what and where, a non-zero exit, no panic and no image left behind.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A small valid scene; the tests below break one line of it at a time. Line numbers matter:
/// `[film]` is line 7, the sphere's `radius` line 21 and its `material` line 22.
const SCENE: &str = r#"[camera]
origin = [0.0, 0.0, 0.0]
focal = [0.0, 0.0, -1.0]
up = [0.0, 1.0, 0.0]
fov = 40.0

[film]
width = 8
height = 6
spp = 1
pattern = "uniform"
filter = "box"

[materials.white]
type = "lambertian"
albedo = [0.5, 0.5, 0.5]

[[shapes]]
type = "sphere"
centre = [0.0, 0.0, -3.0]
radius = 1.0
material = "white"

[[lights]]
type = "point"
position = [0.0, 2.0, 0.0]
intensity = [5.0, 5.0, 5.0]
"#;

fn drt(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drt"))
        .arg("render")
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the drt binary runs")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("chapters/03-antialiasing/scenes")
        .join(name)
}

/// A temporary folder holding `scene.toml`: [`SCENE`] with `from` replaced by `to`.
pub fn scene_with(from: &str, to: &str) -> tempfile::TempDir {
    assert!(SCENE.contains(from), "{from:?} is not in the scene");
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::write(dir.path().join("scene.toml"), SCENE.replacen(from, to, 1))
        .expect("the scene is written");
    dir
}

/// The files in `dir` and its sub-folders, other than `scene.toml` and meshes.
fn outputs(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).expect("a readable folder") {
            let path = entry.expect("a readable entry").path();
            if path.is_dir() {
                folders.push(path);
            } else if !path.extension().is_some_and(|e| e == "toml" || e == "obj") {
                found.push(path);
            }
        }
    }
    found
}

/// The scene in `dir` fails to render with a message containing each of `expected`, and leaves
/// no image (or temporary file) behind.
pub fn assert_refused(dir: &Path, args: &[&str], expected: &[&str]) {
    let out = drt(dir, &[&["scene.toml"], args].concat());
    let err = stderr(&out);
    assert!(
        !out.status.success(),
        "expected failure, got success: {err}"
    );
    assert!(!err.contains("panicked"), "panicked: {err}");
    for e in expected {
        assert!(err.contains(e), "expected {e:?} in: {err}");
    }
    assert_eq!(outputs(dir), Vec::<PathBuf>::new(), "{err}");
}

#[test]
fn a_shipped_scene_renders_to_out_named_after_the_scene_file() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let scene = shipped("spheres.toml");
    let scene = scene.to_str().expect("a UTF-8 path");
    let args = [
        scene, "--spp", "1", "--width", "16", "--height", "12", "--quiet",
    ];
    let out = drt(dir.path(), &args);
    assert!(out.status.success(), "{}", stderr(&out));
    let image = dir.path().join("out").join("spheres.png");
    assert!(image.is_file(), "no {}", image.display());
    assert_eq!(outputs(dir.path()), vec![image]);
}

#[test]
fn the_same_scene_and_seed_give_bit_identical_images() {
    let dir = scene_with("spp = 1", "spp = 2");
    for name in ["a.exr", "b.exr"] {
        let out = drt(dir.path(), &["scene.toml", "--seed", "9", "--out", name]);
        assert!(out.status.success(), "{}", stderr(&out));
    }
    let read = |name: &str| std::fs::read(dir.path().join(name)).expect("the image exists");
    assert_eq!(read("a.exr"), read("b.exr"));
    let out = drt(
        dir.path(),
        &["scene.toml", "--seed", "10", "--out", "c.exr"],
    );
    assert!(out.status.success(), "{}", stderr(&out));
    assert_ne!(read("a.exr"), read("c.exr"), "the seed changes the noise");
}

#[test]
fn a_syntax_error_names_the_file_line_and_column() {
    let dir = scene_with("[film]", "[film");
    assert_refused(dir.path(), &[], &["scene.toml:7:"]);
}

#[test]
fn an_unknown_key_is_an_error_not_ignored() {
    let dir = scene_with("spp = 1", "spp = 1\nsamples = 4");
    assert_refused(dir.path(), &[], &["scene.toml:11:1:", "samples"]);
    let dir = scene_with("radius = 1.0", "radius = 1.0\nradus = 2.0");
    assert_refused(
        dir.path(),
        &[],
        &["scene.toml:22:1: shapes[0] (sphere)", "radus"],
    );
    let dir = scene_with("radius = 1.0", "radius = 1.0\nnormal = [0.0, 1.0, 0.0]");
    assert_refused(dir.path(), &[], &["shapes[0] (sphere)", "no key `normal`"]);
}

#[test]
fn a_wrong_type_names_what_was_expected() {
    let dir = scene_with("width = 8", "width = \"eight\"");
    assert_refused(dir.path(), &[], &["scene.toml:8:9:", "u32"]);
    let dir = scene_with("radius = 1.0", "radius = [1.0]");
    assert_refused(
        dir.path(),
        &[],
        &[
            "scene.toml:21:10: shapes[0].radius (sphere)",
            "expected a radius",
        ],
    );
    let dir = scene_with("intensity = [5.0, 5.0, 5.0]", "intensity = \"bright\"");
    assert_refused(
        dir.path(),
        &[],
        &[
            "scene.toml:27:13: lights[0].intensity (point)",
            "expected three numbers",
        ],
    );
}

#[test]
fn zero_or_negative_sizes_are_errors() {
    let dir = scene_with("width = 8", "width = 0");
    assert_refused(
        dir.path(),
        &[],
        &["scene.toml:8:9:", "film.width: the width"],
    );
    let dir = scene_with("height = 6", "height = -6");
    assert_refused(dir.path(), &[], &["scene.toml:9:10:"]);
    let dir = scene_with("radius = 1.0", "radius = 0.0");
    assert_refused(
        dir.path(),
        &[],
        &["scene.toml:21:10:", "shapes[0].radius (sphere)"],
    );
    let dir = scene_with("radius = 1.0", "radius = -1.0");
    assert_refused(dir.path(), &[], &["shapes[0].radius (sphere)"]);
}

#[test]
fn zero_samples_or_pixels_on_the_command_line_are_errors() {
    let dir = scene_with("", "");
    assert_refused(dir.path(), &["--spp", "0"], &["--spp"]);
    assert_refused(dir.path(), &["--width", "0", "--height", "4"], &["--width"]);
    assert_refused(dir.path(), &["--width", "4"], &["--height"]);
}

#[test]
fn an_unknown_material_name_is_an_error_at_the_shape() {
    let dir = scene_with("material = \"white\"", "material = \"whte\"");
    assert_refused(
        dir.path(),
        &[],
        &[
            "scene.toml:22:12:",
            "shapes[0].material (sphere)",
            "\"whte\"",
            "white",
        ],
    );
}

#[test]
fn a_degenerate_shape_is_an_error_naming_it() {
    let collinear = "type = \"parallelogram\"\np0 = [0.0, 0.0, -3.0]\np1 = [1.0, 0.0, -3.0]\n\
                     p2 = [2.0, 0.0, -3.0]";
    let dir = scene_with(
        "type = \"sphere\"\ncentre = [0.0, 0.0, -3.0]\nradius = 1.0",
        collinear,
    );
    assert_refused(dir.path(), &[], &["shapes[0] (parallelogram)", "collinear"]);
}

#[test]
fn a_missing_obj_file_is_an_error_naming_the_resolved_path() {
    let dir = scene_with(
        "type = \"sphere\"\ncentre = [0.0, 0.0, -3.0]\nradius = 1.0",
        "type = \"mesh\"\npath = \"meshes/none.obj\"",
    );
    let resolved = Path::new("meshes").join("none.obj");
    let resolved = resolved.to_str().expect("a UTF-8 path");
    assert_refused(
        dir.path(),
        &[],
        &["scene.toml:20:8:", "shapes[0].path (mesh)", resolved],
    );
}

#[test]
fn a_malformed_obj_file_is_an_error_naming_its_line() {
    let dir = scene_with(
        "type = \"sphere\"\ncentre = [0.0, 0.0, -3.0]\nradius = 1.0",
        "type = \"mesh\"\npath = \"broken.obj\"",
    );
    std::fs::write(
        dir.path().join("broken.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 one 0\nf 1 2 3\n",
    )
    .expect("the mesh is written");
    assert_refused(
        dir.path(),
        &[],
        &["shapes[0].path (mesh)", "broken.obj:3:", "`one`"],
    );
}

#[test]
fn an_output_in_a_missing_folder_is_an_error_and_leaves_no_file() {
    let dir = scene_with("", "");
    assert_refused(
        dir.path(),
        &["--out", "no/such/image.png"],
        &["no/such", "does not exist"],
    );
}

#[test]
fn an_unknown_output_extension_is_an_error_and_leaves_no_file() {
    let dir = scene_with("", "");
    assert_refused(
        dir.path(),
        &["--out", "image.jpg"],
        &["image.jpg", ".png or .exr"],
    );
}

#[test]
fn a_missing_scene_file_is_an_error_naming_it() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    assert_refused(dir.path(), &[], &["cannot read scene.toml"]);
}

/// Numbers outside the supported range, vectors of the wrong length and slips in the file's
/// structure: each refused at its line and column, naming the item and what is allowed.
#[test]
fn out_of_range_and_malformed_values_are_refused_where_written() {
    let sphere = "type = \"sphere\"\ncentre = [0.0, 0.0, -3.0]\nradius = 1.0";
    let cases: [(&str, &str, &[&str]); 17] = [
        (
            "origin = [0.0, 0.0, 0.0]",
            "origin = [0.0, 1.0, 4.0, 5.0]",
            &["scene.toml:2:10: camera.origin: invalid length 4, expected three numbers"],
        ),
        (
            "origin = [0.0, 0.0, 0.0]",
            "origin = [0.0, 1.0, 4.0, \"x\"]",
            &["scene.toml:2:10: camera.origin: invalid length 4"],
        ),
        (
            "origin = [0.0, 0.0, 0.0]",
            "origin = [nan, 0.0, 0.0]",
            &["scene.toml:2:10: camera.origin: the number NaN is not a finite 32-bit float"],
        ),
        (
            "fov = 40.0",
            "fov = \"wide\"",
            &["scene.toml:5:7: camera.fov: invalid type: string \"wide\""],
        ),
        (
            "intensity = [5.0, 5.0, 5.0]",
            "intensity = [5.0, 1e999, 5.0]",
            &[
                "scene.toml:27:",
                "lights[0].intensity (point):",
                "overflowed",
            ],
        ),
        (
            "focal = [0.0, 0.0, -1.0]",
            "focal = [0.0, 0.0, -1e20]",
            &[
                "scene.toml:3:9: camera.focal: the coordinate -1e20 lies outside the supported range",
            ],
        ),
        (
            "radius = 1.0",
            "radius = 1e19",
            &[
                "scene.toml:18:1: shapes[0] (sphere): a point of the shape at",
                "±1e6",
            ],
        ),
        (
            "centre = [0.0, 0.0, -3.0]\nradius = 1.0",
            "centre = [3e38, 0.0, 0.0]\nradius = 3e38",
            &["scene.toml:20:10: shapes[0].centre (sphere): the coordinate 3e38 lies outside"],
        ),
        (
            sphere,
            "type = \"triangle\"\np0 = [-1e20, 0, -3]\np1 = [1e20, 0, -3]\np2 = [0, 1e20, -3]",
            &["scene.toml:20:6: shapes[0].p0 (triangle): the coordinate -1e20"],
        ),
        (
            "radius = 1.0",
            "radius = 1e-5",
            &["scene.toml:21:10: shapes[0].radius (sphere): the radius 1e-5 is too small"],
        ),
        (
            "intensity = [5.0, 5.0, 5.0]",
            "intensity = [3e38, 5.0, 5.0]",
            &["scene.toml:27:13: lights[0].intensity (point): the colour [3e38, 5, 5] exceeds"],
        ),
        (
            "width = 8",
            "width = 8\nwidth = 9",
            &["scene.toml:9:1: duplicate key `width`"],
        ),
        (
            "type = \"sphere\"",
            "type = true",
            &[
                "scene.toml:19:8: shapes[0].type: invalid type: boolean `true`, expected the shape `type`",
                "`parallelogram`",
            ],
        ),
        (
            "[materials.white]",
            "[materials]\nwhite = 5\n[materials.x]",
            &["scene.toml:15:9: materials.white: invalid type: integer `5`, expected a material"],
        ),
        (
            "[[shapes]]",
            "[shapes]",
            &[
                "scene.toml:18:1:",
                "write each item under its own `[[shapes]]`",
            ],
        ),
        (
            "width = 8\nheight = 6",
            "width = 100000\nheight = 100000",
            &[
                "scene.toml:8:9: film.width: an image of 100000 × 100000 pixels is too large",
                "447.0 GiB",
            ],
        ),
        (
            "[[lights]]",
            "[integrator]\nmax_depth = 4294967295\n\n[[lights]]",
            &["scene.toml:25:13: integrator.max_depth: a depth of 4294967295 bounces is too deep"],
        ),
    ];
    for (from, to, expected) in cases {
        let dir = scene_with(from, to);
        assert_refused(dir.path(), &[], expected);
    }
}

/// Work beyond the limits is refused with the limit before anything is built or allocated.
#[test]
fn work_beyond_the_limits_is_refused_before_the_render() {
    let dir = scene_with("", "");
    for (args, expected) in [
        (
            &["--width", "100000", "--height", "100000"][..],
            "an image of 100000 × 100000 pixels is too large",
        ),
        (&["--width", "4294967295", "--height", "1"], "is too large"),
        (
            &["--spp", "4294967295"],
            "4294967295 samples per pixel are too many: at most 65536",
        ),
        (
            &["--spp", "65536", "--width", "8192", "--height", "8192"],
            "too many for one render",
        ),
    ] {
        assert_refused(dir.path(), args, &[expected]);
    }
}

/// Outputs that cannot be written are refused before the render, each with one reason.
#[test]
fn unwritable_outputs_are_refused_before_the_render_with_one_reason() {
    let dir = scene_with("", "");
    std::fs::create_dir(dir.path().join("folder")).expect("a folder");
    std::fs::write(dir.path().join("afile"), "").expect("a file");
    for (out, expected) in [
        (
            "folder",
            "cannot write folder: it is a folder; name a file inside it",
        ),
        (
            "afile/x.png",
            "cannot write afile/x.png: afile is a file, not a folder",
        ),
    ] {
        let run = drt(dir.path(), &["scene.toml", "--out", out]);
        let err = stderr(&run);
        assert!(!run.status.success() && err.contains(expected), "{err}");
        assert_eq!(err.matches("cannot").count(), 1, "one reason: {err}");
    }
    std::fs::remove_file(dir.path().join("afile")).expect("removed");
    std::fs::remove_dir(dir.path().join("folder")).expect("removed");
    assert_eq!(outputs(dir.path()), Vec::<PathBuf>::new());
}

/// A byte that is not UTF-8, in the scene or in its mesh, is reported at its line.
#[test]
fn bytes_that_are_not_utf8_are_reported_at_their_line() {
    let dir = scene_with("", "");
    let path = dir.path().join("scene.toml");
    let mut bytes = std::fs::read(&path).expect("the scene");
    bytes.splice(0..0, b"# caf\xe9\n".iter().copied());
    std::fs::write(&path, bytes).expect("written");
    assert_refused(
        dir.path(),
        &[],
        &["scene.toml:1:6:", "0xe9 is not valid UTF-8"],
    );

    let dir = scene_with(
        "type = \"sphere\"\ncentre = [0.0, 0.0, -3.0]\nradius = 1.0",
        "type = \"mesh\"\npath = \"m.obj\"",
    );
    std::fs::write(dir.path().join("m.obj"), b"v 0 0 0\n# \xff\n").expect("written");
    assert_refused(
        dir.path(),
        &[],
        &["shapes[0].path (mesh)", "m.obj:2:3:", "0xff"],
    );
}

/// OBJ records that index what the file does not have, or give a zero normal, are refused at
/// their OBJ line.
#[test]
fn obj_indices_and_normals_are_checked_at_their_line() {
    let dir = scene_with(
        "type = \"sphere\"\ncentre = [0.0, 0.0, -3.0]\nradius = 1.0",
        "type = \"mesh\"\npath = \"m.obj\"",
    );
    let corners = "v 0 0 -3\nv 1 0 -3\nv 0 1 -3\n";
    for (records, expected) in [
        (
            "f 1/99 2/99 3/99\n",
            "m.obj:4: texture coordinate index 99 is out of range",
        ),
        ("vn 0 0 0\n", "m.obj:4: the normal [0, 0, 0] is zero"),
        (
            "v 0 3.4e38 0\n",
            "m.obj:4: the vertex coordinate 3.4e38 lies outside",
        ),
    ] {
        std::fs::write(dir.path().join("m.obj"), format!("{corners}{records}")).expect("written");
        assert_refused(dir.path(), &[], &["shapes[0].path (mesh)", expected]);
    }
}
