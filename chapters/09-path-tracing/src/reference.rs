//! The path-traced Cornell box's converged reference, made by the project and shipped beside the
//! scene, as chapter 08's is: two independent renders of [`HALF_SPP`] samples per pixel each (MIS,
//! Sobol′ dimensions, different seeds), averaged; half the RMS difference of the two halves
//! estimates its own RMSE, which the report states beside the errors it measures against it.
//!
//! `cargo run --release -p ch09-path-tracing -- reference` makes it again.

use std::path::{Path, PathBuf};

use ch08_area_lights::reference::{Reference, load_named, render_halves, write_named};
use drt_common::cli::Progress;

use crate::strategy::Strategy;

/// Samples per pixel of each half (a square, for the stratified pattern).
pub const HALF_SPP: u32 = 4096;

/// The seeds of the two halves.
pub const SEEDS: [u64; 2] = [2001, 2002];

/// The name of its files, `cornell-box-path.exr` and `cornell-box-path.toml`.
const STEM: &str = "cornell-box-path";

/// The folder the reference ships in.
#[must_use]
pub fn folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("reference")
}

/// Renders the reference with `half_spp` samples per pixel in each half.
///
/// # Errors
/// When the scene is refused or a render fails.
pub fn render(half_spp: u32, progress: &Progress) -> anyhow::Result<Reference> {
    render_halves(&Strategy::shipped().scene()?, half_spp, SEEDS, progress)
}

/// Writes `reference` into `dir`.
///
/// # Errors
/// When a file cannot be written.
pub fn write(reference: &Reference, dir: &Path) -> anyhow::Result<()> {
    write_named(reference, dir, STEM, "ch09-path-tracing reference")
}

/// The shipped reference.
///
/// # Errors
/// When its files are missing or malformed.
pub fn load() -> anyhow::Result<Reference> {
    load_named(&folder(), STEM)
}
