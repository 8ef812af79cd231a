//! Conventions every command of the workspace shares: how progress is shown and how a count or
//! an output folder is checked before any work starts.

use std::io::IsTerminal;
use std::path::Path;

use indicatif::{ProgressBar, ProgressStyle};

/// A progress bar on standard error, hidden when the user asked for quiet or standard error is
/// not a terminal (so logs and CI stay clean).
#[derive(Debug, Clone)]
pub struct Progress {
    bar: ProgressBar,
}

impl Progress {
    /// A bar of `steps` steps, labelled `label`, shown unless `quiet` or not on a terminal.
    #[must_use]
    pub fn new(steps: u64, label: &str, quiet: bool) -> Self {
        let bar = if quiet || !std::io::stderr().is_terminal() {
            ProgressBar::hidden()
        } else {
            let style = ProgressStyle::with_template("{msg:>24} [{bar:40}] {pos}/{len} {elapsed}")
                .expect("the template is valid")
                .progress_chars("=> ");
            ProgressBar::new(steps).with_style(style)
        };
        bar.set_message(label.to_owned());
        Self { bar }
    }

    /// A bar that never shows: for tests and library callers.
    #[must_use]
    pub fn hidden() -> Self {
        Self {
            bar: ProgressBar::hidden(),
        }
    }

    /// Marks one step done.
    pub fn step(&self) {
        self.bar.inc(1);
    }

    /// Adds `steps` to the bar's length (for work whose size is known only as it starts).
    pub fn extend(&self, steps: u64) {
        self.bar.inc_length(steps);
    }

    /// Changes the label.
    pub fn label(&self, label: &str) {
        self.bar.set_message(label.to_owned());
    }

    /// Removes the bar from the terminal.
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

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
