//! `drt assignment --check`: the proof that the tests test.
//!
//! For each chosen chapter, in one copy of the workspace rewritten in place between steps:
//! (a) with every solution in place, the chapter's tests pass; (b) with every region stubbed,
//! the tests compile and fail; (c) with each region alone stubbed, the tests compile and fail,
//! so every region is covered by at least one test. Cargo builds into one target folder that
//! every step and every run reuses, so a step recompiles the chapter's crates and nothing else.
//! The copy's sources are newer than the workspace's, so a stubbed build left in that folder would
//! look up to date to the workspace itself: each chapter's artifacts are cleaned from it when the
//! chapter is done, and the workspace's next build compiles them again from its own sources.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, bail};

use super::copy::{Stubs, copy_workspace, write_chapter};
use super::readme::plural;
use super::workspace::Chapter;

/// How many lines of cargo's output a violated step shows.
const TAIL_LINES: usize = 40;

/// Where the check works: the copy and cargo's target folder.
#[derive(Debug, Clone)]
pub struct Places {
    /// The workspace to copy.
    pub root: PathBuf,
    /// The folder of the copy; `None` for a temporary folder removed at the end.
    pub out: Option<PathBuf>,
    /// Cargo's target folder, reused across steps and runs.
    pub target_dir: PathBuf,
}

/// Runs every step for every chapter, printing one line per step and a summary.
///
/// # Errors
/// When the copy cannot be made or rewritten, cargo cannot be started, or any requirement is
/// violated (the error names each one).
pub fn run(places: &Places, chapters: &[Chapter]) -> anyhow::Result<()> {
    let started = Instant::now();
    // The temporary folder, if any, lives until the end of the check and is then removed.
    let (copy, _temporary) = match &places.out {
        Some(out) => (out.clone(), None),
        None => {
            let dir = tempfile::tempdir().context("cannot create a temporary folder")?;
            (dir.path().to_path_buf(), Some(dir))
        }
    };
    copy_workspace(&places.root, &copy)?;
    let cargo = Cargo {
        program: std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()),
        copy: copy.clone(),
        target_dir: places.target_dir.clone(),
    };
    let mut log = Log::default();
    for chapter in chapters {
        check_chapter(&cargo, &copy, chapter, &mut log)?;
    }
    let regions: usize = chapters.iter().map(Chapter::region_count).sum();
    let seconds = started.elapsed().as_secs_f64();
    let scope = format!(
        "{} {}, {regions} {}, {} {}",
        chapters.len(),
        plural(chapters.len(), "chapter"),
        plural(regions, "region"),
        log.steps,
        plural(log.steps, "step")
    );
    if log.violations.is_empty() {
        println!("check: {scope}: every requirement holds ({seconds:.1} s)");
        return Ok(());
    }
    let violated = log.violations.len();
    println!("check: {scope}: {violated} violated ({seconds:.1} s)");
    bail!(
        "{violated} of {} requirements violated:\n  {}",
        log.steps,
        log.violations.join("\n  ")
    )
}

/// The steps of one chapter; the copy holds every solution again when this returns `Ok`.
fn check_chapter(
    cargo: &Cargo,
    copy: &Path,
    chapter: &Chapter,
    log: &mut Log,
) -> anyhow::Result<()> {
    let package = &chapter.package;
    let count = chapter.region_count();

    write_chapter(copy, chapter, Stubs::None)?;
    let step = format!("{package}  solution");
    let tests = cargo.test(package, false)?;
    if !tests.success {
        let why = "the tests fail with every solution in place, so no stub was tried";
        log.record(&step, "tests pass", tests.seconds, Some((why, &tests)));
        return Ok(());
    }
    log.record(&step, "tests pass", tests.seconds, None);

    write_chapter(copy, chapter, Stubs::All)?;
    let step = format!("{package}  all {count} regions");
    let why = "the tests pass with every region stubbed";
    stubbed_tests_fail(cargo, package, &step, why, log)?;

    let mut number = 0;
    for (file_index, file) in chapter.files.iter().enumerate() {
        for (region_index, region) in file.regions.iter().enumerate() {
            number += 1;
            let stubs = Stubs::One {
                file: file_index,
                region: region_index,
            };
            write_chapter(copy, chapter, stubs)?;
            let step = format!(
                "{package}  region {number}/{count} {}:{} {}",
                file.path.display(),
                region.open_line,
                region.function
            );
            let why = "the tests pass with this region stubbed: no test covers it";
            stubbed_tests_fail(cargo, package, &step, why, log)?;
        }
    }
    write_chapter(copy, chapter, Stubs::None)?;
    cargo.clean(package)
}

/// The step in which some regions are stubbed: the tests must compile, then fail; `passing`
/// says what it means when they pass.
fn stubbed_tests_fail(
    cargo: &Cargo,
    package: &str,
    step: &str,
    passing: &str,
    log: &mut Log,
) -> anyhow::Result<()> {
    let build = cargo.test(package, true)?;
    if !build.success {
        let why = ("the stubbed code does not compile", &build);
        log.record(step, "tests fail", build.seconds, Some(why));
        return Ok(());
    }
    let tests = cargo.test(package, false)?;
    let verdict = tests.success.then_some((passing, &tests));
    log.record(step, "tests fail", build.seconds + tests.seconds, verdict);
    Ok(())
}

/// What the check has seen so far.
#[derive(Debug, Default)]
struct Log {
    steps: usize,
    violations: Vec<String>,
}

impl Log {
    /// Prints the line of a step; `violated` holds the reason and the run that shows it.
    fn record(&mut self, step: &str, expected: &str, seconds: f64, violated: Option<(&str, &Run)>) {
        self.steps += 1;
        match violated {
            None => println!("{step}  {expected}  ok  ({seconds:.1} s)"),
            Some((why, run)) => {
                println!("{step}  {expected}  VIOLATED: {why}  ({seconds:.1} s)");
                for line in run.tail(TAIL_LINES) {
                    println!("    | {line}");
                }
                self.violations.push(format!("{step}: {why}"));
            }
        }
    }
}

/// Cargo, run in the copy with the shared target folder.
struct Cargo {
    program: OsString,
    copy: PathBuf,
    target_dir: PathBuf,
}

/// The outcome of one cargo run.
struct Run {
    success: bool,
    output: String,
    seconds: f64,
}

impl Run {
    /// The last `n` lines of the output.
    fn tail(&self, n: usize) -> impl Iterator<Item = &str> {
        let lines: Vec<&str> = self.output.lines().collect();
        let skip = lines.len().saturating_sub(n);
        lines.into_iter().skip(skip)
    }
}

impl Cargo {
    /// `cargo clean -p <package>`: the package's artifacts, stubbed or not, leave the target
    /// folder.
    fn clean(&self, package: &str) -> anyhow::Result<()> {
        let output = Command::new(&self.program)
            .args(["clean", "--quiet", "-p", package])
            .current_dir(&self.copy)
            .env("CARGO_TARGET_DIR", &self.target_dir)
            .output()
            .with_context(|| format!("cannot run {}", self.program.to_string_lossy()))?;
        if !output.status.success() {
            bail!(
                "cargo clean -p {package} failed: {}",
                String::from_utf8_lossy(&output.stderr)
            );
        }
        Ok(())
    }

    /// `cargo test -p <package> --quiet`, building only with `no_run`; output captured.
    fn test(&self, package: &str, no_run: bool) -> anyhow::Result<Run> {
        let started = Instant::now();
        let mut command = Command::new(&self.program);
        command
            .args(["test", "--quiet", "-p", package])
            .current_dir(&self.copy)
            .env("CARGO_TARGET_DIR", &self.target_dir);
        if no_run {
            command.arg("--no-run");
        }
        let output = command
            .output()
            .with_context(|| format!("cannot run {}", self.program.to_string_lossy()))?;
        let mut text = String::from_utf8_lossy(&output.stderr).into_owned();
        text.push_str(&String::from_utf8_lossy(&output.stdout));
        Ok(Run {
            success: output.status.success(),
            output: text,
            seconds: started.elapsed().as_secs_f64(),
        })
    }
}
