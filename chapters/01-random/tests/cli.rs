//! The chapter's command line, run as a program.

use std::io::{BufRead, BufReader};
use std::process::{Command, Output, Stdio};

fn chapter(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ch01-random"))
        .args(args)
        .output()
        .expect("the chapter's binary runs")
}

fn stdout_lines(output: &Output) -> Vec<String> {
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(str::to_owned)
        .collect()
}

#[test]
fn dump_prints_the_first_output_first() {
    let randu = chapter(&["dump", "--rng", "randu", "--seed", "1", "--count", "3"]);
    assert!(
        randu.status.success(),
        "dump of randu: expected success, got {}: {}",
        randu.status,
        String::from_utf8_lossy(&randu.stderr)
    );
    assert_eq!(
        stdout_lines(&randu),
        ["65539", "393225", "1769499"],
        "first three outputs of randu from seed 1"
    );
    let mt = chapter(&[
        "dump", "--rng", "mt19937", "--seed", "5489", "--count", "10000",
    ]);
    let lines = stdout_lines(&mt);
    assert_eq!(
        lines.len(),
        10_000,
        "lines printed by dump --count 10000, stderr: {}",
        String::from_utf8_lossy(&mt.stderr)
    );
    assert_eq!(
        lines[0], "3499211612",
        "first output of mt19937 from seed 5489"
    );
    assert_eq!(
        lines[9_999], "4123659995",
        "10000th output of mt19937 from seed 5489"
    );
}

#[test]
fn dump_of_minstd_prints_the_31_bit_state() {
    let minstd = chapter(&["dump", "--rng", "minstd", "--seed", "1", "--count", "2"]);
    assert_eq!(
        stdout_lines(&minstd),
        ["16807", "282475249"],
        "first two outputs of minstd from seed 1, stderr: {}",
        String::from_utf8_lossy(&minstd.stderr)
    );
}

#[test]
fn out_of_range_seeds_are_clear_errors() {
    for (rng, seed, rule) in [
        ("randu", "2", "odd seed"),
        ("minstd", "0", "1 ≤ seed < 2^31 − 1"),
        ("minstd1993", "2147483647", "1 ≤ seed < 2^31 − 1"),
        ("mt19937", "4294967296", "32 bits"),
    ] {
        let out = chapter(&["dump", "--rng", rng, "--seed", seed]);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(1),
            "exit code of dump --rng {rng} --seed {seed}, stderr: {stderr}"
        );
        assert!(
            stderr.starts_with("error: ") && stderr.contains(rule),
            "--rng {rng} --seed {seed}: expected stderr to start with \"error: \" and name the \
             rule \"{rule}\", got: {stderr}"
        );
        assert!(
            !stderr.contains("panicked"),
            "--rng {rng} --seed {seed}: expected an error, not a panic, got: {stderr}"
        );
        assert!(
            out.stdout.is_empty(),
            "--rng {rng} --seed {seed}: expected no output, got: {}",
            String::from_utf8_lossy(&out.stdout)
        );
    }
}

#[test]
fn unknown_generators_and_bad_counts_are_refused_by_the_parser() {
    for args in [
        ["dump", "--rng", "rand48", "--count", "1"],
        ["dump", "--rng", "pcg32", "--count", "-1"],
    ] {
        let out = chapter(&args);
        assert!(
            !out.status.success(),
            "{}: expected the parser to refuse it, got {}",
            args.join(" "),
            out.status
        );
        assert!(
            !String::from_utf8_lossy(&out.stderr).contains("panicked"),
            "{}: expected a parser error, not a panic, got: {}",
            args.join(" "),
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn evenness_finds_randus_planes_and_not_pcgs() {
    let randu = chapter(&["evenness", "--rng", "randu", "--seed", "1"]);
    assert!(
        randu.status.success(),
        "evenness of randu: expected success, got {}: {}",
        randu.status,
        String::from_utf8_lossy(&randu.stderr)
    );
    let text = String::from_utf8_lossy(&randu.stdout);
    assert!(
        text.contains("15 planes, [-5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9]"),
        "evenness of randu: expected \"15 planes, [-5, …, 9]\", got: {text}"
    );
    let pcg = chapter(&["evenness", "--rng", "pcg32", "--seed", "1"]);
    let text = String::from_utf8_lossy(&pcg.stdout);
    assert!(
        text.contains("the triples do not lie on them"),
        "evenness of pcg32: expected \"the triples do not lie on them\", got: {text}"
    );
    assert_eq!(
        text.lines().filter(|l| l.contains("χ² =")).count(),
        3,
        "lines with \"χ² =\" in the evenness report of pcg32: {text}"
    );
    let bad = chapter(&["evenness", "--rng", "minstd", "--seed", "0"]);
    assert_eq!(
        bad.status.code(),
        Some(1),
        "exit code of evenness --rng minstd --seed 0, stderr: {}",
        String::from_utf8_lossy(&bad.stderr)
    );
}

#[test]
fn a_closed_pipe_ends_the_dump_quietly() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ch01-random"))
        .args(["dump", "--rng", "xoshiro128pp", "--count", "100000000"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the chapter's binary runs");
    let mut first = String::new();
    let mut reader = BufReader::new(child.stdout.take().expect("piped"));
    reader.read_line(&mut first).expect("one line");
    drop(reader);
    let out = child.wait_with_output().expect("the dump ends");
    assert!(
        first.trim().parse::<u32>().is_ok(),
        "first line of the dump: expected a 32-bit number, got {first:?}"
    );
    assert!(
        out.status.success(),
        "dump into a closed pipe: expected success, got {}",
        out.status
    );
    assert!(
        out.stderr.is_empty(),
        "dump into a closed pipe: expected nothing on stderr, got: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn figures_are_written_with_their_documented_names() {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let out = dir.path().join("gallery");
    let run = chapter(&[
        "figures",
        "--out",
        out.to_str().expect("utf-8 path"),
        "--quiet",
    ]);
    assert!(
        run.status.success(),
        "figures: expected success, got {}: {}",
        run.status,
        String::from_utf8_lossy(&run.stderr)
    );
    for name in ch01_random::gallery::FIGURES {
        let svg = std::fs::read_to_string(out.join(name)).expect(name);
        assert!(
            svg.starts_with("<svg"),
            "{name}: expected an SVG file starting with \"<svg\", got {:?}",
            svg.chars().take(40).collect::<String>()
        );
    }
}
