//! `README.md` of a generated copy, the student's, and the one-line summary the
//! command prints.

use std::fmt::Write as _;

use super::markers::{Hints, stub_lines};
use super::workspace::Chapter;

/// Up to how many files the summary names one by one.
const NAMED_FILES: usize = 3;

/// The student's README of a copy in which every region of `chapters` is stubbed with `hints`:
/// what to write, how to build, run and test it, what done looks like and how to hand it in.
#[must_use]
pub fn assignment_readme(chapters: &[Chapter], hints: Hints) -> String {
    let mut page = format!("# Assignment: {}\n\n", chapter_list(chapters));
    page.push_str(
        "This is a copy of the distribution ray tracing workspace in which some of the lecture's \
         key functions have lost their bodies. Each one now holds a `// TODO:` hint and a \
         `todo!()` that panics when called; replace both with your code. ",
    );
    page.push_str(if chapters.len() == 1 {
        "Everything else works as before: the chapters before this week's hold their \
         solutions, and the chapters after it are not in this copy yet. "
    } else {
        "Everything else works as before. "
    });
    page.push_str(
        "The workspace's own README is `WORKSPACE.md`; the book's chapter on each topic \
         explains the idea.\n",
    );
    for chapter in chapters {
        let _ = write!(
            page,
            "\n## Chapter {} ({}): the functions to write\n\nEach at the line of its hint, \
             with the hint's lines: the idea, the lecture's formula, and what the tests check.\n\n",
            chapter.number, chapter.package
        );
        for file in &chapter.files {
            for (region, line) in file.regions.iter().zip(stub_lines(&file.regions, hints)) {
                let _ = writeln!(
                    page,
                    "- `{}` in `{}:{line}`",
                    region.function,
                    file.path.display()
                );
                for hint in &region.hint {
                    let _ = writeln!(page, "  - {hint}");
                }
            }
        }
        let _ = write!(
            page,
            "\nBuild and test the chapter:\n\n    cargo test -p {package}\n\nIts tests fail \
             while a `todo!()` is left. Which functions are still to write, and the first failing \
             test's message:\n\n    cargo run --release -- assignment status\n\nSee what your \
             code draws:\n\n    \
             cargo run --release -p {package} -- figures --out out\n\n\
             **Done** is every test of `cargo test -p {package}` passing, with no warning from \
             `cargo clippy -p {package} --all-targets`.\n",
            package = chapter.package
        );
    }
    page.push_str(
        "\n## Handing in\n\nHand in this folder as your course says (an archive of it, or a \
         push to the course's repository). Change only the bodies of the functions above: keep \
         their names and signatures, and leave the tests and their snapshots as they are, since \
         your work is tested with the course's own. On GitHub Classroom, every push runs \
         `.github/workflows/classroom.yml`: one point per function, when the tests that fail \
         while it is a stub pass.\n\n\
         ## Every chapter's figures\n\n    cargo run --release -- gallery\n\nwrites them all \
         into `out/`, one folder per chapter.\n\n\
         ## The book\n\n    cargo run --release -- book\n\nbuilds this copy's edition of the \
         book into `book/book/`, its listings showing your code, with the figures this copy came \
         with (`--serve` opens it in a browser).\n",
    );
    page
}

/// The one-line summary of a generated copy: how many regions were stubbed in which files
/// (named when there are at most [`NAMED_FILES`], counted otherwise).
#[must_use]
pub fn summary(chapters: &[Chapter], out: &str) -> String {
    let regions: usize = chapters.iter().map(Chapter::region_count).sum();
    let files: Vec<String> = chapters
        .iter()
        .flat_map(|c| c.files.iter().map(|f| f.path.display().to_string()))
        .collect();
    let files = if files.len() <= NAMED_FILES {
        files.join(", ")
    } else {
        format!("{} files (listed in README.md)", files.len())
    };
    format!(
        "stubbed {regions} {} of {} in {files}; wrote {out}",
        plural(regions, "region"),
        chapter_list(chapters),
    )
}

/// `chapter 02 (ch02-sampling)` or `chapters 01 (ch01-random), 02 (ch02-sampling)`.
fn chapter_list(chapters: &[Chapter]) -> String {
    let names: Vec<String> = chapters
        .iter()
        .map(|c| format!("{} ({})", c.number, c.package))
        .collect();
    format!("{} {}", plural(chapters.len(), "chapter"), names.join(", "))
}

/// `word`, with an `s` unless `n` is 1.
pub(super) fn plural(n: usize, word: &str) -> String {
    if n == 1 {
        word.to_owned()
    } else {
        format!("{word}s")
    }
}

#[cfg(test)]
mod tests {
    use std::path::{Path, PathBuf};

    use super::*;
    use crate::assignment::markers::parse_regions;
    use crate::assignment::workspace::MarkedFile;

    fn demo() -> Chapter {
        let text = "fn one() -> u8 {\n    // SOLUTION: return one,\n    // not two\n    1\n    \
                    // END SOLUTION\n}\n\nfn two() -> u8 {\n    // SOLUTION: return two\n    \
                    2\n    // END SOLUTION\n}\n";
        let path = PathBuf::from("chapters/01-demo/src/lib.rs");
        let regions = parse_regions(Path::new("lib.rs"), text).unwrap();
        Chapter {
            number: "01".into(),
            package: "ch01-demo".into(),
            folder: PathBuf::from("chapters/01-demo"),
            files: vec![MarkedFile {
                path,
                text: text.into(),
                regions,
            }],
        }
    }

    #[test]
    fn readme_lists_each_region_at_its_stub_line_and_the_commands() {
        let page = assignment_readme(&[demo()], Hints::Short);
        assert!(
            page.starts_with("# Assignment: chapter 01 (ch01-demo)\n"),
            "{page}"
        );
        // Each hint line stands on its own line.
        assert!(
            page.contains(
                "- `one` in `chapters/01-demo/src/lib.rs:2`\n  - return one,\n  - not two\n"
            ),
            "{page}"
        );
        assert!(
            page.contains("- `two` in `chapters/01-demo/src/lib.rs:8`\n  - return two\n"),
            "{page}"
        );
        assert!(page.contains("## Handing in\n"), "{page}");
        assert!(page.contains("    cargo test -p ch01-demo\n"));
        assert!(page.contains("    cargo run --release -p ch01-demo -- figures --out out\n"));
        assert!(page.contains("    cargo run --release -- gallery\n"));
        assert!(page.contains("    cargo run --release -- book\n"));
        assert!(page.contains("    cargo run --release -- assignment status\n"));
    }

    #[test]
    fn summary_counts_files_when_there_are_many() {
        let mut chapter = demo();
        chapter.files = vec![chapter.files[0].clone(); NAMED_FILES + 1];
        assert_eq!(
            summary(&[chapter], "copy"),
            "stubbed 8 regions of chapter 01 (ch01-demo) in 4 files (listed in README.md); \
             wrote copy"
        );
    }

    #[test]
    fn summary_counts_regions_and_names_files() {
        assert_eq!(
            summary(&[demo()], "copy"),
            "stubbed 2 regions of chapter 01 (ch01-demo) in chapters/01-demo/src/lib.rs; wrote copy"
        );
    }
}
