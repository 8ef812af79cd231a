//! `drt assignment grade`: the autograder. For each submission it takes only the bodies of the
//! chosen chapter's functions, grafts them into a clean copy of the reference (the workspace it
//! runs in, solutions everywhere else), runs the reference's own tests of the chapter there and
//! scores each function: a point when every test that fails while it is a stub (its chapter's
//! `regions.toml`) passes. A body that does not compile scores 0 with the compiler's message,
//! and the others are graded with it stubbed out.
//!
//! Grading runs a student's code. The tests run under limits (wall time, CPU time, memory, file
//! size), in a temporary copy; a submission is only read.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::{Context, bail};
use serde::Serialize;

use drt_common::output::LinearImage;

use super::copy::{Stubs, copy_workspace, write_chapter};
use super::coverage::Coverage;
use super::each_test::{TestLimits, TestOutcome, list_all, run_each, run_until, test_binaries};
use super::markers::Region;
use super::markers::{switch_all, switch_value};
use super::renders;
use super::workspace::{Chapter, MarkedFile, read};

/// The limits a submission's tests run under.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    /// Wall-clock seconds for the build, and then for the whole test run.
    pub seconds: u64,
    /// Wall-clock seconds for one test (and as much processor time per core).
    pub test_seconds: u64,
    /// Whether a function's tests stop at its first failure: enough to score it 0, and what
    /// the check of the wrong solutions needs (a student is told every failure).
    pub until_first_failure: bool,
    /// Memory (address space) of each test process, in GiB.
    pub memory_gib: u64,
}

/// Where grading works and writes.
#[derive(Debug, Clone)]
pub struct Places {
    /// The reference workspace.
    pub root: PathBuf,
    /// The folder of the results.
    pub out: PathBuf,
    /// Cargo's target folder, shared by every submission.
    pub target_dir: PathBuf,
}

/// What a submission holds for one function.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) enum Written {
    /// The lines of its body that take the region's place.
    Body(Vec<String>),
    /// Nothing to graft, and why.
    Missing(String),
}

/// One function's grade, or a render's comparison (worth no points).
#[derive(Debug, Clone, Serialize)]
pub(super) struct Graded {
    /// The function and its file, or the render's scene.
    pub name: String,
    /// The points scored.
    pub score: f64,
    /// The points it could score: 1 for a function, 0 for a render.
    pub max_score: f64,
    /// Why: the failing tests and the first one's message, or the render's RMSE.
    pub output: String,
}

/// A submission's grade, in Gradescope's format.
#[derive(Debug, Clone, Serialize)]
pub(super) struct Results {
    /// The points scored.
    pub score: f64,
    /// What was ignored of the submission.
    pub output: String,
    /// Each function's grade, then each render's comparison.
    pub tests: Vec<Graded>,
}

/// Grades every submission in `submissions` for `chapter`, writing `out/NAME/results.json` and
/// `out/class.csv`, and prints a table.
///
/// # Errors
/// When a submission is not a folder, the reference cannot be copied, cargo cannot be run, or a
/// result cannot be written. A submission that does not build, loops or panics is graded, not
/// an error.
pub(super) fn run(
    places: &Places,
    chapter: &Chapter,
    submissions: &[PathBuf],
    limits: Limits,
) -> anyhow::Result<Vec<Results>> {
    let mut all = Vec::new();
    let coverage = Coverage::kept(&places.root, chapter)?.unwrap_or_default();
    std::fs::create_dir_all(&places.out)
        .with_context(|| format!("cannot create {}", places.out.display()))?;
    let references = render_references(places, chapter, limits)?;
    let mut columns: Vec<String> = regions(chapter).map(|(_, r)| r.function.clone()).collect();
    columns.extend(references.iter().map(|r| format!("rmse {}", r.stem)));
    let mut class = format!("submission,score,max_score,{}\n", columns.join(","));
    for submission in submissions {
        if !submission.is_dir() {
            bail!("{} is not a folder of a submission", submission.display());
        }
        let name = submission.file_name().map_or_else(
            || "submission".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        );
        let folder = places.out.join(&name);
        std::fs::create_dir_all(&folder)
            .with_context(|| format!("cannot create {}", folder.display()))?;
        let results = grade_one(
            places,
            chapter,
            &coverage,
            &references,
            submission,
            &folder,
            limits,
        )?;
        let json = serde_json::to_string_pretty(&results).context("cannot write the results")?;
        let path = folder.join("results.json");
        std::fs::write(&path, json).with_context(|| format!("cannot write {}", path.display()))?;
        all.push(results.clone());
        let graded: Vec<&Graded> = results.tests.iter().filter(|t| t.max_score > 0.0).collect();
        let rendered: Vec<String> = results
            .tests
            .iter()
            .filter(|t| t.max_score == 0.0)
            .map(|t| rmse_of(&t.output))
            .collect();
        let mut cells: Vec<String> = graded.iter().map(|t| t.score.to_string()).collect();
        cells.extend(rendered.iter().cloned());
        let _ = writeln!(
            class,
            "{name},{},{},{}",
            results.score,
            graded.len(),
            cells.join(",")
        );
        let renders = if rendered.is_empty() {
            String::new()
        } else {
            format!("  RMSE {}", rendered.join(" "))
        };
        println!(
            "{name}  {}/{}  {}{renders}",
            results.score,
            graded.len(),
            graded
                .iter()
                .map(|t| if t.score > 0.0 { "+" } else { "-" })
                .collect::<String>()
        );
    }
    let path = places.out.join("class.csv");
    std::fs::write(&path, class).with_context(|| format!("cannot write {}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(all)
}

/// The RMSE that a render's entry states, or `-` for a scene not rendered.
fn rmse_of(output: &str) -> String {
    output
        .strip_prefix("RMSE ")
        .and_then(|rest| rest.split(' ').next())
        .unwrap_or("-")
        .to_owned()
}

/// Every region of `chapter` with its file.
pub(super) fn regions(chapter: &Chapter) -> impl Iterator<Item = (&MarkedFile, &Region)> {
    chapter
        .files
        .iter()
        .flat_map(|file| file.regions.iter().map(move |r| (file, r)))
}

/// A shipped scene of the chapter as the reference renders it.
struct Reference {
    /// The scene file, relative to the workspace.
    scene: PathBuf,
    /// Its name without `.toml`, which names the pictures.
    stem: String,
    /// The reference's render.
    image: LinearImage,
}

/// Renders every shipped scene of `chapter` with the reference's build, into
/// `places.out/reference/` and for the submissions to be compared with.
fn render_references(
    places: &Places,
    chapter: &Chapter,
    limits: Limits,
) -> anyhow::Result<Vec<Reference>> {
    let scenes = renders::scenes(&places.root, &chapter.folder)?;
    if scenes.is_empty() {
        return Ok(Vec::new());
    }
    let copy = tempfile::tempdir().context("cannot create a temporary folder")?;
    copy_workspace(&places.root, copy.path())?;
    // Written afresh: the copy keeps the sources' times, older than the last submission's build
    // in the shared target folder, which cargo would then take as the reference's.
    write_chapter(copy.path(), chapter, Stubs::None)?;
    let build = cargo(&places.target_dir, copy.path(), chapter, true, limits)?;
    let program = renders::chapter_program(&build.output).filter(|_| build.success);
    let Some(program) = program else {
        bail!(
            "the reference's chapter does not build:\n{}",
            first_error(&build.output)
        );
    };
    let folder = places.out.join("reference");
    std::fs::create_dir_all(&folder)
        .with_context(|| format!("cannot create {}", folder.display()))?;
    let mut references = Vec::new();
    for scene in scenes {
        let stem = scene
            .file_stem()
            .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
        let exr = copy.path().join(format!("{stem}.exr"));
        if let Some(why) = renders::render(
            &program,
            copy.path(),
            &scene,
            &exr,
            &[],
            test_limits(limits),
        )? {
            bail!("the reference does not render {}: {why}", scene.display());
        }
        let image = LinearImage::read_exr(&exr)?;
        image.write(&folder.join(format!("{stem}.png")))?;
        references.push(Reference { scene, stem, image });
    }
    Ok(references)
}

fn test_limits(limits: Limits) -> TestLimits {
    TestLimits {
        seconds: limits.test_seconds,
        memory_gib: limits.memory_gib,
    }
}

/// Renders each scene of `references` with the submission's `program` in its `copy`, every
/// function of the chapter `package` the submission's, and writes its picture and error map
/// into `folder`: one entry of the results each, worth no points.
fn render_submission(
    program: Option<&Path>,
    package: &str,
    copy: &Path,
    references: &[Reference],
    folder: &Path,
    limits: Limits,
) -> anyhow::Result<Vec<Graded>> {
    let mut entries = Vec::new();
    for reference in references {
        let name = format!("render {}", reference.scene.display()).replace('\\', "/");
        let output = match program {
            None => "not rendered: the chapter does not build".to_owned(),
            Some(program) => {
                let exr = copy.join(format!("{}.exr", reference.stem));
                let all = switch_all(package);
                let env = [(SUBMISSION_SWITCH, all.as_str())];
                match renders::render(
                    program,
                    copy,
                    &reference.scene,
                    &exr,
                    &env,
                    test_limits(limits),
                )? {
                    Some(why) => format!("not rendered: {why}"),
                    None => {
                        let theirs = LinearImage::read_exr(&exr)?;
                        let pictures = folder.join("renders");
                        std::fs::create_dir_all(&pictures)
                            .with_context(|| format!("cannot create {}", pictures.display()))?;
                        let picture = format!("renders/{}.png", reference.stem);
                        let map = format!("renders/{}-error.png", reference.stem);
                        theirs.write(&folder.join(&picture))?;
                        let rmse = renders::compare(&reference.image, &theirs, &folder.join(&map))?;
                        format!(
                            "RMSE {rmse:.6} against the reference's render; {picture}, error map {map}"
                        )
                    }
                }
            }
        };
        entries.push(Graded {
            name,
            score: 0.0,
            max_score: 0.0,
            output,
        });
    }
    Ok(entries)
}

/// Grades one submission, its renders written into `folder`.
fn grade_one(
    places: &Places,
    chapter: &Chapter,
    coverage: &Coverage,
    references: &[Reference],
    submission: &Path,
    folder: &Path,
    limits: Limits,
) -> anyhow::Result<Results> {
    let mut notes = Vec::new();
    let mut written = Vec::new();
    for (file, region) in regions(chapter) {
        let theirs = read(&submission.join(&file.path)).unwrap_or_default();
        let (body, note) = extract(&file.text, region, &theirs);
        if let Some(note) = note {
            notes.push(format!(
                "{} in {}: {note}",
                region.function,
                file.path.display()
            ));
        }
        written.push(body);
    }
    let copy = tempfile::tempdir().context("cannot create a temporary folder")?;
    copy_workspace(&places.root, copy.path())?;
    // A body that does not compile is stubbed out, so that the others are still graded.
    let mut broken: Vec<Option<String>> = vec![None; written.len()];
    let outcome = loop {
        let spans = graft_beside(copy.path(), chapter, &written, &broken)?;
        let build = cargo(&places.target_dir, copy.path(), chapter, true, limits)?;
        if !build.finished {
            break Outcome::TimedOut;
        }
        if build.success {
            let deadline = Instant::now() + Duration::from_secs(limits.seconds);
            let package = copy.path().join(&chapter.folder);
            let tests = list_all(&test_binaries(&build.output), &package)?;
            // Each function's tests, with its body the submission's and the others the
            // reference's.
            let mut each = Vec::new();
            for (index, (file, region)) in regions(chapter).enumerate() {
                let path = file.path.display().to_string().replace('\\', "/");
                let own = coverage
                    .tests_of(&region.function, &path)
                    .unwrap_or_default();
                let chosen: Vec<(&Path, &str)> = tests
                    .iter()
                    .filter(|(_, name)| own.is_empty() || own.contains(name))
                    .map(|(binary, name)| (binary.as_path(), name.as_str()))
                    .collect();
                let switch = switch_value(&chapter.package, index + 1);
                let env = [(SUBMISSION_SWITCH, switch.as_str())];
                each.push(run_each(
                    &chosen,
                    &package,
                    &env,
                    test_limits(limits),
                    deadline,
                    limits.until_first_failure,
                )?);
            }
            break Outcome::Ran(each, renders::chapter_program(&build.output));
        }
        match blamed(&build.output, &spans) {
            Some(index) if broken[index].is_none() => {
                broken[index] = Some(first_error(&build.output));
            }
            _ => break Outcome::DoesNotBuild(first_error(&build.output)),
        }
    };
    let mut tests = Vec::new();
    for (index, (file, region)) in regions(chapter).enumerate() {
        let path = file.path.display().to_string().replace('\\', "/");
        let (score, output) = match (&written[index], &broken[index], &outcome) {
            (Written::Missing(why), _, _) => (0.0, why.clone()),
            (_, Some(error), _) => (0.0, format!("does not compile:\n{error}")),
            (_, _, Outcome::TimedOut) => (
                0.0,
                format!(
                    "the tests did not finish within {} s (or ran out of their limits)",
                    limits.seconds
                ),
            ),
            (_, _, Outcome::DoesNotBuild(error)) => {
                (0.0, format!("the chapter does not build:\n{error}"))
            }
            (_, _, Outcome::Ran(each, _)) => {
                let failing: Vec<&TestOutcome> = each[index].iter().filter(|t| !t.passed).collect();
                match failing.first() {
                    None => (1.0, "its tests pass".to_owned()),
                    Some(first) => {
                        let names: Vec<&str> = failing.iter().map(|t| t.name.as_str()).collect();
                        (
                            0.0,
                            format!("failing: {}\n{}", names.join(", "), first.message),
                        )
                    }
                }
            }
        };
        tests.push(Graded {
            name: format!("{} ({path})", region.function),
            score,
            max_score: 1.0,
            output,
        });
    }
    let program = match &outcome {
        Outcome::Ran(_, program) => program.as_deref(),
        _ => None,
    };
    tests.extend(render_submission(
        program,
        &chapter.package,
        copy.path(),
        references,
        folder,
        limits,
    )?);
    let output = if notes.is_empty() {
        String::new()
    } else {
        format!(
            "ignored (only the functions' bodies are graded):\n{}",
            notes.join("\n")
        )
    };
    Ok(Results {
        score: tests.iter().map(|t| t.score).sum(),
        output,
        tests,
    })
}

/// How a submission's build and run ended.
enum Outcome {
    /// The tests ran, one by one: how each function's tests ended (each with that function
    /// the submission's), and the chapter's program they built.
    Ran(Vec<Vec<TestOutcome>>, Option<PathBuf>),
    /// The build or the tests ran out of time.
    TimedOut,
    /// The chapter does not build, for a reason no one body is blamed for.
    DoesNotBuild(String),
}

/// The body a submission holds for `region` of the reference file `reference`, and a note when
/// it edited the function before the region (which is ignored).
pub(super) fn extract(reference: &str, region: &Region, theirs: &str) -> (Written, Option<String>) {
    let ours: Vec<&str> = reference.lines().collect();
    let signature = |line: &str| {
        line.contains(&format!("fn {}(", region.function))
            || line.contains(&format!("fn {}<", region.function))
    };
    let marker = region.open_line - 1;
    let Some(fn_line) = ours[..marker].iter().rposition(|l| signature(l)) else {
        return (
            Written::Missing(format!("no `fn {}` in the reference", region.function)),
            None,
        );
    };
    let nth = ours[..fn_line].iter().filter(|l| signature(l)).count();
    let prefix = &ours[fn_line + 1..marker];
    let closing = ours.get(region.end_line).copied().unwrap_or("}");
    let lines: Vec<&str> = theirs.lines().collect();
    let Some(their_fn) = lines
        .iter()
        .enumerate()
        .filter(|(_, l)| signature(l))
        .nth(nth)
        .map(|(i, _)| i)
    else {
        let why = format!("no `fn {}` in the submission's file", region.function);
        return (Written::Missing(why), None);
    };
    let start = their_fn + 1 + prefix.len();
    let same_prefix = lines.get(their_fn + 1..start).is_some_and(|theirs| {
        theirs
            .iter()
            .map(|l| l.trim_end())
            .eq(prefix.iter().map(|l| l.trim_end()))
    });
    let note = (!same_prefix).then(|| "edits before the body's graded part".to_owned());
    let Some(end) = lines
        .iter()
        .skip(start)
        .position(|l| l.trim_end() == closing.trim_end())
        .map(|i| start + i)
    else {
        let why = format!("cannot find the end of `fn {}`", region.function);
        return (Written::Missing(why), note);
    };
    let body = lines[start..end].iter().map(|l| (*l).to_owned()).collect();
    (Written::Body(body), note)
}

/// Writes the chapter's marked files into `copy` with each region's lines replaced by the
/// submission's body (or a stub, for a body missing or `broken`); returns each region's file and
/// line range in the copy.
pub(super) fn graft(
    copy: &Path,
    chapter: &Chapter,
    written: &[Written],
    broken: &[Option<String>],
) -> anyhow::Result<Vec<(PathBuf, usize, usize)>> {
    let mut spans = Vec::new();
    let mut index = 0;
    for file in &chapter.files {
        let mut out = String::new();
        let mut line_number = 0;
        for (n, line) in file.text.lines().enumerate() {
            let number = n + 1;
            match file
                .regions
                .iter()
                .find(|r| (r.open_line..=r.end_line).contains(&number))
            {
                Some(region) if region.open_line == number => {
                    let stub = vec![format!("{}todo!(\"not graded\")", region.indent)];
                    let body = match (&written[index], &broken[index]) {
                        (Written::Body(body), None) => body,
                        _ => &stub,
                    };
                    spans.push((file.path.clone(), line_number + 1, line_number + body.len()));
                    for l in body {
                        out.push_str(l);
                        out.push('\n');
                    }
                    line_number += body.len();
                    index += 1;
                }
                Some(_) => {}
                None => {
                    out.push_str(line);
                    out.push('\n');
                    line_number += 1;
                }
            }
        }
        let path = copy.join(&file.path);
        std::fs::write(&path, out).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(spans)
}

/// The environment variable that makes region `package:number` (or `package:all`) run the
/// submission's body in a copy that [`graft_beside`] wrote; every other region runs the
/// reference's.
pub const SUBMISSION_SWITCH: &str = "DRT_GRADE_SUBMISSION";

/// Writes the chapter's marked files into `copy` with the submission's body of each region
/// beside the reference's, ahead of it and behind a switch ([`SUBMISSION_SWITCH`]): one build
/// grades each function alone, on the reference's others, so that a mistake costs its own
/// function's point and no other's. A body missing or `broken` is a stub. Returns each region's
/// file and the line range of the submission's body in the copy.
fn graft_beside(
    copy: &Path,
    chapter: &Chapter,
    written: &[Written],
    broken: &[Option<String>],
) -> anyhow::Result<Vec<(PathBuf, usize, usize)>> {
    let mut spans = Vec::new();
    let mut index = 0;
    for file in &chapter.files {
        let mut out = String::new();
        let mut line_number = 0;
        let push = |out: &mut String, line: &str, count: &mut usize| {
            out.push_str(line);
            out.push('\n');
            *count += 1;
        };
        for (n, line) in file.text.lines().enumerate() {
            let number = n + 1;
            if let Some(region) = file.regions.iter().find(|r| r.open_line == number) {
                let stub = vec![format!("{}todo!(\"not graded\")", region.indent)];
                let body = match (&written[index], &broken[index]) {
                    (Written::Body(body), None) => body,
                    _ => &stub,
                };
                index += 1;
                let id = switch_value(&chapter.package, index);
                let all = switch_all(&chapter.package);
                let indent = &region.indent;
                push(
                    &mut out,
                    &format!(
                        "{indent}if {{ static THEIRS: ::std::sync::OnceLock<bool> = \
                         ::std::sync::OnceLock::new(); *THEIRS.get_or_init(|| \
                         ::std::env::var_os(\"{SUBMISSION_SWITCH}\")\
                         .is_some_and(|v| v == \"{id}\" || v == \"{all}\")) }} {{"
                    ),
                    &mut line_number,
                );
                push(
                    &mut out,
                    &format!("{indent}    return {{"),
                    &mut line_number,
                );
                let first = line_number + 1;
                for l in body {
                    push(&mut out, l, &mut line_number);
                }
                spans.push((file.path.clone(), first, line_number));
                push(&mut out, &format!("{indent}    }};"), &mut line_number);
                push(&mut out, &format!("{indent}}}"), &mut line_number);
            }
            push(&mut out, line, &mut line_number);
        }
        let path = copy.join(&file.path);
        std::fs::write(&path, out).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(spans)
}

/// The region a build's first error lies in, by its ` --> file:line:column`.
fn blamed(output: &str, spans: &[(PathBuf, usize, usize)]) -> Option<usize> {
    let location = output
        .lines()
        .skip_while(|l| !l.starts_with("error"))
        .find_map(|l| l.trim_start().strip_prefix("--> "))?;
    let mut parts = location.rsplitn(3, ':');
    let (_column, line, file) = (parts.next()?, parts.next()?, parts.next()?);
    let line: usize = line.parse().ok()?;
    spans.iter().position(|(path, first, last)| {
        Path::new(file).ends_with(path) && (*first..=*last).contains(&line)
    })
}

/// The compiler's first error, a few lines of it.
pub(super) fn first_error(output: &str) -> String {
    let lines: Vec<&str> = output
        .lines()
        .skip_while(|l| !l.starts_with("error"))
        .take(8)
        .collect();
    lines.join("\n")
}

/// How one cargo run ended.
pub(super) struct CargoRun {
    /// Whether it ended within its time.
    pub finished: bool,
    /// Whether it ended with success.
    pub success: bool,
    /// Its standard output and error.
    pub output: String,
}

/// Builds (`build_only`) or runs the chapter's tests in `copy`, the run under `limits`.
pub(super) fn cargo(
    target_dir: &Path,
    copy: &Path,
    chapter: &Chapter,
    build_only: bool,
    limits: Limits,
) -> anyhow::Result<CargoRun> {
    let cargo = std::env::var_os("CARGO")
        .map_or_else(|| "cargo".to_owned(), |c| c.to_string_lossy().into_owned());
    // The build names its test binaries in JSON, its diagnostics still as text.
    let mode = if build_only {
        "--no-run --message-format json-render-diagnostics"
    } else {
        "--no-fail-fast"
    };
    // Only the tests' own run is limited in memory and processor time: the compiler needs more.
    let ulimits = if build_only {
        String::new()
    } else {
        format!(
            "ulimit -v {}; ulimit -t {}; ulimit -f {}; ",
            limits.memory_gib * 1024 * 1024,
            limits.seconds,
            1024 * 1024
        )
    };
    let script = format!(
        "{ulimits}exec \"$0\" test --quiet {mode} -p {}",
        chapter.package
    );
    let mut command = Command::new("sh");
    command
        .args(["-c", &script, &cargo])
        .current_dir(copy)
        .env("CARGO_TARGET_DIR", target_dir)
        // A failure's message, not the frames of the panic.
        .env("RUST_BACKTRACE", "0");
    let deadline = Instant::now() + Duration::from_secs(limits.seconds);
    // At the deadline cargo itself is killed; a test binary it started ends at its
    // processor-time limit.
    let (status, output) = run_until(command, deadline).context("cannot run cargo")?;
    Ok(CargoRun {
        finished: status.is_some(),
        success: status.is_some_and(|s| s.success()),
        output,
    })
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::assignment::markers::parse_regions;

    const REFERENCE: &str = "\
fn answer() -> u32 {
    let six = 6;
    // SOLUTION: multiply
    six * 7
    // END SOLUTION
}

fn answer_too() -> u32 {
    // SOLUTION: again
    42
    // END SOLUTION
}
";

    #[test]
    fn the_body_after_the_unchanged_prefix_is_taken_up_to_the_closing_brace() {
        let regions = parse_regions(Path::new("lib.rs"), REFERENCE).unwrap();
        let theirs = "fn answer() -> u32 {\n    let six = 6;\n    let x = six;\n    x * 7\n}\n";
        assert_eq!(
            extract(REFERENCE, &regions[0], theirs),
            (
                Written::Body(vec!["    let x = six;".into(), "    x * 7".into()]),
                None
            )
        );
        let edited = "fn answer() -> u32 {\n    let six = 5;\n    six * 7\n}\n";
        let (body, note) = extract(REFERENCE, &regions[0], edited);
        assert_eq!(body, Written::Body(vec!["    six * 7".into()]));
        assert_eq!(note.as_deref(), Some("edits before the body's graded part"));
        let (body, _) = extract(REFERENCE, &regions[1], "fn other() {}\n");
        assert!(matches!(body, Written::Missing(why) if why.contains("no `fn answer_too`")));
    }

    #[test]
    fn a_build_error_is_blamed_on_the_region_it_lies_in() {
        let output = "error[E0308]: mismatched types\n  --> chapters/01-demo/src/lib.rs:12:5\n";
        let spans = vec![
            (PathBuf::from("chapters/01-demo/src/lib.rs"), 3, 4),
            (PathBuf::from("chapters/01-demo/src/lib.rs"), 10, 13),
        ];
        assert_eq!(blamed(output, &spans), Some(1));
        assert_eq!(blamed("error: linker failed\n", &spans), None);
    }
}
