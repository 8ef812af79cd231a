//! The workspace as the assignment tooling sees it: its root, its chapter folders
//! `chapters/NN-topic/`, each chapter's package name and the solution regions of its sources.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

use super::markers::{Region, parse_regions};

/// The folder that holds the `Cargo.toml` with a `[workspace]` table, found by walking up from
/// `start`.
///
/// # Errors
/// When no folder from `start` up to the file-system root holds such a manifest.
pub fn find_root(start: &Path) -> anyhow::Result<PathBuf> {
    for dir in start.ancestors() {
        let manifest = dir.join("Cargo.toml");
        if manifest.is_file() && is_workspace_manifest(&manifest)? {
            return Ok(dir.to_path_buf());
        }
    }
    bail!(
        "no Cargo.toml with a [workspace] table in {} or any folder above it; run from inside \
         the workspace or pass --workspace",
        start.display()
    )
}

/// Checks that `root` holds a workspace manifest, with an error that says what is missing.
///
/// # Errors
/// When `root/Cargo.toml` is missing, unreadable or has no `[workspace]` table.
pub fn check_root(root: &Path) -> anyhow::Result<()> {
    let manifest = root.join("Cargo.toml");
    if !manifest.is_file() {
        bail!(
            "{} is not a workspace: it has no Cargo.toml",
            root.display()
        );
    }
    if !is_workspace_manifest(&manifest)? {
        bail!("{} has no [workspace] table", manifest.display());
    }
    Ok(())
}

fn is_workspace_manifest(manifest: &Path) -> anyhow::Result<bool> {
    let text = read(manifest)?;
    Ok(text.lines().any(|line| line.trim() == "[workspace]"))
}

/// Reads a text file, with an error that names it.
///
/// # Errors
/// When the file cannot be read as UTF-8 text.
pub fn read(path: &Path) -> anyhow::Result<String> {
    fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))
}

/// A source file of a chapter that holds solution regions.
#[derive(Debug, Clone)]
pub struct MarkedFile {
    /// The path relative to the workspace root, with `/` separators.
    pub path: PathBuf,
    /// The file's text with every solution in place.
    pub text: String,
    /// The file's regions, in order.
    pub regions: Vec<Region>,
}

/// A chapter folder `chapters/NN-topic/` and its solution regions.
#[derive(Debug, Clone)]
pub struct Chapter {
    /// The two-digit chapter number, as in the folder name.
    pub number: String,
    /// The package name from the chapter's `Cargo.toml`.
    pub package: String,
    /// The chapter's folder, relative to the workspace (`chapters/02-sampling`).
    pub folder: PathBuf,
    /// The source files with regions, sorted by path.
    pub files: Vec<MarkedFile>,
}

impl Chapter {
    /// How many regions the chapter holds.
    #[must_use]
    pub fn region_count(&self) -> usize {
        self.files.iter().map(|f| f.regions.len()).sum()
    }
}

/// The chapters that `selector` names: `all`, or a chapter number such as `02` (or `2`).
///
/// # Errors
/// When the selector is neither, no chapter folder has that number, a chapter's manifest or
/// sources cannot be read, its markers are wrong, or a chosen chapter has no region.
pub fn select_chapters(root: &Path, selector: &str) -> anyhow::Result<Vec<Chapter>> {
    let folders = chapter_folders(root)?;
    let chosen: Vec<(String, String)> = if selector == "all" {
        folders
    } else {
        let number: u32 = selector.parse().map_err(|_| {
            anyhow::anyhow!("--chapter takes a chapter number such as 01, or all; not {selector:?}")
        })?;
        let number = format!("{number:02}");
        let found: Vec<_> = folders
            .iter()
            .filter(|(n, _)| *n == number)
            .cloned()
            .collect();
        if found.is_empty() {
            let known: Vec<&str> = folders.iter().map(|(n, _)| n.as_str()).collect();
            bail!(
                "there is no chapter {number}: no folder chapters/{number}-* (the chapters are {})",
                if known.is_empty() {
                    "none".to_owned()
                } else {
                    known.join(", ")
                }
            );
        }
        found
    };
    if chosen.is_empty() {
        bail!("{} has no chapter folders chapters/NN-*", root.display());
    }
    chosen
        .into_iter()
        .map(|(number, name)| load_chapter(root, number, &name))
        .collect()
}

/// The packages that a chapter's tests build from the workspace's own sources: `common` (when
/// the workspace has it) and every chapter, whether chosen or not.
///
/// # Errors
/// When a manifest cannot be read or names no package.
pub fn library_packages(root: &Path) -> anyhow::Result<Vec<String>> {
    let mut folders = Vec::new();
    if root.join("common/Cargo.toml").is_file() {
        folders.push(PathBuf::from("common"));
    }
    for (_, name) in chapter_folders(root)? {
        folders.push(Path::new("chapters").join(name));
    }
    folders
        .iter()
        .map(|dir| {
            let manifest = dir.join("Cargo.toml");
            package_name(&read(&root.join(&manifest))?)
                .with_context(|| format!("in {}", manifest.display()))
        })
        .collect()
}

/// The `(number, folder name)` of every `chapters/NN-*` folder, sorted.
fn chapter_folders(root: &Path) -> anyhow::Result<Vec<(String, String)>> {
    let dir = root.join("chapters");
    let entries = fs::read_dir(&dir).with_context(|| format!("cannot list {}", dir.display()))?;
    let mut folders = Vec::new();
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot list {}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        let number = name.split_once('-').map(|(n, _)| n.to_owned());
        if let Some(number) =
            number.filter(|n| n.len() == 2 && n.bytes().all(|b| b.is_ascii_digit()))
            && entry.path().is_dir()
        {
            folders.push((number, name));
        }
    }
    folders.sort();
    Ok(folders)
}

fn load_chapter(root: &Path, number: String, folder: &str) -> anyhow::Result<Chapter> {
    let dir = Path::new("chapters").join(folder);
    let package = package_name(&read(&root.join(&dir).join("Cargo.toml"))?)
        .with_context(|| format!("in {}", dir.join("Cargo.toml").display()))?;
    let mut sources = Vec::new();
    files_with_extension(root, &dir, "rs", &mut sources)?;
    sources.sort();
    let mut files = Vec::new();
    for path in sources {
        let text = read(&root.join(&path))?;
        let regions = parse_regions(&path, &text)?;
        if regions.is_empty() {
            continue;
        }
        if !is_library_source(&dir, &path) {
            bail!(
                "{}:{}: solution regions belong in library code, not in tests, benches, examples, \
                 build scripts or main.rs",
                path.display(),
                regions[0].open_line
            );
        }
        files.push(MarkedFile {
            path,
            text,
            regions,
        });
    }
    let chapter = Chapter {
        number,
        package,
        folder: dir,
        files,
    };
    if chapter.region_count() == 0 {
        bail!("chapter {} has no solution regions", chapter.number);
    }
    Ok(chapter)
}

/// The package name from a manifest's `[package]` table.
///
/// # Errors
/// When the manifest has no `[package]` table or no `name = "..."` line in it.
pub fn package_name(manifest: &str) -> anyhow::Result<String> {
    let mut in_package = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_package = line == "[package]";
        } else if in_package
            && let Some((key, value)) = line.split_once('=')
            && key.trim() == "name"
            && let Some(name) = value
                .trim()
                .strip_prefix('"')
                .and_then(|v| v.strip_suffix('"'))
        {
            return Ok(name.to_owned());
        }
    }
    bail!("no name = \"...\" line in a [package] table")
}

/// Whether `path` (inside the chapter folder `dir`) is library code: under `src/`, not `main.rs`
/// nor a binary under `src/bin/`.
fn is_library_source(dir: &Path, path: &Path) -> bool {
    let Ok(inside) = path.strip_prefix(dir.join("src")) else {
        return false;
    };
    inside != Path::new("main.rs") && !inside.starts_with("bin")
}

/// Collects the files named `*.extension` under `root/dir` (relative to `root`), skipping
/// `target` folders.
///
/// # Errors
/// When a folder cannot be listed.
pub fn files_with_extension(
    root: &Path,
    dir: &Path,
    extension: &str,
    out: &mut Vec<PathBuf>,
) -> anyhow::Result<()> {
    let full = root.join(dir);
    let entries = fs::read_dir(&full).with_context(|| format!("cannot list {}", full.display()))?;
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot list {}", full.display()))?;
        let path = dir.join(entry.file_name());
        let kind = entry.file_type()?;
        if kind.is_dir() && entry.file_name() != "target" {
            files_with_extension(root, &path, extension, out)?;
        } else if kind.is_file() && path.extension().is_some_and(|e| e == extension) {
            out.push(path);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn package_name_is_read_from_the_package_table_only() {
        let manifest =
            "[workspace]\nname = \"no\"\n\n[package]\nversion = \"1\"\nname = \"ch02-sampling\"\n";
        assert_eq!(package_name(manifest).unwrap(), "ch02-sampling");
        assert!(package_name("[dependencies]\nname = \"x\"\n").is_err());
    }

    #[test]
    fn only_library_sources_may_hold_regions() {
        let dir = Path::new("chapters/01-demo");
        assert!(is_library_source(dir, &dir.join("src/lib.rs")));
        assert!(is_library_source(dir, &dir.join("src/shapes/disc.rs")));
        assert!(!is_library_source(dir, &dir.join("src/main.rs")));
        assert!(!is_library_source(dir, &dir.join("src/bin/tool.rs")));
        assert!(!is_library_source(dir, &dir.join("tests/uniform.rs")));
        assert!(!is_library_source(dir, &dir.join("benches/speed.rs")));
    }
}
