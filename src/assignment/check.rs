//! `drt assignment --check`: the proof that the tests test.
//!
//! In one copy of the workspace, rewritten in place between steps, for the chosen chapters:
//! (a) with every region stubbed, as the student's copy has them, every target compiles;
//! (b) with every region of a chapter stubbed, its tests fail; (c) with every solution in place,
//! its tests pass; (d) with each region alone stubbed, its tests fail, so every region is covered
//! by at least one test. Steps (b) to (d) share one build of every chosen chapter, in which each
//! region's stub is switched on at run time by its chapter and number, or by its chapter alone
//! (the switch behaves as the stub: see [`super::markers::switchable`]); with the switch naming
//! another chapter a chapter runs every solution, so each chapter's tests run on the solutions of
//! the chapters it builds on. Step (a) needs no code generation, so `cargo check` does it.
//! Cargo builds into one target folder that every step and every run reuses, so a build
//! recompiles the chapters' crates and nothing else, and building them together keeps both cores
//! busy.
//! The copy's crates build under the workspace's names, and the sources it rewrites are newer, so
//! a build of the copy left in that folder would look up to date to the workspace itself (stubbed, and with
//! the copy's paths compiled in). When the check ends, every library crate of the copy, `common`
//! and each chapter's, is cleaned from it; the workspace's next build compiles them again from
//! its own sources.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use anyhow::{Context, bail};

use super::copy::{Stubs, copy_workspace, write_chapter};
use super::coverage::{COVERAGE_FILE, Coverage, RegionTests, failed_tests};
use super::markers::{Hints, STUB_SWITCH, switch_all, switch_value};
use super::readme::plural;
use super::workspace::{Chapter, library_packages};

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
    /// Whether to write each chapter's kept coverage from what is measured, instead of
    /// comparing the two.
    pub update: bool,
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
    let checked = check_chapters(&cargo, places, &copy, chapters, &mut log);
    // The copy keeps the solutions (for `--out`), and the target folder none of its crates.
    let restored = chapters
        .iter()
        .try_for_each(|chapter| write_chapter(&copy, chapter, Stubs::None));
    cargo.clean(&library_packages(&places.root)?)?;
    checked?;
    restored?;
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

/// Every step: the stubbed copy's compilation, the switchable build, then each chapter's runs.
/// It leaves the chapters switchable.
fn check_chapters(
    cargo: &Cargo,
    places: &Places,
    copy: &Path,
    chapters: &[Chapter],
    log: &mut Log,
) -> anyhow::Result<()> {
    let packages: Vec<&str> = chapters.iter().map(|c| c.package.as_str()).collect();
    let scope = format!("{} {}", chapters.len(), plural(chapters.len(), "chapter"));

    // The student's copy itself: with every region stubbed, every target must compile.
    for chapter in chapters {
        write_chapter(copy, chapter, Stubs::All(Hints::Short))?;
    }
    let compiled = cargo.run(&packages, Mode::Check)?;
    let why = "the stubbed code does not compile";
    let verdict = (!compiled.success).then_some((why, &compiled));
    let step = format!("stubbed copy ({scope})");
    log.record(&step, "compiles", compiled.seconds, verdict);

    // One build serves every run: each region's stub is switched on at run time by its chapter
    // and number, or by its chapter.
    for chapter in chapters {
        write_chapter(copy, chapter, Stubs::Switchable)?;
    }
    let built = cargo.run(&packages, Mode::Build)?;
    let why = "the solutions do not compile, so no test ran";
    let verdict = (!built.success).then_some((why, &built));
    let step = format!("switchable copy ({scope})");
    log.record(&step, "builds", built.seconds, verdict);
    if built.success {
        for chapter in chapters {
            check_chapter(cargo, places, chapter, log)?;
        }
    }
    Ok(())
}

/// The runs of one chapter's tests on the switchable build, and its regions' tests against the
/// kept ones.
fn check_chapter(
    cargo: &Cargo,
    places: &Places,
    chapter: &Chapter,
    log: &mut Log,
) -> anyhow::Result<()> {
    let package = chapter.package.as_str();
    let count = chapter.region_count();

    // The chapter as the student's copy has it, on the solutions of the chapters it builds on.
    let step = format!("{package}  all {count} regions");
    let tests = cargo.run(&[package], Mode::Run(Some(&switch_all(package))))?;
    let why = "the tests pass with every region stubbed";
    let verdict = tests.success.then_some((why, &tests));
    log.record(&step, "tests fail", tests.seconds, verdict);

    let step = format!("{package}  solution");
    let tests = cargo.run(&[package], Mode::Run(None))?;
    if !tests.success {
        let why = "the tests fail with every solution in place, so no region alone was tried";
        log.record(&step, "tests pass", tests.seconds, Some((why, &tests)));
        return Ok(());
    }
    log.record(&step, "tests pass", tests.seconds, None);

    let mut measured = Coverage::default();
    let mut number = 0;
    for file in &chapter.files {
        for region in &file.regions {
            number += 1;
            let step = format!(
                "{package}  region {number}/{count} {}:{} {}",
                file.path.display(),
                region.open_line,
                region.function
            );
            let switch = switch_value(package, number);
            let tests = cargo.run(&[package], Mode::Run(Some(&switch)))?;
            let why = "the tests pass with this region stubbed: no test covers it";
            let verdict = tests.success.then_some((why, &tests));
            log.record(&step, "tests fail", tests.seconds, verdict);
            measured.regions.push(RegionTests {
                function: region.function.clone(),
                file: file.path.display().to_string().replace('\\', "/"),
                tests: failed_tests(&tests.output),
            });
        }
    }
    keep_coverage(places, chapter, &measured, log)
}

/// Writes the measured coverage of `chapter` (with `--update`), or compares it with the kept one.
fn keep_coverage(
    places: &Places,
    chapter: &Chapter,
    measured: &Coverage,
    log: &mut Log,
) -> anyhow::Result<()> {
    let path = places.root.join(&chapter.folder).join(COVERAGE_FILE);
    let kept = chapter.folder.join(COVERAGE_FILE);
    let step = format!("{}  {}", chapter.package, kept.display());
    if places.update {
        std::fs::write(&path, measured.to_toml(chapter)?)
            .with_context(|| format!("cannot write {}", path.display()))?;
        log.note(&step, "written");
        return Ok(());
    }
    match Coverage::kept(&places.root, chapter)? {
        None => log.note(&step, "none kept"),
        Some(kept) if kept == *measured => log.note(&step, "matches the tests"),
        Some(_) => log.violated(
            &step,
            "the regions' tests have changed: run the check again with --update and keep the \
             file",
        ),
    }
    Ok(())
}

/// What the check has seen so far.
#[derive(Debug, Default)]
struct Log {
    steps: usize,
    violations: Vec<String>,
}

impl Log {
    /// Prints a line that is not a requirement.
    fn note(&self, step: &str, what: &str) {
        println!("{step}  {what}");
    }

    /// Records a violated requirement that no cargo run shows.
    fn violated(&mut self, step: &str, why: &str) {
        self.steps += 1;
        println!("{step}  VIOLATED: {why}");
        self.violations.push(format!("{step}: {why}"));
    }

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
    /// `cargo clean -p <package>…`: the packages' artifacts, stubbed or not, leave the target
    /// folder.
    fn clean(&self, packages: &[String]) -> anyhow::Result<()> {
        let mut command = Command::new(&self.program);
        command.args(["clean", "--quiet"]);
        for package in packages {
            command.args(["-p", package]);
        }
        let output = command
            .current_dir(&self.copy)
            .env("CARGO_TARGET_DIR", &self.target_dir)
            .output()
            .with_context(|| format!("cannot run {}", self.program.to_string_lossy()))?;
        if !output.status.success() {
            bail!(
                "cargo clean -p {} failed: {}",
                packages.join(" -p "),
                String::from_utf8_lossy(&output.stderr)
            );
        }
        Ok(())
    }

    /// `cargo check` or `cargo test` of the packages, as `mode` says; output captured.
    fn run(&self, packages: &[&str], mode: Mode<'_>) -> anyhow::Result<Run> {
        let started = Instant::now();
        let mut command = Command::new(&self.program);
        match mode {
            Mode::Check => command.args(["check", "--all-targets"]),
            Mode::Build => command.args(["test", "--no-run"]),
            // Every test binary runs, so that a region's failing tests are all seen.
            Mode::Run(_) => command.args(["test", "--no-fail-fast"]),
        };
        command.arg("--quiet");
        for package in packages {
            command.args(["-p", package]);
        }
        command
            .current_dir(&self.copy)
            .env("CARGO_TARGET_DIR", &self.target_dir)
            .env_remove(STUB_SWITCH);
        if let Mode::Run(Some(switch)) = mode {
            command.env(STUB_SWITCH, switch);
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

/// What one cargo run of the check does.
#[derive(Debug, Clone, Copy)]
enum Mode<'a> {
    /// Compile every target without generating code (`cargo check --all-targets`).
    Check,
    /// Build the tests, run none.
    Build,
    /// Run the built tests, with the regions that this value of the switch names stubbed, or
    /// none.
    Run(Option<&'a str>),
}
