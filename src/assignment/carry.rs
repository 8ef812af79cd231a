//! `--from PREVIOUS`: a week's copy whose earlier chapters hold the student's own functions,
//! taken from the copy of an earlier week, instead of the reference's.
//!
//! As the grader does, only the bodies of the chapters' functions are taken; the copy's tests
//! then run on them (under the grader's limits), and a chapter whose tests fail is not carried
//! over: the copy is refused, with the failures, so that no week starts on broken ground.

use std::path::Path;

use anyhow::bail;

use super::coverage::failed_tests;
use super::grade::{Limits, Written, cargo, extract, first_error, graft, regions};
use super::handout::HANDOUT_MARKER;
use super::workspace::{Chapter, read};

/// Puts the bodies that the hand-out `previous` holds for the functions of `earlier` (the
/// chapters before the week's, those of them it holds) into the copy at `out`, then runs their
/// tests there with cargo's target folder `target_dir`. Returns the chapters carried over.
///
/// # Errors
/// When `previous` is not a hand-out, lacks a function's body, or a carried chapter does not
/// build or fails a test in the copy (each failure named).
pub fn carry_over(
    previous: &Path,
    out: &Path,
    earlier: &[Chapter],
    target_dir: &Path,
) -> anyhow::Result<Vec<Chapter>> {
    if !previous.join(HANDOUT_MARKER).is_file() {
        bail!(
            "--from {}: not a hand-out (it has no {HANDOUT_MARKER}); give the copy of an earlier \
             week",
            previous.display()
        );
    }
    let held: Vec<&Chapter> = earlier
        .iter()
        .filter(|c| previous.join(&c.folder).is_dir())
        .collect();
    for chapter in &held {
        let mut written = Vec::new();
        for (file, region) in regions(chapter) {
            let theirs = read(&previous.join(&file.path))?;
            match extract(&file.text, region, &theirs).0 {
                Written::Missing(why) => bail!(
                    "--from {}: chapter {}'s `{}` cannot be carried over: {why}",
                    previous.display(),
                    chapter.number,
                    region.function
                ),
                body => written.push(body),
            }
        }
        graft(out, chapter, &written, &vec![None; written.len()])?;
    }
    let limits = Limits {
        seconds: 600,
        test_seconds: 120,
        until_first_failure: false,
        memory_gib: 8,
    };
    for chapter in &held {
        let run = cargo(target_dir, out, chapter, false, limits)?;
        if run.success {
            continue;
        }
        let why = if !run.finished {
            format!("its tests did not finish within {} s", limits.seconds)
        } else if run
            .output
            .lines()
            .any(|l| l.starts_with("error: could not compile"))
        {
            format!("it does not build:\n{}", first_error(&run.output))
        } else {
            format!("its tests fail: {}", failed_tests(&run.output).join(", "))
        };
        bail!(
            "--from {}: chapter {} ({}) cannot be carried over: {why}\nfix it there, or hand out \
             without --from to start from the reference's chapters",
            previous.display(),
            chapter.number,
            chapter.package
        );
    }
    Ok(held.into_iter().cloned().collect())
}
