//! Conventions every command of the workspace shares: progress bars, output folders, errors as
//! messages and exit codes, and the commands every chapter has besides its own.

mod jobs;
mod progress;

use std::path::Path;

pub use jobs::ChapterJob;
pub use progress::Progress;

/// Creates `dir` (and its parents) if needed, with an error that names it.
///
/// # Errors
/// When the folder cannot be created.
pub fn ensure_folder(dir: &Path) -> anyhow::Result<()> {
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
