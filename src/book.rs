//! `drt book`: the book in one command. It checks the tools the book needs and says how to
//! install any that is missing, all before anything is written; then it makes every chapter's
//! figures and the speed-against-error report, compiles the interactive figures to
//! WebAssembly, checks that every generated file a page names is there, and runs mdBook.
//!
//! In a hand-out of `drt assignment` it builds the student's edition instead: the figures are
//! the ones the hand-out came with (its stubs cannot draw them), and there is no interactive
//! module, which would be compiled from the solutions.

use std::ffi::OsString;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{Context, bail};

use crate::assignment::handout::HANDOUT_MARKER;
use crate::assignment::workspace::find_root;
use crate::{gallery, report};

/// The options of `drt book`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Serve the built book over HTTP and open it in a browser (`mdbook serve --open`), as the
    /// interactive figures need; stop it with Ctrl-C.
    #[arg(long)]
    serve: bool,
    /// Keep the figures and the report in `book/src/generated` from an earlier run instead of
    /// making them again (the report takes minutes).
    #[arg(long)]
    keep_generated: bool,
    /// Show no progress bars.
    #[arg(long)]
    quiet: bool,
}

/// Where the generated files go, inside the workspace.
const GENERATED: &str = "book/src/generated";
/// The WebAssembly target the interactive figures are compiled for.
const WASM_TARGET: &str = "wasm32-unknown-unknown";
/// The module cargo writes, inside the target folder.
const MODULE: &str = "wasm32-unknown-unknown/wasm/drt_figures.wasm";

/// A program the book needs, and how to install it.
struct Tool {
    /// The program's name on the path.
    program: &'static str,
    /// The environment variable that names another program to run instead.
    variable: &'static str,
    /// The command that installs it, as CI does.
    install: &'static str,
}

/// mdBook, and the preprocessor that renders its math.
const TOOLS: [Tool; 2] = [
    Tool {
        program: "mdbook",
        variable: "MDBOOK",
        install: "cargo install --locked mdbook --version 0.5.3",
    },
    Tool {
        program: "mdbook-katex",
        variable: "MDBOOK_KATEX",
        install: "cargo install --locked mdbook-katex --version 0.10.0",
    },
];

impl Tool {
    /// The program to run: the variable's value, or the program's name on the path.
    fn command(&self) -> OsString {
        std::env::var_os(self.variable).unwrap_or_else(|| self.program.into())
    }

    /// Whether the program runs (`--version` succeeds).
    fn runs(&self) -> bool {
        Command::new(self.command())
            .arg("--version")
            .output()
            .is_ok_and(|out| out.status.success())
    }
}

/// Makes the book as `args` says, in the workspace around the current folder.
///
/// # Errors
/// When a tool is missing (saying how to install it), a figure, the report or the WebAssembly
/// module cannot be made, a page names a generated file that was not made, or mdBook fails or
/// warns.
pub fn run(args: &Args) -> anyhow::Result<()> {
    let root = find_root(&std::env::current_dir().context("cannot read the current folder")?)?;
    if root.join(HANDOUT_MARKER).is_file() {
        return student_edition(&root, args.serve);
    }
    check_tools(&root, true)?;
    let generated = root.join(GENERATED);
    if !args.keep_generated {
        make_generated(&generated, args.quiet)?;
    }
    let module = build_module(&root)?;
    let interactive = generated.join("interactive");
    fs::create_dir_all(&interactive)
        .with_context(|| format!("cannot create {}", interactive.display()))?;
    fs::copy(&module, interactive.join("drt_figures.wasm"))
        .with_context(|| format!("cannot copy {} into the book", module.display()))?;
    let missing = missing_generated(&root.join("book/src"))?;
    if !missing.is_empty() {
        bail!(
            "the book names generated files that are not there: {}{}",
            missing.join(", "),
            if args.keep_generated {
                " (run without --keep-generated to make them)"
            } else {
                ""
            }
        );
    }
    run_mdbook(&root, args.serve)
}

/// Builds (or serves) the student's edition of the hand-out at `root`, from its own figures.
fn student_edition(root: &Path, serve: bool) -> anyhow::Result<()> {
    check_tools(root, false)?;
    let missing = missing_generated(&root.join("book/src"))?;
    if !missing.is_empty() {
        bail!(
            "this hand-out came without the book's figures ({} and more are missing); the \
             instructor's `drt assignment` copies them when the workspace has made them with \
             `drt book`",
            missing[0]
        );
    }
    run_mdbook(root, serve)?;
    if !serve {
        println!("this is the student's edition: its listings show this copy's code");
    }
    Ok(())
}

/// Checks that every tool the book needs runs (the WebAssembly target only `with_wasm`), before
/// anything is written.
///
/// # Errors
/// Naming each missing tool and the command that installs it.
fn check_tools(root: &Path, with_wasm: bool) -> anyhow::Result<()> {
    let mut missing: Vec<String> = TOOLS
        .iter()
        .filter(|tool| !tool.runs())
        .map(|tool| format!("{} (`{}`)", tool.program, tool.install))
        .collect();
    if with_wasm && !has_wasm_target(root) {
        missing.push(format!(
            "the {WASM_TARGET} target (`rustup target add {WASM_TARGET}`)"
        ));
    }
    if missing.is_empty() {
        return Ok(());
    }
    bail!(
        "the book needs what is not installed here: {}; install it and run again (nothing was \
         written)",
        missing.join("; ")
    )
}

/// Whether the toolchain that builds the workspace has the WebAssembly target's standard
/// library.
fn has_wasm_target(root: &Path) -> bool {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    let out = Command::new(rustc)
        .current_dir(root)
        .args(["--print", "target-libdir", "--target", WASM_TARGET])
        .output();
    let Ok(out) = out else { return false };
    let libdir = PathBuf::from(String::from_utf8_lossy(&out.stdout).trim());
    out.status.success()
        && fs::read_dir(&libdir).is_ok_and(|mut entries| {
            entries.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with("libcore")))
        })
}

/// Makes the figures and the report into `generated`, replacing what is there only once both
/// are made, so that a failure leaves the earlier ones as they were.
fn make_generated(generated: &Path, quiet: bool) -> anyhow::Result<()> {
    let parent = generated
        .parent()
        .context("the generated folder has a parent")?;
    let fresh = tempfile::Builder::new()
        .prefix(".generated-")
        .tempdir_in(parent)
        .with_context(|| format!("cannot create a folder in {}", parent.display()))?;
    gallery::run(&fresh.path().join("gallery"), quiet, &[])?;
    report::run(&fresh.path().join("report"), quiet, &[])?;
    if generated.exists() {
        fs::remove_dir_all(generated)
            .with_context(|| format!("cannot remove the old {}", generated.display()))?;
    }
    fs::rename(fresh.keep(), generated)
        .with_context(|| format!("cannot move the new files to {}", generated.display()))
}

/// Compiles the interactive figures to WebAssembly and returns the module's path.
fn build_module(root: &Path) -> anyhow::Result<PathBuf> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args([
            "build",
            "--locked",
            "-p",
            "drt-figures",
            "--profile",
            "wasm",
        ])
        .args(["--target", WASM_TARGET])
        .status()
        .context("cannot run cargo")?;
    if !status.success() {
        bail!("the interactive figures did not compile to WebAssembly ({status})");
    }
    let target =
        std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    Ok(target.join(MODULE))
}

/// The generated files (`generated/…`) that the pages in `src` name and that are not there.
fn missing_generated(src: &Path) -> anyhow::Result<Vec<String>> {
    let mut missing = Vec::new();
    let pages = fs::read_dir(src).with_context(|| format!("cannot read {}", src.display()))?;
    for page in pages {
        let path = page?.path();
        if path.extension().is_none_or(|e| e != "md") {
            continue;
        }
        let text =
            fs::read_to_string(&path).with_context(|| format!("cannot read {}", path.display()))?;
        for named in generated_names(&text) {
            if !src.join(&named).is_file() && !missing.contains(&named) {
                missing.push(named);
            }
        }
    }
    missing.sort();
    Ok(missing)
}

/// Every `generated/…` path that `text` names.
fn generated_names(text: &str) -> Vec<String> {
    let allowed = |c: char| c.is_ascii_alphanumeric() || "_./-".contains(c);
    text.match_indices("generated/")
        .map(|(start, _)| {
            let rest = &text[start..];
            let end = rest.find(|c| !allowed(c)).unwrap_or(rest.len());
            rest[..end].trim_end_matches('.').to_owned()
        })
        .collect()
}

/// The mdBook program: `$MDBOOK`, or `mdbook` on the path.
pub fn mdbook() -> OsString {
    TOOLS[0].command()
}

/// Builds the book of the workspace (or hand-out) at `root` with mdBook, refusing a build that
/// logs an error or a warning (mdBook logs a missing include or figure and still succeeds).
///
/// # Errors
/// When mdBook cannot be run, fails, or warns.
pub fn build_with_mdbook(root: &Path) -> anyhow::Result<()> {
    let out = Command::new(mdbook())
        .current_dir(root)
        .args(["build", "book"])
        .output()
        .with_context(|| format!("cannot run {}", mdbook().to_string_lossy()))?;
    let log = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    if !out.status.success() || log.contains("ERROR") || log.contains("WARN") {
        bail!(
            "mdBook did not build the book in {} cleanly:\n{log}",
            root.display()
        );
    }
    Ok(())
}

/// Builds the book with mdBook (or serves it), refusing a build that warns.
fn run_mdbook(root: &Path, serve: bool) -> anyhow::Result<()> {
    if serve {
        let status = Command::new(mdbook())
            .current_dir(root)
            .args(["serve", "book", "--open"])
            .status()
            .context("cannot run mdBook")?;
        if !status.success() {
            bail!("mdBook stopped serving the book ({status})");
        }
        return Ok(());
    }
    build_with_mdbook(root)?;
    println!(
        "built the book into {}; the interactive figures need it served (--serve)",
        root.join("book/book/index.html").display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_paths_are_read_up_to_the_first_character_a_path_does_not_have() {
        let text = "![a](generated/gallery/ch01-random/pairs.svg) and \
                    {{#include generated/report/report.md}}, then generated/x.png.";
        assert_eq!(
            generated_names(text),
            [
                "generated/gallery/ch01-random/pairs.svg",
                "generated/report/report.md",
                "generated/x.png"
            ]
        );
    }

    #[test]
    fn a_page_naming_a_file_that_is_not_there_is_reported() {
        let src = tempfile::tempdir().expect("a folder");
        fs::create_dir_all(src.path().join("generated")).expect("a folder");
        fs::write(src.path().join("generated/here.png"), b"").expect("a file");
        let page = "![](generated/here.png) ![](generated/gone.png)";
        fs::write(src.path().join("page.md"), page).expect("a page");
        assert_eq!(
            missing_generated(src.path()).expect("readable"),
            ["generated/gone.png"]
        );
    }
}
