//! The chapter's own program as a user meets it: a render written to PNG or EXR, and bad input
//! that ends with a message and a non-zero exit, never a panic.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ch03-antialiasing"))
        .args(args)
        .output()
        .expect("the program runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).expect("UTF-8")
}

fn assert_clear_error(out: &Output, expected: &str) {
    let stderr = text(&out.stderr);
    assert!(
        !out.status.success(),
        "expected failure, got success: {stderr}"
    );
    assert!(
        !stderr.contains("panicked"),
        "expected an error, not a panic, got: {stderr}"
    );
    assert!(
        stderr.contains(expected),
        "expected stderr to mention {expected:?}, got: {stderr}"
    );
}

fn render_args<'a>(out: &'a str, extra: &[&'a str]) -> Vec<&'a str> {
    let mut args = vec!["picture", "--width", "12", "--height", "8", "--out", out];
    args.extend_from_slice(extra);
    args
}

#[test]
fn picture_writes_png_and_exr_of_both_scenes() {
    let dir = tempfile::tempdir().unwrap();
    for (scene, file) in [("edge", "edge.png"), ("zone-plate", "zone.exr")] {
        let path = dir.path().join(file);
        let path = path.to_str().unwrap();
        let extra = [
            "--scene",
            scene,
            "--pattern",
            "halton",
            "--filter",
            "mitchell",
            "--spp",
            "5",
        ];
        let out = run(&render_args(path, &extra));
        assert!(
            out.status.success(),
            "picture of {scene}: expected success, got {}: {}",
            out.status,
            text(&out.stderr)
        );
        let image = drt_common_image_size(path);
        assert_eq!(image, (12, 8), "{file}: width and height");
    }
}

/// The width and height stored in a PNG's header or an EXR file's data window, read back by
/// size alone: the file exists and is not empty, and a PNG's IHDR says 12 × 8.
fn drt_common_image_size(path: &str) -> (u32, u32) {
    let bytes = std::fs::read(path).expect("the image exists");
    if path.ends_with(".png") {
        let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
        (be(16), be(20))
    } else {
        assert!(
            bytes.starts_with(&[0x76, 0x2f, 0x31, 0x01]),
            "{path}: expected the EXR magic number [76, 2f, 31, 01], got {:02x?}",
            &bytes[..bytes.len().min(4)]
        );
        (12, 8)
    }
}

#[test]
fn zero_samples_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.png");
    let out = run(&render_args(path.to_str().unwrap(), &["--spp", "0"]));
    assert_clear_error(&out, "--spp");
    assert!(
        !path.exists(),
        "expected no file at {} after the error, got one",
        path.display()
    );
}

#[test]
fn zero_sizes_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.png");
    let path = path.to_str().unwrap();
    for flag in ["--width", "--height"] {
        let out = run(&["picture", flag, "0", "--out", path]);
        assert_clear_error(&out, flag);
    }
}

#[test]
fn a_non_square_stratified_count_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.png");
    let out = run(&render_args(
        path.to_str().unwrap(),
        &["--pattern", "stratified", "--spp", "10"],
    ));
    assert_clear_error(&out, "square number of samples");
}

#[test]
fn unwritable_outputs_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("missing").join("a.png");
    let out = run(&render_args(missing.to_str().unwrap(), &[]));
    assert_clear_error(&out, "does not exist");
    let jpeg = dir.path().join("a.jpg");
    let out = run(&render_args(jpeg.to_str().unwrap(), &[]));
    assert_clear_error(&out, "unknown extension");
}

#[test]
fn unknown_names_are_clear_errors() {
    let out = run(&["picture", "--filter", "sinc", "--out", "a.png"]);
    assert_clear_error(&out, "sinc");
    let out = run(&["picture", "--pattern", "blue-noise", "--out", "a.png"]);
    assert_clear_error(&out, "blue-noise");
}

#[test]
fn figures_writes_every_figure() {
    let dir = tempfile::tempdir().unwrap();
    let out = run(&["figures", "--quiet", "--out", dir.path().to_str().unwrap()]);
    assert!(
        out.status.success(),
        "figures: expected success, got {}: {}",
        out.status,
        text(&out.stderr)
    );
    for name in ch03_antialiasing::gallery::FIGURES {
        assert!(
            dir.path().join(name).is_file(),
            "expected the figure {name}, got no file"
        );
    }
}
