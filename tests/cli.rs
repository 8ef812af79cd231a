//! The `drt` command as a user meets it: subcommands, outputs that others can check, and bad input
//! that ends with a message and a non-zero exit, never a panic.

use std::path::Path;
use std::process::{Command, Output};

fn drt(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drt"))
        .args(args)
        .output()
        .expect("the drt binary runs")
}

fn stdout(out: &Output) -> String {
    String::from_utf8(out.stdout.clone()).expect("stdout is UTF-8")
}

fn stderr(out: &Output) -> String {
    String::from_utf8(out.stderr.clone()).expect("stderr is UTF-8")
}

/// A failure the user can act on: non-zero exit, a message, and no panic.
fn assert_clear_error(out: &Output, expected: &str) {
    let err = stderr(out);
    assert!(
        !out.status.success(),
        "expected failure, got success: {err}"
    );
    assert!(!err.contains("panicked"), "panicked: {err}");
    assert!(
        err.to_lowercase().contains(&expected.to_lowercase()),
        "expected {expected:?} in: {err}"
    );
}

#[test]
fn help_lists_one_subcommand_per_chapter_and_the_workspace_jobs() {
    let out = drt(&["--help"]);
    assert!(out.status.success());
    let help = stdout(&out);
    for sub in [
        "random",
        "sampling",
        "antialiasing",
        "depth-of-field",
        "render",
        "gallery",
        "report",
        "assignment",
    ] {
        assert!(
            help.lines().any(|l| l.trim_start().starts_with(sub)),
            "{sub} missing from:\n{help}"
        );
    }
}

#[test]
fn mt19937_dump_starts_with_the_reference_output() {
    let out = drt(&[
        "random", "dump", "--rng", "mt19937", "--seed", "5489", "--count", "3",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let lines: Vec<String> = stdout(&out).lines().map(str::to_owned).collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[0], "3499211612");
}

#[test]
fn randu_dump_prints_its_first_output_not_its_seed() {
    let out = drt(&[
        "random", "dump", "--rng", "randu", "--seed", "1", "--count", "2",
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    // 65539 = 65539·1; then 65539² mod 2^31 = 393225.
    assert_eq!(stdout(&out), "65539\n393225\n");
}

#[test]
fn every_named_generator_dumps() {
    for rng in ["mt19937", "minstd", "randu", "lcg64", "pcg32"] {
        let out = drt(&[
            "random", "dump", "--rng", rng, "--seed", "7", "--count", "4",
        ]);
        assert!(out.status.success(), "{rng}: {}", stderr(&out));
        let text = stdout(&out);
        assert_eq!(text.lines().count(), 4, "{rng}");
        assert!(
            text.lines().all(|l| l.parse::<u32>().is_ok()),
            "{rng}: {text}"
        );
    }
}

#[test]
fn unknown_generator_is_a_clear_error() {
    let out = drt(&[
        "random", "dump", "--rng", "nope", "--seed", "1", "--count", "1",
    ]);
    assert_clear_error(&out, "nope");
}

#[test]
fn an_even_randu_seed_is_a_clear_error() {
    let out = drt(&[
        "random", "dump", "--rng", "randu", "--seed", "2", "--count", "1",
    ]);
    assert_clear_error(&out, "odd");
}

#[test]
fn sampling_dump_prints_csv_inside_each_shape() {
    type Contains = fn(f64, f64) -> bool;
    let inside: [(&str, Contains); 5] = [
        ("parallelogram", |x, y| {
            (0.0..=1.0).contains(&y) && x >= y && x <= 2.0 + y
        }),
        ("triangle", |x, y| {
            y >= 0.0 && y <= x + 1e-6 && y <= 2.0 - x + 1e-6
        }),
        ("disc-naive", |x, y| x * x + y * y <= 1.0 + 1e-6),
        ("disc-uniform", |x, y| x * x + y * y <= 1.0 + 1e-6),
        ("disc-concentric", |x, y| x * x + y * y <= 1.0 + 1e-6),
    ];
    for (shape, contains) in inside {
        let out = drt(&[
            "sampling", "dump", "--shape", shape, "--seed", "3", "--count", "200",
        ]);
        assert!(out.status.success(), "{shape}: {}", stderr(&out));
        let text = stdout(&out);
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("x,y"), "{shape}");
        let points: Vec<(f64, f64)> = lines
            .map(|l| {
                let (x, y) = l.split_once(',').expect("two columns");
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        assert_eq!(points.len(), 200, "{shape}");
        for (x, y) in points {
            assert!(contains(x, y), "{shape}: ({x}, {y}) outside");
        }
    }
}

#[test]
fn sampling_dump_is_deterministic() {
    let args = [
        "sampling", "dump", "--shape", "triangle", "--seed", "9", "--count", "50",
    ];
    assert_eq!(stdout(&drt(&args)), stdout(&drt(&args)));
}

#[test]
fn unknown_shape_is_a_clear_error() {
    let out = drt(&[
        "sampling", "dump", "--shape", "hexagon", "--seed", "1", "--count", "1",
    ]);
    assert_clear_error(&out, "hexagon");
}

#[test]
fn gallery_into_a_path_that_is_a_file_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("taken");
    std::fs::write(&file, "").unwrap();
    let out = drt(&["gallery", "--quiet", "--out", file.to_str().unwrap()]);
    assert_clear_error(&out, "cannot create the folder");
}

#[test]
fn the_depth_of_field_chapter_renders_its_scene_as_drt_render_does() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let scene = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/chapters/04-depth-of-field/scenes/focus.toml"
    );
    let small = [
        "--spp", "1", "--width", "12", "--height", "8", "--quiet", "--out",
    ];
    let (a, b) = (dir.path().join("a.exr"), dir.path().join("b.exr"));
    let chapter = drt(&[
        &["depth-of-field", "render", scene],
        &small[..],
        &[a.to_str().unwrap()],
    ]
    .concat());
    assert!(chapter.status.success(), "{}", stderr(&chapter));
    let newest = drt(&[&["render", scene], &small[..], &[b.to_str().unwrap()]].concat());
    assert!(newest.status.success(), "{}", stderr(&newest));
    assert_eq!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
}

#[test]
fn every_scene_chapter_renders_a_scene_file_of_its_own_with_the_same_options() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let chapters = [
        ("antialiasing", "03-antialiasing/scenes/spheres.toml"),
        ("depth-of-field", "04-depth-of-field/scenes/focus.toml"),
        ("motion-blur", "05-motion-blur/scenes/moving-spheres.toml"),
        ("refraction", "06-refraction/scenes/glass.toml"),
        ("fuzzy", "07-fuzzy/scenes/metals.toml"),
        ("area-lights", "08-area-lights/scenes/cornell-box.toml"),
        (
            "path-tracing",
            "09-path-tracing/scenes/cornell-box-path.toml",
        ),
    ];
    let root = env!("CARGO_MANIFEST_DIR");
    // A week's hand-out holds the chapters up to its own; the workspace holds every one.
    let held = chapters.iter().filter(|(_, scene)| {
        Path::new(root)
            .join("chapters")
            .join(&scene[..scene.find('/').unwrap()])
            .is_dir()
    });
    for &(chapter, scene) in held {
        let scene = format!("{root}/chapters/{scene}");
        let out = dir.path().join(format!("{chapter}.png"));
        let args = [
            chapter, "render", &scene, "--spp", "1", "--seed", "3", "--width", "8", "--height",
            "6", "--quiet", "--out",
        ];
        let run = drt(&[&args[..], &[out.to_str().unwrap()]].concat());
        assert!(run.status.success(), "{chapter}: {}", stderr(&run));
        assert!(out.is_file(), "{chapter} wrote no image");
    }
}

#[test]
fn chapter_03s_pictures_are_a_command_of_their_own_and_its_render_takes_a_file() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("zone.png");
    let run = drt(&[
        "antialiasing",
        "picture",
        "--scene",
        "zone-plate",
        "--spp",
        "1",
        "--width",
        "8",
        "--height",
        "8",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(run.status.success(), "{}", stderr(&run));
    assert!(out.is_file());
    assert_clear_error(
        &drt(&["antialiasing", "render", "--scene", "edge"]),
        "--scene",
    );
}
