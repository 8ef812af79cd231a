//! The whole-workspace jobs: `drt gallery` writes the chosen chapters' figures, `drt report` their
//! CSV, plot and table, named as the rest of the workspace names them.
//!
//! The jobs run here on the first two chapters, whose figures and experiments take two seconds in
//! a test build (chapter 03's experiment alone takes half a minute): the jobs walk every chapter
//! through the same code, `src/chapters.rs` tests that its list holds every chapter and how a
//! chapter is named, and `.ci/run` runs both jobs on every chapter for the book, which refuses a
//! page whose generated files are missing.

use std::path::Path;
use std::process::Command;

fn drt(args: &[String]) {
    let out = Command::new(env!("CARGO_BIN_EXE_drt"))
        .args(args)
        .output()
        .expect("the drt binary runs");
    assert!(
        out.status.success(),
        "drt {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// The chapters run, chosen below by number and by crate name alike.
const CHAPTERS: [&str; 2] = ["ch01-random", "ch02-sampling"];
const CHOSEN: [&str; 4] = ["--chapter", "01", "--chapter", "ch02-sampling"];

fn job(name: &str, out: &Path) -> Vec<String> {
    let mut args = vec![name.to_owned(), "--quiet".into(), "--out".into()];
    args.push(out.to_str().unwrap().to_owned());
    args.extend(CHOSEN.iter().map(|a| (*a).to_owned()));
    args
}

#[test]
fn gallery_writes_figures_for_every_chapter() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("gallery");
    drt(&job("gallery", &out));
    let written: Vec<_> = std::fs::read_dir(&out).unwrap().collect();
    assert_eq!(written.len(), CHAPTERS.len(), "only the chosen chapters");
    for chapter in CHAPTERS {
        let figures: Vec<_> = std::fs::read_dir(out.join(chapter))
            .unwrap_or_else(|e| panic!("{chapter}: {e}"))
            .map(|e| e.unwrap().path())
            .collect();
        assert!(!figures.is_empty(), "{chapter} wrote no figure");
        for f in figures {
            let bytes = std::fs::read(&f).unwrap();
            match f.extension().and_then(|e| e.to_str()) {
                Some("svg") => assert!(bytes.starts_with(b"<svg"), "{} is not an SVG", f.display()),
                Some("png") => assert!(
                    bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
                    "{} is not a PNG",
                    f.display()
                ),
                _ => panic!("{}: a figure is an SVG or a PNG", f.display()),
            }
        }
    }
}

fn csv_strategies(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().expect("a header line");
    assert!(
        header.starts_with("strategy,n,seconds,rmse"),
        "{}: header {header}",
        path.display()
    );
    let mut names: Vec<String> = Vec::new();
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), 5, "{line}");
        let rmse: f64 = fields[3].parse().unwrap();
        let seconds: f64 = fields[2].parse().unwrap();
        assert!(rmse.is_finite() && rmse >= 0.0 && seconds > 0.0, "{line}");
        if !names.iter().any(|n| n == fields[0]) {
            names.push(fields[0].to_owned());
        }
    }
    names
}

#[test]
fn report_writes_csv_plot_and_table_per_chapter() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path();
    drt(&job("report", out));
    for chapter in CHAPTERS {
        assert!(
            out.join(format!("{chapter}.svg")).is_file(),
            "{chapter} plot"
        );
        assert!(
            out.join(format!("{chapter}.md")).is_file(),
            "{chapter} table"
        );
    }
    // Strategy names are spelt as the command line spells them.
    let random = csv_strategies(&out.join("ch01-random.csv"));
    for name in ["mt19937", "minstd", "randu", "lcg64", "pcg32"] {
        assert!(
            random.iter().any(|s| s == name),
            "{name} missing: {random:?}"
        );
    }
    let sampling = csv_strategies(&out.join("ch02-sampling.csv"));
    for name in [
        "parallelogram",
        "triangle",
        "disc-naive",
        "disc-uniform",
        "disc-concentric",
    ] {
        assert!(
            sampling.iter().any(|s| s == name),
            "{name} missing: {sampling:?}"
        );
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for chapter in CHAPTERS {
        assert!(report.contains(chapter), "report.md lacks {chapter}");
    }
    assert!(
        !report.contains("ch03-antialiasing"),
        "report.md holds a chapter not chosen"
    );
}

#[test]
fn a_chapter_that_does_not_exist_is_refused_and_nothing_is_written() {
    let dir = tempfile::tempdir().unwrap();
    for name in ["gallery", "report"] {
        let out = dir.path().join(name);
        let status = Command::new(env!("CARGO_BIN_EXE_drt"))
            .args([
                name,
                "--quiet",
                "--out",
                out.to_str().unwrap(),
                "--chapter",
                "10",
            ])
            .output()
            .expect("the drt binary runs");
        assert!(!status.status.success(), "{name} accepted chapter 10");
        let message = String::from_utf8_lossy(&status.stderr);
        assert!(
            message.contains("\"10\" names no chapter"),
            "{name}: {message}"
        );
        assert!(!out.exists(), "{name} wrote {}", out.display());
    }
}
