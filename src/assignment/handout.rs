//! What a hand-out knows of itself (`ASSIGNMENT.toml`, written with the copy), and
//! `drt assignment status`, which a student runs in it: which functions are still to write, and
//! how the stubbed chapters' tests fare, with the first failure's message.

use std::path::Path;
use std::process::Command;

use anyhow::{Context, bail};
use serde::{Deserialize, Serialize};

use super::copy::HELD_BACK;
use super::coverage::{Coverage, failed_tests};
use super::markers::{Hints, stub_lines};
use super::workspace::{Chapter, read};

/// The file at a hand-out's root that says it is one: `drt book` builds a hand-out's book from
/// the figures it came with, and `drt assignment status` reads its regions.
pub const HANDOUT_MARKER: &str = "ASSIGNMENT.toml";

/// How many lines of a failure's message the status shows.
const MESSAGE_LINES: usize = 6;

/// A hand-out as `ASSIGNMENT.toml` describes it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Handout {
    /// The stubbed chapters' numbers.
    pub stubbed: Vec<String>,
    /// Every stubbed region, in the order the README lists them.
    pub regions: Vec<HandoutRegion>,
}

/// One stubbed region of a hand-out.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct HandoutRegion {
    /// The chapter's package (`ch02-sampling`).
    pub package: String,
    /// The function whose body is to be written.
    pub function: String,
    /// The file, relative to the hand-out's root, and the stub's line in it.
    pub file: String,
    /// The line where the stub starts.
    pub line: usize,
    /// The stub's `todo!` line, without indentation: the function is still to write while the
    /// file holds it.
    pub stub: String,
    /// The tests that fail while the function is a stub (its chapter's `regions.toml`); none
    /// when the workspace keeps none.
    #[serde(default)]
    pub tests: Vec<String>,
}

impl Handout {
    /// The hand-out of `chapters` of the workspace at `root`, every region stubbed with
    /// `hints`, with the tests the workspace keeps for each.
    ///
    /// # Errors
    /// When a chapter's kept tests cannot be read.
    pub fn of(root: &Path, chapters: &[Chapter], hints: Hints) -> anyhow::Result<Self> {
        let mut regions = Vec::new();
        for chapter in chapters {
            let coverage = Coverage::kept(root, chapter)?.unwrap_or_default();
            for file in &chapter.files {
                let stubbed = super::markers::stub(&file.text, &file.regions, hints);
                let lines: Vec<&str> = stubbed.lines().collect();
                for (region, line) in file.regions.iter().zip(stub_lines(&file.regions, hints)) {
                    // The `todo!` follows the hint's comment lines.
                    let todo = line + hints.lines(region).len();
                    let path = file.path.display().to_string().replace('\\', "/");
                    // The held-back tests' names stay with the instructor too.
                    let held_back = format!("{HELD_BACK}::");
                    let tests: Vec<String> = (coverage.tests_of(&region.function, &path))
                        .unwrap_or_default()
                        .iter()
                        .filter(|t| !t.starts_with(&held_back))
                        .cloned()
                        .collect();
                    regions.push(HandoutRegion {
                        package: chapter.package.clone(),
                        function: region.function.clone(),
                        tests,
                        file: path,
                        line,
                        stub: lines
                            .get(todo - 1)
                            .map_or_else(String::new, |l| l.trim().to_owned()),
                    });
                }
            }
        }
        Ok(Self {
            stubbed: chapters.iter().map(|c| c.number.clone()).collect(),
            regions,
        })
    }

    /// The marker's text.
    ///
    /// # Errors
    /// Never in practice: every field is a string or a number.
    pub fn to_toml(&self) -> anyhow::Result<String> {
        let body = toml::to_string(self).context("cannot write the hand-out's marker")?;
        Ok(format!(
            "# A hand-out written by `drt assignment`: these chapters' solution regions are \
             stubs.\n{body}"
        ))
    }

    /// The hand-out at `root`.
    ///
    /// # Errors
    /// When `root` is not a hand-out or its marker cannot be read.
    pub fn read(root: &Path) -> anyhow::Result<Self> {
        let path = root.join(HANDOUT_MARKER);
        if !path.is_file() {
            bail!(
                "{} is not a hand-out (it has no {HANDOUT_MARKER}): run `drt assignment status` \
                 in the copy that `drt assignment --chapter N --out DIR` wrote",
                root.display()
            );
        }
        toml::from_str(&read(&path)?).with_context(|| format!("cannot read {}", path.display()))
    }
}

/// How one package's tests fared.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TestRun {
    /// Tests that passed and that failed.
    pub passed: usize,
    /// Tests that failed.
    pub failed: usize,
    /// The first failing test and the first lines of its message, or the compiler's first
    /// error when the package does not build.
    pub first_failure: Option<(String, Vec<String>)>,
    /// Every failing test's name.
    pub failed_names: Vec<String>,
    /// Whether the package built.
    pub built: bool,
}

/// Reads the output of `cargo test` (its standard output and error, together).
#[must_use]
pub fn parse_test_output(output: &str) -> TestRun {
    let mut run = TestRun {
        passed: 0,
        failed: 0,
        first_failure: None,
        failed_names: failed_tests(output),
        built: !output
            .lines()
            .any(|l| l.starts_with("error: could not compile")),
    };
    for line in output.lines() {
        if let Some(result) = line.strip_prefix("test result: ") {
            run.passed += count_before(result, " passed");
            run.failed += count_before(result, " failed");
        }
    }
    if !run.built {
        let mut lines = output.lines().skip_while(|l| !l.starts_with("error"));
        let first: Vec<String> = lines
            .by_ref()
            .take(MESSAGE_LINES)
            .map(str::to_owned)
            .collect();
        run.first_failure = Some(("the package does not compile".to_owned(), first));
        return run;
    }
    let mut lines = output.lines();
    while let Some(line) = lines.next() {
        let Some(name) = line
            .strip_prefix("---- ")
            .and_then(|rest| rest.strip_suffix(" stdout ----"))
        else {
            continue;
        };
        let message: Vec<String> = lines
            .by_ref()
            .skip_while(|l| !l.contains("panicked at"))
            .skip(1)
            .take_while(|l| {
                !l.is_empty() && !l.starts_with("note:") && !l.starts_with("stack backtrace")
            })
            .take(MESSAGE_LINES)
            .map(str::to_owned)
            .collect();
        run.first_failure = Some((name.to_owned(), message));
        break;
    }
    run
}

/// The number just before `label` in `text` (`3 passed` → 3), or 0.
fn count_before(text: &str, label: &str) -> usize {
    text.split(';')
        .find_map(|part| part.trim().strip_suffix(label.trim()))
        .and_then(|n| n.trim().rsplit(' ').next()?.parse().ok())
        .unwrap_or(0)
}

/// Prints the status of the hand-out around the current folder.
///
/// # Errors
/// When the current folder is not in a hand-out, or cargo cannot be run.
pub fn status(root: &Path) -> anyhow::Result<()> {
    let handout = Handout::read(root)?;
    let mut packages: Vec<&str> = handout.regions.iter().map(|r| r.package.as_str()).collect();
    packages.dedup();
    for package in packages {
        let regions: Vec<&HandoutRegion> = handout
            .regions
            .iter()
            .filter(|r| r.package == package)
            .collect();
        let to_write: Vec<bool> = regions
            .iter()
            .map(|r| read(&root.join(&r.file)).is_ok_and(|text| text.contains(&r.stub)))
            .collect();
        let written = to_write.iter().filter(|t| !**t).count();
        let run = run_tests(root, package)?;
        let states: Vec<String> = regions
            .iter()
            .zip(&to_write)
            .map(|(region, to_do)| state(region, *to_do, &run))
            .collect();
        println!(
            "{package}: {written} of {} functions written; tests: {}",
            regions.len(),
            if run.built {
                format!("{} passed, {} failed", run.passed, run.failed)
            } else {
                "the package does not compile".to_owned()
            }
        );
        for (region, state) in regions.iter().zip(&states) {
            println!(
                "  {state:<9} {}  ({}:{})",
                region.function, region.file, region.line
            );
        }
        match &run.first_failure {
            Some((name, message)) => {
                println!("  first failure: {name}");
                for line in message {
                    println!("    {line}");
                }
            }
            None if written == regions.len() => println!("  done: every test passes"),
            None => {}
        }
    }
    Ok(())
}

/// What is known of `region`: still to write (`to_do`), or written and, when the hand-out knows
/// its tests, whether they pass in `run`.
fn state(region: &HandoutRegion, to_do: bool, run: &TestRun) -> String {
    if to_do {
        return "to write".to_owned();
    }
    if region.tests.is_empty() || !run.built {
        return "written".to_owned();
    }
    let failing = (region.tests.iter())
        .filter(|t| run.failed_names.contains(t))
        .count();
    if failing == 0 {
        "done".to_owned()
    } else {
        format!("failing {failing} of {} tests", region.tests.len())
    }
}

/// Runs the tests of `package` in the hand-out at `root`.
fn run_tests(root: &Path, package: &str) -> anyhow::Result<TestRun> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .current_dir(root)
        .args(["test", "--no-fail-fast", "-p", package])
        .env("RUST_BACKTRACE", "0")
        .output()
        .context("cannot run cargo")?;
    let text = format!(
        "{}\n{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    Ok(parse_test_output(&text))
}

#[cfg(test)]
mod tests {
    use super::*;

    const FAILING: &str = "\
running 2 tests
test densities::cosine ... FAILED
test densities::naive ... ok

failures:

---- densities::cosine stdout ----

thread 'densities::cosine' (12) panicked at chapters/02-sampling/tests/densities.rs:70:9:
∫ cosine pdf dω: expected 1 ± 1e-5, got NaN
note: run with `RUST_BACKTRACE=1` environment variable to display a backtrace

failures:
    densities::cosine

test result: FAILED. 1 passed; 1 failed; 0 ignored; 0 measured; 0 filtered out; finished in 0.01s
";

    #[test]
    fn a_failing_run_gives_its_counts_and_its_first_failure_with_the_message() {
        let run = parse_test_output(FAILING);
        assert_eq!((run.passed, run.failed, run.built), (1, 1, true));
        assert_eq!(
            run.first_failure,
            Some((
                "densities::cosine".to_owned(),
                vec!["∫ cosine pdf dω: expected 1 ± 1e-5, got NaN".to_owned()]
            ))
        );
    }

    #[test]
    fn a_package_that_does_not_compile_gives_the_compiler_s_first_error() {
        let output = "   Compiling ch02-sampling v0.1.0\nerror[E0308]: mismatched types\n  --> \
                      chapters/02-sampling/src/shapes/disc/polar.rs:18:5\n\nerror: could not \
                      compile `ch02-sampling` (lib) due to 1 previous error\n";
        let run = parse_test_output(output);
        assert!(!run.built);
        let (what, lines) = run.first_failure.expect("the error");
        assert_eq!(what, "the package does not compile");
        assert_eq!(lines[0], "error[E0308]: mismatched types");
    }

    #[test]
    fn counts_are_summed_over_every_test_binary() {
        let output = "test result: ok. 3 passed; 0 failed; 0 ignored\n\
                      test result: FAILED. 2 passed; 4 failed; 0 ignored\n";
        let run = parse_test_output(output);
        assert_eq!((run.passed, run.failed), (5, 4));
    }
}
