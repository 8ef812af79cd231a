//! Progress bars that show on a terminal and stay out of logs.

#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
use std::io::IsTerminal;

#[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
use indicatif::{ProgressBar, ProgressStyle};

/// A web page (the book's interactive figures) has no terminal, and indicatif would bring
/// JavaScript glue there: no bar is ever made.
#[cfg(all(target_family = "wasm", target_os = "unknown"))]
type ProgressBar = web::NoBar;

/// A progress bar on standard error, hidden when the user asked for quiet or standard error is
/// not a terminal (so logs and CI stay clean).
///
/// A bar that never shows is no bar at all: its steps cost nothing.
#[derive(Debug, Clone)]
pub struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    /// A bar of `steps` steps, labelled `label`, shown unless `quiet` or not on a terminal.
    #[must_use]
    #[cfg(not(all(target_family = "wasm", target_os = "unknown")))]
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
        Self { bar: Some(bar) }
    }

    /// A bar that never shows: for tests and library callers.
    #[must_use]
    pub fn hidden() -> Self {
        Self { bar: None }
    }

    /// Marks one step done.
    pub fn step(&self) {
        if let Some(bar) = &self.bar {
            bar.inc(1);
        }
    }

    /// Adds `steps` to the bar's length (for work whose size is known only as it starts).
    pub fn extend(&self, steps: u64) {
        if let Some(bar) = &self.bar {
            bar.inc_length(steps);
        }
    }

    /// Changes the label.
    pub fn label(&self, label: &str) {
        if let Some(bar) = &self.bar {
            bar.set_message(label.to_owned());
        }
    }

    /// Removes the bar from the terminal.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

#[cfg(all(target_family = "wasm", target_os = "unknown"))]
impl Progress {
    /// No bar: a web page has no terminal to show it on.
    #[must_use]
    pub fn new(_steps: u64, _label: &str, _quiet: bool) -> Self {
        Self { bar: None }
    }
}

#[cfg(all(target_family = "wasm", target_os = "unknown"))]
mod web {
    /// The bar that a web page never makes: no value of it exists.
    #[derive(Debug, Clone)]
    pub enum NoBar {}

    impl NoBar {
        pub fn inc(&self, _: u64) {
            match *self {}
        }

        pub fn inc_length(&self, _: u64) {
            match *self {}
        }

        pub fn set_message(&self, _: String) {
            match *self {}
        }

        pub fn finish_and_clear(&self) {
            match *self {}
        }
    }
}
