//! A standalone copy of the workspace: the files that make it build and nothing it produces
//! (no `target/`, `out/`, `.git/`, built book or generated figures).

use std::fs;
use std::path::Path;

use anyhow::{Context, bail};

use super::markers::{Hints, stub, switchable};
use super::workspace::Chapter;

/// The top-level entries a copy holds, when they exist; `Cargo.toml` must.
const ENTRIES: &[&str] = &[
    "Cargo.toml",
    "Cargo.lock",
    "src",
    "tests",
    "common",
    "chapters",
    "book",
    "README.md",
    ".ci",
    ".gitignore",
    "rustfmt.toml",
    ".rustfmt.toml",
    "clippy.toml",
    ".clippy.toml",
    "rust-toolchain.toml",
];

/// Paths below the root that a copy leaves out: what `mdbook` and `drt gallery` produce.
const SKIPPED: &[&str] = &["book/book", "book/src/generated"];

/// Folder names a copy leaves out at any depth: build output, installed packages and version
/// control.
const SKIPPED_NAMES: &[&str] = &["target", "node_modules", ".git"];

/// Checks that `out` does not exist or is an empty folder.
///
/// # Errors
/// When `out` is a file, a non-empty folder, or cannot be listed.
pub fn check_out_is_free(out: &Path) -> anyhow::Result<()> {
    if !out.exists() {
        return Ok(());
    }
    if !out.is_dir() {
        bail!("{} exists and is not a folder", out.display());
    }
    let mut entries =
        fs::read_dir(out).with_context(|| format!("cannot list {}", out.display()))?;
    if entries.next().is_some() {
        bail!(
            "{} exists and is not empty; choose a new or empty folder",
            out.display()
        );
    }
    Ok(())
}

/// Copies the workspace at `root` into `out` (which must not exist or be empty).
///
/// # Errors
/// When `out` is not free, `root` has no `Cargo.toml`, or a file cannot be copied.
pub fn copy_workspace(root: &Path, out: &Path) -> anyhow::Result<()> {
    check_out_is_free(out)?;
    if !root.join("Cargo.toml").is_file() {
        bail!("{} has no Cargo.toml", root.display());
    }
    if let Some(entry) = ENTRIES.iter().find(|e| out.starts_with(root.join(e))) {
        bail!(
            "{} lies inside {entry}, which the copy copies; choose a folder elsewhere",
            out.display()
        );
    }
    fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    for entry in ENTRIES {
        let from = root.join(entry);
        if from.exists() {
            copy_tree(&from, &out.join(entry), Path::new(entry))?;
        }
    }
    Ok(())
}

/// Copies `from` to `to`, a file or a whole folder; `relative` is `from` relative to the root.
fn copy_tree(from: &Path, to: &Path, relative: &Path) -> anyhow::Result<()> {
    if SKIPPED.iter().any(|s| relative == Path::new(s)) {
        return Ok(());
    }
    if from.is_dir() {
        fs::create_dir_all(to).with_context(|| format!("cannot create {}", to.display()))?;
        let entries =
            fs::read_dir(from).with_context(|| format!("cannot list {}", from.display()))?;
        for entry in entries {
            let name = entry
                .with_context(|| format!("cannot list {}", from.display()))?
                .file_name();
            if SKIPPED_NAMES.iter().any(|s| name == *s) {
                continue;
            }
            copy_tree(&from.join(&name), &to.join(&name), &relative.join(&name))?;
        }
    } else {
        fs::copy(from, to)
            .with_context(|| format!("cannot copy {} to {}", from.display(), to.display()))?;
        keep_modified(from, to)?;
    }
    Ok(())
}

/// Gives `to` the modification time of `from`. Cargo judges a crate's sources by their times, so
/// a build of the same sources in a shared target folder stays up to date for the copy: only
/// what the copy rewrites is compiled again.
fn keep_modified(from: &Path, to: &Path) -> anyhow::Result<()> {
    let modified = fs::metadata(from)
        .and_then(|m| m.modified())
        .with_context(|| format!("cannot read the modification time of {}", from.display()))?;
    fs::File::options()
        .write(true)
        .open(to)
        .and_then(|file| file.set_modified(modified))
        .with_context(|| format!("cannot set the modification time of {}", to.display()))
}

/// The test module a chapter keeps from hand-outs: `tests/held_back.rs`, declared in
/// `tests/main.rs` by a line that starts `mod held_back;`.
pub const HELD_BACK: &str = "held_back";

/// The file of a chapter's plausible wrong solutions, in its folder, which hand-outs leave out
/// too (see [`super::wrong`]).
pub const WRONG: &str = "wrong.toml";

/// Removes every chapter's held-back tests from the copy at `out` (the module's file and the
/// line that declares it) and its plausible wrong solutions (`wrong.toml`). The grader and the
/// check run them; a student never sees them.
///
/// # Errors
/// When a file cannot be read, written or removed.
pub fn leave_out_held_back(out: &Path) -> anyhow::Result<()> {
    let chapters = out.join("chapters");
    let Ok(entries) = fs::read_dir(&chapters) else {
        return Ok(());
    };
    for entry in entries {
        let folder = entry
            .with_context(|| format!("cannot list {}", chapters.display()))?
            .path();
        // The plausible wrong solutions, close to the right ones, are the grader's too.
        let wrong = folder.join(WRONG);
        if wrong.is_file() {
            fs::remove_file(&wrong)
                .with_context(|| format!("cannot remove {}", wrong.display()))?;
        }
        let tests = folder.join("tests");
        let module = tests.join(format!("{HELD_BACK}.rs"));
        if module.is_file() {
            fs::remove_file(&module)
                .with_context(|| format!("cannot remove {}", module.display()))?;
        }
        let main = tests.join("main.rs");
        if main.is_file() {
            let text = fs::read_to_string(&main)
                .with_context(|| format!("cannot read {}", main.display()))?;
            let declaration = format!("mod {HELD_BACK};");
            if text
                .lines()
                .any(|l| l.trim_start().starts_with(&declaration))
            {
                let kept: String = text
                    .split_inclusive('\n')
                    .filter(|l| !l.trim_start().starts_with(&declaration))
                    .collect();
                fs::write(&main, kept)
                    .with_context(|| format!("cannot write {}", main.display()))?;
            }
        }
    }
    Ok(())
}

/// The lints that a chapter's stubs would set off until the student writes the bodies: the
/// arguments the bodies use, the imports and the helpers only they call.
const LEFT_UNUSED_BY_STUBS: &[&str] = &["unused_variables", "unused_imports", "dead_code"];

/// Lets the stubbed chapter at `folder` of the copy at `out` build without warnings: its
/// manifest allows [`LEFT_UNUSED_BY_STUBS`], with the workspace's other lints (the `[lints]`
/// that `workspace = true` takes) written out beside them, as cargo wants them in one place.
///
/// # Errors
/// When a manifest cannot be read, parsed or written.
pub fn allow_what_stubs_leave_unused(out: &Path, folder: &Path) -> anyhow::Result<()> {
    let path = out.join(folder).join("Cargo.toml");
    let text =
        fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
    let root = out.join("Cargo.toml");
    let workspace: toml::Table = fs::read_to_string(&root)
        .with_context(|| format!("cannot read {}", root.display()))?
        .parse()
        .with_context(|| format!("{} is not TOML", root.display()))?;
    let lines: Vec<&str> = text.lines().collect();
    let inherits = lines
        .windows(2)
        .position(|w| w[0].trim() == "[lints]" && w[1].replace(' ', "") == "workspace=true");
    let mut lints = match inherits {
        Some(_) => workspace
            .get("workspace")
            .and_then(|w| w.get("lints"))
            .and_then(toml::Value::as_table)
            .cloned()
            .unwrap_or_default(),
        None if text.contains("[lints") => bail!(
            "{} has lints of its own; a stubbed chapter needs `[lints] workspace = true` or none",
            path.display()
        ),
        None => toml::Table::new(),
    };
    let rust = lints
        .entry("rust")
        .or_insert_with(|| toml::Value::Table(toml::Table::new()));
    if let Some(rust) = rust.as_table_mut() {
        for lint in LEFT_UNUSED_BY_STUBS {
            rust.insert((*lint).to_owned(), toml::Value::String("allow".to_owned()));
        }
    }
    let mut table = toml::Table::new();
    table.insert("lints".to_owned(), toml::Value::Table(lints));
    let written = format!(
        "# The workspace's lints, but for what the stubs leave unused until their bodies are \
         written.\n{}",
        toml::to_string(&table).context("the lints do not serialize")?
    );
    let kept: Vec<&str> = match inherits {
        Some(at) => [&lines[..at], &lines[at + 2..]].concat(),
        None => lines,
    };
    let manifest = format!("{}\n\n{written}", kept.join("\n").trim_end());
    fs::write(&path, manifest).with_context(|| format!("cannot write {}", path.display()))
}

/// Which solution regions of a chapter a copy shows as stubs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stubs {
    /// Every solution in place.
    None,
    /// Every region of the chapter stubbed, with these hints.
    All(Hints),
    /// Every solution in place behind a switch that stubs one region, chosen by its chapter and
    /// number when the tests run (see [`switchable`]).
    Switchable,
}

/// Writes every marked file of `chapter` into the copy at `out`, stubbed as `stubs` says.
///
/// # Errors
/// When a file cannot be written.
pub fn write_chapter(out: &Path, chapter: &Chapter, stubs: Stubs) -> anyhow::Result<()> {
    let mut first = 1;
    for marked in &chapter.files {
        let text = match stubs {
            Stubs::None => marked.text.clone(),
            Stubs::All(hints) => stub(&marked.text, &marked.regions, hints),
            Stubs::Switchable => switchable(&marked.text, &marked.regions, &chapter.package, first),
        };
        first += marked.regions.len();
        let path = out.join(&marked.path);
        fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    Ok(())
}
