//! `drt assignment grade --chapter N --wrong`: the grader graded. Each chapter keeps, in
//! `wrong.toml`, a plausible wrong solution of every one of its functions (a mistake made in
//! good faith: Schlick for the exact Fresnel term, a lens radius used as a diameter, a missing
//! 1/pdf). The check grades one submission made of all of them: every function must compile
//! and score 0, each on its own tests with the reference's other functions, so that each
//! mistake costs its function's point and no other's. The file stays out of hand-outs.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};
use serde::Deserialize;

use super::copy::WRONG;
use super::grade::{Limits, Places, regions};
use super::workspace::{Chapter, read};

/// One plausible wrong solution.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wrong {
    /// The function whose region it replaces.
    pub function: String,
    /// The region's file, relative to the workspace.
    pub file: String,
    /// What a student got wrong.
    pub mistake: String,
    /// The lines that take the region's place.
    pub body: String,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct WrongFile {
    wrong: Vec<Wrong>,
}

/// The wrong solutions of `chapter` in the workspace at `root`, one per region in the regions'
/// order.
///
/// # Errors
/// When the file is missing or malformed, or its entries are not the chapter's regions in order.
pub fn read_wrong(root: &Path, chapter: &Chapter) -> anyhow::Result<Vec<Wrong>> {
    let path = root.join(&chapter.folder).join(WRONG);
    let text = read(&path)?;
    let file: WrongFile =
        toml::from_str(&text).with_context(|| format!("{} is malformed", path.display()))?;
    let expected: Vec<(String, String)> = regions(chapter)
        .map(|(f, r)| {
            (
                r.function.clone(),
                f.path.display().to_string().replace('\\', "/"),
            )
        })
        .collect();
    let given: Vec<(String, String)> = file
        .wrong
        .iter()
        .map(|w| (w.function.clone(), w.file.clone()))
        .collect();
    if given != expected {
        let list = |pairs: &[(String, String)]| {
            pairs
                .iter()
                .map(|(f, p)| format!("{f} ({p})"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        bail!(
            "{} must hold one wrong solution per region, in order: {}; it holds {}",
            path.display(),
            list(&expected),
            list(&given)
        );
    }
    Ok(file.wrong)
}

/// Writes into `folder` a submission of `chapter`: its marked files with every region replaced
/// by its wrong solution.
///
/// # Errors
/// When a file cannot be written.
pub fn write_submission(folder: &Path, chapter: &Chapter, wrong: &[Wrong]) -> anyhow::Result<()> {
    let mut index = 0;
    for file in &chapter.files {
        let mut text = String::new();
        for (n, line) in file.text.lines().enumerate() {
            let number = n + 1;
            match file
                .regions
                .iter()
                .find(|r| (r.open_line..=r.end_line).contains(&number))
            {
                Some(region) if region.open_line == number => {
                    text.push_str(wrong[index].body.trim_start_matches('\n'));
                    if !text.ends_with('\n') {
                        text.push('\n');
                    }
                    index += 1;
                }
                Some(_) => {}
                None => {
                    text.push_str(line);
                    text.push('\n');
                }
            }
        }
        let path: PathBuf = folder.join(&file.path);
        if let Some(parent) = path.parent() {
            fs::create_dir_all(parent)
                .with_context(|| format!("cannot create {}", parent.display()))?;
        }
        fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}

/// Grades the submission of every wrong solution of `chapter` (see the module's documentation)
/// into `places.out`, and requires each function to compile and score 0.
///
/// # Errors
/// When the wrong solutions cannot be read or graded, or a function does not compile or scores
/// a point with its wrong solution (each one named).
pub fn check(places: &Places, chapter: &Chapter, limits: Limits) -> anyhow::Result<()> {
    let wrong = read_wrong(&places.root, chapter)?;
    let folder = tempfile::tempdir().context("cannot create a temporary folder")?;
    let submission = folder.path().join("wrong");
    write_submission(&submission, chapter, &wrong)?;
    let limits = Limits {
        until_first_failure: true,
        ..limits
    };
    let results = super::grade::run(places, chapter, &[submission], limits)?;
    let graded = results
        .first()
        .map(|r| r.tests.as_slice())
        .unwrap_or_default();
    let mut violated = Vec::new();
    for (solution, grade) in wrong
        .iter()
        .zip(graded.iter().filter(|t| t.max_score > 0.0))
    {
        let compiles = !grade.output.starts_with("does not compile")
            && !grade.output.starts_with("the chapter does not build");
        let state = if !compiles {
            "VIOLATED: does not compile"
        } else if grade.score > 0.0 {
            "VIOLATED: its tests pass"
        } else {
            "caught"
        };
        let first = grade.output.lines().next().unwrap_or_default();
        println!(
            "{}  {}: {}  {state}  ({first})",
            chapter.package, solution.function, solution.mistake
        );
        if state != "caught" {
            violated.push(format!(
                "{} ({}): {state}",
                solution.function, solution.mistake
            ));
        }
    }
    if !violated.is_empty() {
        bail!(
            "{} of {} wrong solutions of chapter {} are not graded as wrong:\n  {}",
            violated.len(),
            wrong.len(),
            chapter.number,
            violated.join("\n  ")
        );
    }
    println!(
        "{}: each of the {} wrong solutions costs its own function's point",
        chapter.package,
        wrong.len()
    );
    Ok(())
}
