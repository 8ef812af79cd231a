//! A week's hand-out: the workspace cut after the week's chapter. The chapters after it are not
//! in the copy at all, so that no line of their solutions can be: their folders, the lines that
//! name them in the files that list the chapters (one line each), the root's tests and the
//! book's sections about them (an appendix's `## Chapter NN` section) and the pages that still
//! name them, and their figures and report sections are left out. So are the
//! interactive figures, compiled from every chapter's solutions: a hand-out's book is the
//! student's edition, which has none.
//!
//! Then every file of the copy is searched for the solution lines of the week's chapter and of
//! every later one ([`check_no_leaks`]).

use std::collections::HashSet;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

use super::student_book::{GENERATED, SolutionLine, solution_lines};
use super::workspace::{Chapter, files_with_extension, read};

/// The files that list the chapters one line each (the workspace's members and dependencies,
/// `drt`'s chapters, the interactive figures, the book's contents and its gallery of chapters):
/// a week's copy keeps the lines of its own chapters.
const CHAPTER_LISTS: &[&str] = &[
    "Cargo.toml",
    "src/chapters.rs",
    "book/src/SUMMARY.md",
    "book/src/introduction.md",
];

/// The folder whose files are named after a chapter (`ch42-lenses.md`) when they belong to it
/// alone.
const PER_CHAPTER_FILES: &str = "book/src";

/// The interactive figures' crate, a member of the workspace.
const INTERACTIVE_FIGURES: &str = "book/figures";

/// The root's tests: one module per file, declared in `tests/main.rs`. A file that names a
/// chapter the copy does not hold is left out with its declaration.
const ROOT_TESTS: &str = "tests";

/// The book's pages besides the lists.
const PAGES: &str = "book/src";

/// Code that must name no chapter the copy leaves out once the lists are cut: what names one
/// there would not build.
const CODE: &str = "src";

/// Whether `text` names the chapter numbered `number` (`42`): its crate (`ch42-lenses`,
/// `ch42_lenses`), a module or file named after it (`ch42`, `ch42.rs`) or its folder
/// (`chapters/42-lenses`).
fn names_chapter(text: &str, number: &str) -> bool {
    text.contains(&format!("chapters/{number}-")) || !token_ends(text, number).is_empty()
}

/// Whether `text`, Rust code, names the chapter numbered `number` as code does, so that it
/// would not build without it: its crate (`ch42_lenses::`) or its module (`ch42::`, `mod
/// ch42;`). Prose and strings may name it otherwise.
fn names_chapter_in_code(text: &str, number: &str) -> bool {
    token_ends(text, number)
        .iter()
        .any(|rest| rest.starts_with('_') || rest.starts_with("::") || rest.starts_with(';'))
}

/// What follows each `chNN` in `text` that stands alone: not inside a longer word or number.
fn token_ends<'t>(text: &'t str, number: &str) -> Vec<&'t str> {
    let token = format!("ch{number}");
    text.match_indices(&token)
        .filter_map(|(at, _)| {
            let before = text[..at].chars().next_back();
            let rest = &text[at + token.len()..];
            let after = rest.chars().next();
            let alone = !before.is_some_and(|c| c.is_alphanumeric() || c == '_')
                && !after.is_some_and(char::is_alphanumeric);
            alone.then_some(rest)
        })
        .collect()
}

/// Whether every bracket that `line` opens it also closes, as a whole entry of a list does.
fn balanced(line: &str) -> bool {
    ["()", "[]", "{}"].iter().all(|pair| {
        let mut chars = pair.chars();
        let (open, close) = (chars.next(), chars.next());
        line.chars().filter(|c| Some(*c) == open).count()
            == line.chars().filter(|c| Some(*c) == close).count()
    })
}

fn names_any(text: &str, later: &[Chapter]) -> bool {
    later.iter().any(|c| names_chapter(text, &c.number))
}

/// Cuts the copy at `out` after its chapters: every chapter of `later` is taken out, as the
/// module's documentation says, and `Cargo.lock` is brought in line with what is left.
///
/// # Errors
/// When a file cannot be read, written or removed, cargo cannot update the lock file, or the
/// copy's code still names a chapter it left out.
pub fn cut(out: &Path, later: &[Chapter]) -> anyhow::Result<()> {
    if later.is_empty() {
        return Ok(());
    }
    for chapter in later.iter().filter(|c| out.join(&c.folder).exists()) {
        remove(&out.join(&chapter.folder))?;
    }
    leave_out_interactive_figures(out)?;
    for list in CHAPTER_LISTS {
        let path = out.join(list);
        if path.is_file() {
            let text = read(&path)?;
            let mut kept = String::new();
            for (index, line) in text.split_inclusive('\n').enumerate() {
                if !names_any(line, later) {
                    kept.push_str(line);
                } else if !list.ends_with(".md") && !balanced(line) {
                    bail!(
                        "{list}:{}: a line that names a later chapter must be one whole entry \
                         of a list, which a week's copy can leave out: `{}`",
                        index + 1,
                        line.trim()
                    );
                }
            }
            write(&path, &kept)?;
        }
    }
    for entry in entries(&out.join(PER_CHAPTER_FILES))? {
        if entry.is_file() && names_any(&file_name(&entry), later) {
            remove(&entry)?;
        }
    }
    cut_root_tests(out, later)?;
    cut_pages(out, later)?;
    cut_figures(out, later)?;
    let mut files = Vec::new();
    if out.join(CODE).is_dir() {
        files_with_extension(out, Path::new(CODE), "rs", &mut files)?;
    }
    for file in files {
        let text = read(&out.join(&file))?;
        if later
            .iter()
            .any(|c| names_chapter_in_code(&text, &c.number))
        {
            bail!(
                "{} uses a chapter that the week's copy leaves out, outside the files that list \
                 the chapters; use chapters there only",
                file.display()
            );
        }
    }
    update_lock(out)
}

/// Leaves out the interactive figures' crate and its place among the workspace's members.
fn leave_out_interactive_figures(out: &Path) -> anyhow::Result<()> {
    if !out.join(INTERACTIVE_FIGURES).exists() {
        return Ok(());
    }
    remove(&out.join(INTERACTIVE_FIGURES))?;
    let manifest = out.join("Cargo.toml");
    let text = read(&manifest)?;
    let member = format!("\"{INTERACTIVE_FIGURES}\"");
    let kept: String = text
        .split_inclusive('\n')
        .map(|line| {
            if line.trim_start().starts_with("members") {
                line.replace(&format!(", {member}"), "")
                    .replace(&format!("{member}, "), "")
            } else {
                line.to_owned()
            }
        })
        .collect();
    if kept.contains(&member) {
        bail!(
            "{} lists {member} where a week's copy cannot take it out",
            manifest.display()
        );
    }
    write(&manifest, &kept)
}

/// Leaves out the root's test files that name a later chapter, and their declarations.
fn cut_root_tests(out: &Path, later: &[Chapter]) -> anyhow::Result<()> {
    let tests = out.join(ROOT_TESTS);
    let mut left_out = Vec::new();
    for file in entries(&tests)? {
        let module = file_name(&file);
        if file.is_file() && module != "main.rs" && names_any(&read(&file)?, later) {
            remove(&file)?;
            left_out.push(format!("mod {};", module.trim_end_matches(".rs")));
        }
    }
    let main = tests.join("main.rs");
    if !left_out.is_empty() && main.is_file() {
        let text = read(&main)?;
        let kept: String = text
            .split_inclusive('\n')
            .filter(|line| !left_out.iter().any(|m| line.trim() == m.as_str()))
            .collect();
        write(&main, &kept)?;
    }
    Ok(())
}

/// `page` without its sections about a later chapter: those whose `## ` heading starts with
/// `Chapter NN` (an appendix's section per chapter), each up to the next heading of its level.
fn without_later_sections(page: &str, later: &[Chapter]) -> String {
    let mut kept = String::new();
    let mut skipping = false;
    for line in page.split_inclusive('\n') {
        if let Some(heading) = line.strip_prefix("## ") {
            skipping = later
                .iter()
                .any(|c| heading.starts_with(&format!("Chapter {}", c.number)));
        }
        if !skipping {
            kept.push_str(line);
        }
    }
    kept
}

/// Leaves out the book's sections about a later chapter, then the pages that still name one,
/// and the lines of the lists that link to them.
fn cut_pages(out: &Path, later: &[Chapter]) -> anyhow::Result<()> {
    let pages = out.join(PAGES);
    let mut left_out = Vec::new();
    for page in entries(&pages)? {
        let name = file_name(&page);
        let listed = CHAPTER_LISTS
            .iter()
            .any(|list| Path::new(PAGES).join(&name) == Path::new(list));
        if !page.is_file() || !name.ends_with(".md") || listed {
            continue;
        }
        let text = read(&page)?;
        let kept = without_later_sections(&text, later);
        if names_any(&kept, later) {
            remove(&page)?;
            left_out.push(name.trim_end_matches(".md").to_owned());
        } else if kept != text {
            write(&page, &kept)?;
        }
    }
    for list in CHAPTER_LISTS.iter().filter(|l| l.starts_with(PAGES)) {
        let path = out.join(list);
        if !path.is_file() || left_out.is_empty() {
            continue;
        }
        let text = read(&path)?;
        let kept: String = text
            .split_inclusive('\n')
            .filter(|line| {
                !left_out.iter().any(|page| {
                    line.contains(&format!("({page}.md)"))
                        || line.contains(&format!("\"{page}.html\""))
                })
            })
            .collect();
        write(&path, &kept)?;
    }
    Ok(())
}

/// Leaves out the figures and report files of later chapters, and their sections of the
/// report's table of all chapters.
fn cut_figures(out: &Path, later: &[Chapter]) -> anyhow::Result<()> {
    let generated = out.join(GENERATED);
    for folder in entries(&generated)? {
        for entry in entries(&folder)? {
            if names_any(&file_name(&entry), later) {
                remove(&entry)?;
            } else if file_name(&entry) == "report.md" {
                let text = read(&entry)?;
                let mut sections = text.split_inclusive("\n## ");
                let mut kept: String = sections.next().unwrap_or_default().to_owned();
                for section in sections {
                    let heading = section.lines().next().unwrap_or_default();
                    if !names_any(heading, later) {
                        kept.push_str(section);
                    }
                }
                // A section left out leaves its heading's marker at the end of the one before.
                let kept = kept
                    .strip_suffix("\n## ")
                    .map_or(kept.clone(), |k| format!("{}\n", k.trim_end()));
                write(&entry, &kept)?;
            }
        }
    }
    Ok(())
}

/// Lets cargo drop the packages of the chapters left out from `Cargo.lock`, without the network.
fn update_lock(out: &Path) -> anyhow::Result<()> {
    if !out.join("Cargo.lock").is_file() {
        return Ok(());
    }
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let output = Command::new(&cargo)
        .args([
            "metadata",
            "--offline",
            "--format-version",
            "1",
            "--manifest-path",
        ])
        .arg(out.join("Cargo.toml"))
        .output()
        .with_context(|| format!("cannot run {}", cargo.to_string_lossy()))?;
    if !output.status.success() {
        bail!(
            "cargo could not update the copy's Cargo.lock:\n{}",
            String::from_utf8_lossy(&output.stderr).trim_end()
        );
    }
    Ok(())
}

/// What the copy holds of the chapters, for its summary: `chapters 05 to 08 left out`.
#[must_use]
pub fn held(chapters: &[Chapter], later: &[Chapter]) -> String {
    match (later.first(), later.last()) {
        (Some(first), Some(last)) if first.number == last.number => {
            format!("chapter {} left out", first.number)
        }
        (Some(first), Some(last)) => {
            format!("chapters {} to {} left out", first.number, last.number)
        }
        _ if chapters.len() > 1 => "every chapter kept".to_owned(),
        _ => "no chapter after it".to_owned(),
    }
}

/// A solution line found in a file of the copy.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Leak {
    /// The file, relative to the copy.
    pub file: PathBuf,
    /// The line it holds.
    pub line: SolutionLine,
}

/// Searches every text file of the copy at `out` for the solution lines of `hidden` (the
/// chapters whose solutions the copy must not hold), taken from the workspace at `root`. A
/// line counts when it is code of at least a few characters and appears nowhere in what the
/// copy rightly holds: the workspace's Rust sources outside the regions of `hidden` and outside
/// the chapters of `later`, which the copy leaves out. Returns how many lines were looked for.
///
/// # Errors
/// When a file cannot be read, or a file of the copy holds a solution line (each one named).
pub fn check_no_leaks(
    root: &Path,
    out: &Path,
    hidden: &[Chapter],
    later: &[Chapter],
) -> anyhow::Result<usize> {
    let lines = solution_lines(hidden, &rightly_held(root, hidden, later)?);
    let leaks = find_leaks(out, &lines)?;
    if !leaks.is_empty() {
        let named: Vec<String> = leaks
            .iter()
            .take(20)
            .map(|leak| {
                format!(
                    "{} holds `{}` of {}",
                    leak.file.display(),
                    leak.line.line,
                    leak.line.function
                )
            })
            .collect();
        bail!(
            "the copy holds {} solution {}:\n  {}",
            leaks.len(),
            super::readme::plural(leaks.len(), "line"),
            named.join("\n  ")
        );
    }
    Ok(lines.len())
}

/// The lines, without indentation, of the workspace's Rust sources that a copy rightly holds.
fn rightly_held(
    root: &Path,
    hidden: &[Chapter],
    later: &[Chapter],
) -> anyhow::Result<HashSet<String>> {
    let mut sources = Vec::new();
    for folder in ["common", "src", "tests", "chapters", "book/figures"] {
        if root.join(folder).is_dir() {
            files_with_extension(root, Path::new(folder), "rs", &mut sources)?;
        }
    }
    let mut held = HashSet::new();
    for path in sources {
        if later.iter().any(|c| path.starts_with(&c.folder)) {
            continue;
        }
        let text = read(&root.join(&path))?;
        let marked = hidden
            .iter()
            .flat_map(|c| &c.files)
            .find(|f| f.path == path);
        for (index, line) in text.lines().enumerate() {
            let number = index + 1;
            let in_region = marked.is_some_and(|f| {
                f.regions
                    .iter()
                    .any(|r| number > r.open_line && number < r.end_line)
            });
            if !in_region {
                held.insert(line.trim().to_owned());
            }
        }
    }
    Ok(held)
}

/// The solution lines that the text files below `out` hold.
fn find_leaks(out: &Path, lines: &[SolutionLine]) -> anyhow::Result<Vec<Leak>> {
    let mut files = Vec::new();
    every_file(out, Path::new(""), &mut files)?;
    files.sort();
    let mut leaks = Vec::new();
    for file in files {
        let Ok(text) = fs::read_to_string(out.join(&file)) else {
            continue; // not text: an image
        };
        for line in lines.iter().filter(|l| text.contains(&l.line)) {
            leaks.push(Leak {
                file: file.clone(),
                line: line.clone(),
            });
        }
    }
    Ok(leaks)
}

fn every_file(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) -> anyhow::Result<()> {
    for entry in entries(&root.join(dir))? {
        let path = dir.join(file_name(&entry));
        if entry.is_dir() {
            every_file(root, &path, out)?;
        } else {
            out.push(path);
        }
    }
    Ok(())
}

/// The entries of `dir`, sorted; none when it does not exist.
fn entries(dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut found = Vec::new();
    for entry in fs::read_dir(dir).with_context(|| format!("cannot list {}", dir.display()))? {
        found.push(
            entry
                .with_context(|| format!("cannot list {}", dir.display()))?
                .path(),
        );
    }
    found.sort();
    Ok(found)
}

fn file_name(path: &Path) -> String {
    path.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default()
}

fn write(path: &Path, text: &str) -> anyhow::Result<()> {
    fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

fn remove(path: &Path) -> anyhow::Result<()> {
    if path.is_dir() {
        fs::remove_dir_all(path)
    } else {
        fs::remove_file(path)
    }
    .with_context(|| format!("cannot remove {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_chapter_is_named_by_its_crate_its_module_or_its_folder_alone() {
        for named in [
            "ch42-lenses.workspace = true",
            "    &ch42_lenses::Lenses,",
            "mod ch42;",
            "        ch42::figure(),",
            "- [42 — Lenses](ch42-lenses.md)",
            "ch42",
            "path = \"chapters/42-lenses\"",
        ] {
            assert!(names_chapter(named, "42"), "{named}");
        }
        for not_named in [
            "ch422",
            "xch42-a",
            "my_ch42",
            "chapter 42",
            "ch41-depth",
            "ch42x",
        ] {
            assert!(!names_chapter(not_named, "42"), "{not_named}");
        }
    }

    #[test]
    fn a_list_line_that_is_not_a_whole_entry_is_refused_where_it_stands() {
        let (_root, chapters) = two_chapters();
        let copy = tempfile::tempdir().unwrap();
        fs::create_dir_all(copy.path().join("src")).unwrap();
        let list = "const ALL: &[&str] = &[\n    \"ch01-a\",\n    \"ch02-b\",\n];\n";
        fs::write(copy.path().join("src/chapters.rs"), list).unwrap();
        cut(copy.path(), &chapters[1..]).unwrap();
        let kept = fs::read_to_string(copy.path().join("src/chapters.rs")).unwrap();
        assert_eq!(kept, "const ALL: &[&str] = &[\n    \"ch01-a\",\n];\n");

        let test = "fn t() {\n    for bad in [\"ch02\", \"x\"] {\n        f(bad);\n    }\n}\n";
        fs::write(copy.path().join("src/chapters.rs"), test).unwrap();
        let error = cut(copy.path(), &chapters[1..]).unwrap_err().to_string();
        assert!(
            error.starts_with("src/chapters.rs:2: a line that names a later chapter"),
            "{error}"
        );
    }

    #[test]
    fn a_pages_section_about_a_later_chapter_goes_and_the_page_stays() {
        let (_root, chapters) = two_chapters();
        let page = "# Format\n\nIntro.\n\n## Chapter 01: a\n\nKeys of `chapters/01-a`.\n\n\
                    ## Chapter 02: b\n\nKeys of `chapters/02-b`.\n\n### Its table\n\nMore.\n\n\
                    ## Errors\n\nNone.\n";
        let kept = without_later_sections(page, &chapters[1..]);
        assert_eq!(
            kept,
            "# Format\n\nIntro.\n\n## Chapter 01: a\n\nKeys of `chapters/01-a`.\n\n\
             ## Errors\n\nNone.\n"
        );
        // A page that names the later chapter outside such a section goes whole.
        let copy = tempfile::tempdir().unwrap();
        fs::create_dir_all(copy.path().join("book/src")).unwrap();
        fs::write(copy.path().join("book/src/format.md"), page).unwrap();
        let elsewhere = format!("{page}\nSee `ch02-b`.\n");
        fs::write(copy.path().join("book/src/map.md"), elsewhere).unwrap();
        cut_pages(copy.path(), &chapters[1..]).unwrap();
        let format = fs::read_to_string(copy.path().join("book/src/format.md")).unwrap();
        assert_eq!(format, kept);
        assert!(!copy.path().join("book/src/map.md").exists());
    }

    #[test]
    fn code_uses_a_chapter_by_its_crate_or_its_module_and_prose_only_names_it() {
        for used in ["use ch42_lenses::Lens;", "mod ch42;", "ch42::figure()"] {
            assert!(names_chapter_in_code(used, "42"), "{used}");
        }
        for named in [
            "/// See `ch42-lenses`.",
            "\"chapters/42-lenses/src\"",
            "ch42.rs",
        ] {
            assert!(!names_chapter_in_code(named, "42"), "{named}");
        }
    }

    /// A workspace of two chapters, each with one region, in a temporary folder.
    fn two_chapters() -> (tempfile::TempDir, Vec<Chapter>) {
        let dir = tempfile::tempdir().unwrap();
        for (folder, package, body) in [
            ("01-a", "ch01-a", "let first = x.wrapping_mul(11);"),
            ("02-b", "ch02-b", "let second = x.wrapping_mul(13);"),
        ] {
            let src = dir.path().join("chapters").join(folder).join("src");
            fs::create_dir_all(&src).unwrap();
            let manifest = format!("[package]\nname = \"{package}\"\nversion = \"0.1.0\"\n");
            fs::write(src.parent().unwrap().join("Cargo.toml"), manifest).unwrap();
            let lib = format!(
                "pub fn f(x: u32) -> u32 {{\n    // SOLUTION: a multiple\n    {body}\n    x\n    \
                 // END SOLUTION\n}}\n"
            );
            fs::write(src.join("lib.rs"), lib).unwrap();
        }
        let chapters = super::super::workspace::select_chapters(dir.path(), "all").unwrap();
        (dir, chapters)
    }

    #[test]
    fn a_solution_line_in_any_file_of_the_copy_is_found_and_named() {
        let (root, chapters) = two_chapters();
        let copy = tempfile::tempdir().unwrap();
        fs::create_dir_all(copy.path().join("book")).unwrap();
        fs::write(copy.path().join("README.md"), "Nothing to see.\n").unwrap();
        let later = &chapters[1..];
        assert_eq!(
            check_no_leaks(root.path(), copy.path(), &chapters, later).unwrap(),
            2
        );
        for (file, written, found) in [
            (
                "book/page.md",
                "    let second = x.wrapping_mul(13);",
                "let second = x.wrapping_mul(13);",
            ),
            (
                "README.md",
                "first: `let first = x.wrapping_mul(11);`",
                "let first = x.wrapping_mul(11);",
            ),
        ] {
            let path = copy.path().join(file);
            let before = fs::read_to_string(&path).unwrap_or_default();
            fs::write(&path, format!("{before}{written}\n")).unwrap();
            let error = check_no_leaks(root.path(), copy.path(), &chapters, later)
                .unwrap_err()
                .to_string();
            assert!(
                error.contains(&format!("{file} holds `{found}` of f")),
                "{error}"
            );
            fs::write(&path, before).unwrap();
        }
    }

    #[test]
    fn a_line_the_copy_rightly_holds_elsewhere_is_not_looked_for() {
        let (root, chapters) = two_chapters();
        // Chapter 01's solution line is also code outside any region of the workspace.
        fs::create_dir_all(root.path().join("common")).unwrap();
        fs::write(
            root.path().join("common/lib.rs"),
            "fn g(x: u32) -> u32 {\n    let first = x.wrapping_mul(11);\n    first\n}\n",
        )
        .unwrap();
        let copy = tempfile::tempdir().unwrap();
        fs::write(
            copy.path().join("lib.rs"),
            "let first = x.wrapping_mul(11);\n",
        )
        .unwrap();
        assert_eq!(
            check_no_leaks(root.path(), copy.path(), &chapters, &[]).unwrap(),
            1
        );
    }
}
