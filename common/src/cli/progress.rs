//! Progress bars that show on a terminal and stay out of logs.

use std::io::IsTerminal;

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
            let style = ProgressStyle::with_template(
                "{msg:>24} [{bar:40}] {pos}/{len} {elapsed} (eta {eta})",
            )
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
