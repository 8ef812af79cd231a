//! The chapter's own program as a user meets it: CSV on standard output, a closed pipe that ends
//! it quietly, and bad input that ends with a message and a non-zero exit, never a panic.

use std::io::Read;
use std::process::{Command, Output, Stdio};

use ch02_sampling::{ShapeName, dump_csv};

fn program() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ch02-sampling"))
}

fn run(args: &[&str]) -> Output {
    program().args(args).output().expect("the program runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8(bytes.to_vec()).expect("UTF-8")
}

#[test]
fn dump_prints_a_header_and_one_line_per_sample() {
    for shape in ShapeName::ALL {
        let out = run(&[
            "dump",
            "--shape",
            shape.name(),
            "--seed",
            "3",
            "--count",
            "50",
        ]);
        assert!(
            out.status.success(),
            "dump --shape {shape}: expected success, got {}: {}",
            out.status,
            text(&out.stderr)
        );
        let stdout = text(&out.stdout);
        let mut lines = stdout.lines();
        let (header, columns) = if shape.is_planar() {
            ("x,y", 2)
        } else {
            ("x,y,z", 3)
        };
        assert_eq!(lines.next(), Some(header), "header of the dump of {shape}");
        let rows: Vec<Vec<f32>> = lines
            .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
            .collect();
        assert_eq!(
            rows.len(),
            50,
            "rows in the dump of {shape} with --count 50"
        );
        assert!(
            rows.iter()
                .all(|r| r.len() == columns && r.iter().all(|v| v.is_finite())),
            "dump of {shape}: expected {columns} finite numbers on every row, got the row {:?}",
            rows.iter()
                .find(|r| !(r.len() == columns && r.iter().all(|v| v.is_finite())))
        );
    }
}

#[test]
fn dump_uses_the_stream_of_its_seed() {
    let out = run(&[
        "dump",
        "--shape",
        "disc-concentric",
        "--seed",
        "11",
        "--count",
        "20",
    ]);
    let mut expected = Vec::new();
    dump_csv(ShapeName::DiscConcentric, 11, 20, &mut expected).unwrap();
    assert_eq!(
        text(&out.stdout),
        text(&expected),
        "dump --seed 11 against dump_csv with seed 11"
    );
    let other = run(&[
        "dump",
        "--shape",
        "disc-concentric",
        "--seed",
        "12",
        "--count",
        "20",
    ]);
    assert_ne!(
        out.stdout, other.stdout,
        "dumps with seeds 11 and 12: expected different samples"
    );
}

#[test]
fn a_closed_pipe_ends_the_dump_without_a_panic() {
    let mut child = program()
        .args(["dump", "--shape", "triangle", "--count", "100000000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the program starts");
    let mut first = [0u8; 64];
    child
        .stdout
        .take()
        .expect("piped")
        .read_exact(&mut first)
        .expect("some output");
    // Dropping the read end closes the pipe; the next write fails with EPIPE.
    let out = child.wait_with_output().expect("the program ends");
    let stderr = text(&out.stderr);
    assert!(
        !stderr.contains("panicked"),
        "dump into a closed pipe: expected no panic, got: {stderr}"
    );
    assert!(
        out.status.success(),
        "dump into a closed pipe: expected success, got {}: {stderr}",
        out.status
    );
}

#[test]
fn bad_input_is_a_clear_error() {
    for (args, expected) in [
        (vec!["dump", "--shape", "hexagon"], "hexagon"),
        (vec!["dump", "--shape", "triangle", "--count", "-3"], "-3"),
        (
            vec!["dump", "--shape", "triangle", "--seed", "x"],
            "invalid value",
        ),
    ] {
        let out = run(&args);
        let stderr = text(&out.stderr);
        assert!(
            !out.status.success(),
            "{args:?}: expected failure, got {}",
            out.status
        );
        assert!(
            !stderr.contains("panicked"),
            "{args:?}: expected an error, not a panic, got: {stderr}"
        );
        assert!(
            stderr.contains(expected),
            "{args:?}: expected stderr to mention {expected:?}, got: {stderr}"
        );
    }
}

#[test]
fn figures_into_a_file_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("taken");
    std::fs::write(&file, "").unwrap();
    let out = run(&["figures", "--quiet", "--out", file.to_str().unwrap()]);
    let stderr = text(&out.stderr);
    assert!(
        !out.status.success() && !stderr.contains("panicked"),
        "figures --out a file: expected an error without a panic, got {}: {stderr}",
        out.status
    );
    assert!(
        stderr.contains("cannot create the folder"),
        "figures --out a file: expected \"cannot create the folder\", got: {stderr}"
    );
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
    for name in ch02_sampling::gallery::FIGURES {
        let svg = std::fs::read_to_string(dir.path().join(name)).expect("the figure exists");
        assert!(
            svg.starts_with("<svg") && svg.contains("<circle"),
            "{name}: expected an SVG with sample points, got starts with \"<svg\": {}, contains \
             \"<circle\": {}",
            svg.starts_with("<svg"),
            svg.contains("<circle")
        );
    }
}
