//! Conventions every command of the workspace shares: progress bars, output folders, errors as
//! messages and exit codes, the commands every chapter has besides its own, and the `render`
//! command of the chapters that read scene files.

mod chapter_args;
mod jobs;
mod progress;
mod scene_render;

use std::path::Path;

pub use chapter_args::{ChapterArgs, ChapterCommand, NoCommands};
pub use jobs::ChapterJob;
pub use progress::Progress;
pub use scene_render::{SceneRenderArgs, render_scene_file};

/// Creates `dir` (and its parents) if needed, with an error that names it.
///
/// # Errors
/// When the folder cannot be created.
pub fn ensure_folder(dir: &Path) -> anyhow::Result<()> {
    // The nearest ancestor that exists tells a file in the way from any other failure.
    if let Some(file) = dir.ancestors().find(|a| a.exists()).filter(|a| !a.is_dir()) {
        anyhow::bail!(
            "cannot create the folder {}: {} is a file, not a folder",
            dir.display(),
            file.display()
        );
    }
    std::fs::create_dir_all(dir)
        .map_err(|e| anyhow::anyhow!("cannot create the folder {}: {e}", dir.display()))
}

/// Runs a command's body and turns its error into a message on standard error and exit code 1,
/// so that bad input ends with a sentence, never a panic or a debug dump.
pub fn exit_code(result: anyhow::Result<()>) -> std::process::ExitCode {
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::FAILURE
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_file_in_the_way_of_a_folder_is_named() {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let file = dir.path().join("afile");
        std::fs::write(&file, "").expect("a file");
        for wanted in [file.clone(), file.join("sub")] {
            let e = ensure_folder(&wanted).unwrap_err().to_string();
            assert!(
                e.ends_with(&format!("{} is a file, not a folder", file.display())),
                "{e}"
            );
        }
        let folder = dir.path().join("a").join("b");
        ensure_folder(&folder).expect("created");
        assert!(folder.is_dir());
        ensure_folder(&folder).expect("already there");
    }
}
