//! The student's edition of the book: the book of a stubbed copy, whose included listings show
//! the stubs and their hints. mdBook builds it from the copy's own sources, and every built page
//! is then searched for the lines that would give a solution away.

use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

use super::readme::plural;
use super::workspace::{Chapter, files_with_extension, read};
use crate::book::{build_with_mdbook, mdbook};

/// The book's folder in a workspace.
const BOOK: &str = "book";
/// What mdBook builds, inside the book's folder.
const BUILT: &str = "book";
/// The figures and the report that the book shows, made by `drt book`.
pub const GENERATED: &str = "book/src/generated";
/// What the student's book leaves out of the figures: the interactive figures' WebAssembly
/// module, compiled from the solutions. Its pages keep the static figures.
const COMPILED_SOLUTIONS: &str = "interactive";
/// How to install mdBook and the preprocessor the book uses, as CI does.
const INSTALL: &str = "cargo install --locked mdbook --version 0.5.3` and \
                       `cargo install --locked mdbook-katex --version 0.10.0";
/// The shortest solution line that is looked for: shorter ones (`}`, `x + y`) occur anywhere.
const SHORTEST: usize = 12;

/// One line of a solution, from the region that ends `function`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SolutionLine {
    /// The function whose region holds the line.
    pub function: String,
    /// The line, without its indentation.
    pub line: String,
}

/// A solution line found in a built page.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Leak {
    /// The page, relative to the built book.
    pub page: PathBuf,
    /// What was found there.
    pub line: SolutionLine,
}

/// Checks, before anything is written, that the student's book can be built: mdBook runs and
/// the workspace's figures are there to copy.
///
/// # Errors
/// When mdBook cannot be run or the figures are missing, saying how to get them.
pub fn check_prerequisites(root: &Path) -> anyhow::Result<()> {
    let program = mdbook();
    let runs = Command::new(&program)
        .arg("--version")
        .output()
        .is_ok_and(|output| output.status.success());
    if !runs {
        bail!(
            "--book needs mdBook, and {} does not run; install it with `{INSTALL}`",
            program.to_string_lossy()
        );
    }
    if !root.join(GENERATED).is_dir() {
        bail!("--book needs the book's figures in {GENERATED}; make them first with `drt book`");
    }
    Ok(())
}

/// Builds the book of the stubbed copy at `copy` (its figures copied by [`copy_figures`]), and
/// checks that no page shows a solution line of `chapters`. Returns the built book's folder and
/// how many lines were looked for.
///
/// # Errors
/// When a file cannot be read, mdBook fails or warns, or a page shows a solution line (each one
/// named).
pub fn write(copy: &Path, chapters: &[Chapter]) -> anyhow::Result<(PathBuf, usize)> {
    build_with_mdbook(copy)?;
    let book = copy.join(BOOK);
    let lines = solution_lines(chapters, &source_lines(copy)?);
    let built = book.join(BUILT);
    let mut leaks = Vec::new();
    for page in pages(&built)? {
        let text = unescape_html(&read(&built.join(&page))?);
        leaks.extend(find_leaks(&page, &text, &lines));
    }
    if !leaks.is_empty() {
        let named: Vec<String> = leaks
            .iter()
            .map(|leak| {
                format!(
                    "{} shows `{}` of {}",
                    leak.page.display(),
                    leak.line.line,
                    leak.line.function
                )
            })
            .collect();
        bail!(
            "the student's book shows {} solution {}:\n  {}",
            leaks.len(),
            plural(leaks.len(), "line"),
            named.join("\n  ")
        );
    }
    Ok((built, lines.len()))
}

/// The lines of the regions of `chapters` that would give a solution away: code, not comments,
/// at least [`SHORTEST`] characters long, and found nowhere in the stubbed copy (`kept`, its
/// sources' lines without indentation), so that a page can only show them by copying them.
#[must_use]
pub fn solution_lines(chapters: &[Chapter], kept: &HashSet<String>) -> Vec<SolutionLine> {
    let mut lines = Vec::new();
    for chapter in chapters {
        for file in &chapter.files {
            let text: Vec<&str> = file.text.lines().collect();
            for region in &file.regions {
                // The lines strictly between the markers: the hint's comments and the code.
                for line in &text[region.open_line..region.end_line - 1] {
                    let line = line.trim();
                    if line.starts_with("//") || line.chars().count() < SHORTEST {
                        continue;
                    }
                    if !kept.contains(line) {
                        lines.push(SolutionLine {
                            function: region.function.clone(),
                            line: line.to_owned(),
                        });
                    }
                }
            }
        }
    }
    lines
}

/// The solution lines that `text`, the unescaped text of `page`, shows.
#[must_use]
pub fn find_leaks(page: &Path, text: &str, lines: &[SolutionLine]) -> Vec<Leak> {
    lines
        .iter()
        .filter(|l| text.contains(&l.line))
        .map(|l| Leak {
            page: page.to_path_buf(),
            line: l.clone(),
        })
        .collect()
}

/// `html` with the entities that mdBook writes in code decoded, `&amp;` last.
#[must_use]
pub fn unescape_html(html: &str) -> String {
    html.replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&#39;", "'")
        .replace("&#x27;", "'")
        .replace("&amp;", "&")
}

/// Every line, without indentation, of the Rust sources of the copy at `copy`.
fn source_lines(copy: &Path) -> anyhow::Result<HashSet<String>> {
    let mut files = Vec::new();
    files_with_extension(copy, Path::new(""), "rs", &mut files)?;
    let mut lines = HashSet::new();
    for file in files {
        lines.extend(read(&copy.join(file))?.lines().map(|l| l.trim().to_owned()));
    }
    Ok(lines)
}

/// The HTML pages of the built book at `built`, relative to it.
fn pages(built: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let mut pages = Vec::new();
    files_with_extension(built, Path::new(""), "html", &mut pages)?;
    pages.sort();
    Ok(pages)
}

/// Copies the workspace's figures and report, when it has them, into the copy at `copy`, so that
/// its book can be built there: a stubbed chapter cannot draw its own. The interactive figures'
/// module, compiled from the solutions, stays behind.
///
/// # Errors
/// When a file cannot be copied.
pub fn copy_figures(root: &Path, copy: &Path) -> anyhow::Result<()> {
    let figures = root.join(GENERATED);
    if !figures.is_dir() {
        return Ok(());
    }
    copy_folder(&figures, &copy.join(GENERATED), &[COMPILED_SOLUTIONS])
}

/// Copies the folder `from` to `to`, which must not exist yet, but for the entries of `from`
/// named in `left_out`.
fn copy_folder(from: &Path, to: &Path, left_out: &[&str]) -> anyhow::Result<()> {
    fs::create_dir_all(to).with_context(|| format!("cannot create {}", to.display()))?;
    let entries = fs::read_dir(from).with_context(|| format!("cannot list {}", from.display()))?;
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot list {}", from.display()))?;
        if left_out.iter().any(|name| entry.file_name() == *name) {
            continue;
        }
        let (source, target) = (entry.path(), to.join(entry.file_name()));
        if entry.file_type()?.is_dir() {
            copy_folder(&source, &target, &[])?;
        } else {
            fs::copy(&source, &target).with_context(|| {
                format!("cannot copy {} to {}", source.display(), target.display())
            })?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assignment::markers::{Hints, parse_regions, stub};
    use crate::assignment::workspace::MarkedFile;

    const LIB: &str = "\
pub fn area(r: f32) -> f32 {
    // SOLUTION: π r², from the radius
    // (the constant is in std)
    let squared = r * r;
    std::f32::consts::PI * squared
    // END SOLUTION
}

pub fn also(r: f32) -> f32 {
    let squared = r * r;
    squared
}
";

    fn chapter() -> Chapter {
        let path = PathBuf::from("chapters/01-demo/src/lib.rs");
        Chapter {
            number: "01".into(),
            package: "ch01-demo".into(),
            folder: PathBuf::from("chapters/01-demo"),
            files: vec![MarkedFile {
                regions: parse_regions(&path, LIB).unwrap(),
                path,
                text: LIB.into(),
            }],
        }
    }

    fn kept(text: &str) -> HashSet<String> {
        text.lines().map(|l| l.trim().to_owned()).collect()
    }

    #[test]
    fn solution_lines_are_the_code_that_the_stubbed_copy_does_not_hold() {
        let chapter = chapter();
        let stubbed = stub(LIB, &chapter.files[0].regions, Hints::Short);
        let lines = solution_lines(&[chapter], &kept(&stubbed));
        // The hint's comments are in the stub; `let squared = r * r;` is in `also` too.
        assert_eq!(
            lines,
            vec![SolutionLine {
                function: "area".into(),
                line: "std::f32::consts::PI * squared".into(),
            }]
        );
    }

    #[test]
    fn a_page_that_shows_a_solution_line_is_named() {
        let chapter = chapter();
        let stubbed = stub(LIB, &chapter.files[0].regions, Hints::Short);
        let lines = solution_lines(&[chapter], &kept(&stubbed));
        let page = Path::new("ch01.html");
        let shown = "<code>    std::f32::consts::PI * squared\n</code>";
        assert_eq!(find_leaks(page, shown, &lines).len(), 1);
        let stub_only = format!("<code>{stubbed}</code>");
        assert!(find_leaks(page, &stub_only, &lines).is_empty());
    }

    #[test]
    fn entities_are_decoded_ampersand_last() {
        assert_eq!(
            unescape_html("a &lt; b &amp;&amp; c &gt; &quot;d&quot; &#39;e&#x27; &amp;lt;"),
            "a < b && c > \"d\" 'e' &lt;"
        );
    }
}
