//! `drt book`: a missing tool is named with the command that installs it, before anything is
//! written.

use std::path::Path;
use std::process::Command;

/// Every file below `dir`, relative to it, sorted.
fn files(dir: &Path) -> Vec<String> {
    let mut found = Vec::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).expect("readable") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                folders.push(path);
            } else {
                let relative = path.strip_prefix(dir).expect("below dir");
                found.push(relative.display().to_string());
            }
        }
    }
    found.sort();
    found
}

#[test]
fn missing_tools_are_named_with_their_install_commands_and_nothing_is_written() {
    let dir = tempfile::tempdir().expect("a folder");
    let root = dir.path();
    std::fs::write(root.join("Cargo.toml"), "[workspace]\nmembers = []\n").expect("a manifest");
    std::fs::create_dir_all(root.join("book/src")).expect("a book");
    std::fs::write(root.join("book/src/page.md"), "![](generated/figure.png)\n").expect("a page");
    let before = files(root);
    let out = Command::new(env!("CARGO_BIN_EXE_drt"))
        .arg("book")
        .current_dir(root.join("book"))
        .env("MDBOOK", root.join("no-mdbook"))
        .env("MDBOOK_KATEX", root.join("no-mdbook-katex"))
        .output()
        .expect("drt runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    for install in [
        "cargo install --locked mdbook --version 0.5.3",
        "cargo install --locked mdbook-katex --version 0.10.0",
    ] {
        assert!(err.contains(install), "{install} in: {err}");
    }
    assert!(err.contains("nothing was written"), "{err}");
    assert_eq!(files(root), before);
}

/// A stand-in for a program: it records its arguments in `log` and succeeds.
#[cfg(unix)]
fn recorder(path: &Path, log: &Path) {
    use std::os::unix::fs::PermissionsExt;
    let script = format!("#!/bin/sh\necho \"$@\" >> '{}'\n", log.display());
    std::fs::write(path, script).expect("a script");
    std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o755)).expect("executable");
}

#[cfg(unix)]
#[test]
fn a_hand_out_builds_its_book_from_the_figures_it_came_with() {
    let dir = tempfile::tempdir().expect("a folder");
    let root = dir.path().join("hand-out");
    std::fs::create_dir_all(root.join("book/src")).expect("a book");
    std::fs::write(root.join("Cargo.toml"), "[workspace]\nmembers = []\n").expect("a manifest");
    std::fs::write(root.join("ASSIGNMENT.toml"), "stubbed = [\"02\"]\n").expect("a marker");
    std::fs::write(root.join("book/src/page.md"), "![](generated/figure.png)\n").expect("a page");
    let log = dir.path().join("calls");
    let (mdbook, katex) = (dir.path().join("mdbook"), dir.path().join("mdbook-katex"));
    recorder(&mdbook, &log);
    recorder(&katex, &log);
    let book = || {
        Command::new(env!("CARGO_BIN_EXE_drt"))
            .arg("book")
            .current_dir(&root)
            .env("MDBOOK", &mdbook)
            .env("MDBOOK_KATEX", &katex)
            .output()
            .expect("drt runs")
    };
    let out = book();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "built without its figures: {err}");
    assert!(err.contains("came without the book's figures"), "{err}");
    assert!(err.contains("generated/figure.png"), "{err}");

    std::fs::create_dir_all(root.join("book/src/generated")).expect("a folder");
    std::fs::write(root.join("book/src/generated/figure.png"), b"").expect("a figure");
    std::fs::remove_file(&log).expect("the first run's calls");
    let out = book();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    // The tools were asked for their versions, then mdBook built the book: no figure was made
    // and nothing was compiled, which a hand-out's stubs could not do.
    let calls = std::fs::read_to_string(&log).expect("the calls");
    assert_eq!(calls, "--version\n--version\nbuild book\n");
}
