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
