//! The Cornell box's converged reference, made by the project and shipped beside the scene:
//! two independent renders of [`HALF_SPP`] samples per pixel each (the pixel pattern stratified,
//! the light's points Sobol′, different seeds), averaged. Half the RMS difference of the two
//! halves estimates the reference's own RMSE, which the report states beside the errors it
//! measures against it: an error much larger than it is the strategy's, not the reference's.
//!
//! `cargo run --release -p ch08-area-lights -- reference` makes it again (about a quarter of an
//! hour on two cores).

use std::path::{Path, PathBuf};

use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::output::{LinearImage, write_text};
use drt_common::sampler::Dimensions;
use drt_common::scene::{Scene, SceneFormat};
use serde::{Deserialize, Serialize};

use crate::strategy::Strategy;

/// Samples per pixel of each half (a square, for the stratified pattern).
pub const HALF_SPP: u32 = 8100;

/// The seeds of the two halves.
pub const SEEDS: [u64; 2] = [1001, 1002];

/// The folder the reference ships in.
#[must_use]
pub fn folder() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("reference")
}

/// How the shipped reference was made, written beside it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReferenceInfo {
    /// Samples per pixel of each half.
    pub half_spp: u32,
    /// The seeds of the halves.
    pub seeds: [u64; 2],
    /// The reference's own RMSE, estimated as half the RMS difference of its halves.
    pub own_rmse: f64,
}

/// The reference image and how it was made.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    /// The average of the two halves.
    pub image: LinearImage,
    /// How it was made.
    pub info: ReferenceInfo,
}

/// The strategy of the reference: one Sobol′ light sample per pixel sample.
#[must_use]
pub fn strategy() -> Strategy {
    Strategy {
        pattern: PatternName::Stratified,
        dimensions: Dimensions::Sobol,
        light_samples: 1,
        refine: None,
    }
}

/// Renders the reference with `half_spp` samples per pixel in each half.
///
/// # Errors
/// When the scene is refused or a render fails.
pub fn render(half_spp: u32, progress: &Progress) -> anyhow::Result<Reference> {
    render_halves(&strategy().scene()?, half_spp, SEEDS, progress)
}

/// The reference of any scene: two renders of `half_spp` samples per pixel with the two `seeds`,
/// averaged, and its own RMSE from their difference.
///
/// # Errors
/// When a render fails.
pub fn render_halves<F: SceneFormat>(
    scene: &Scene<F>,
    half_spp: u32,
    seeds: [u64; 2],
    progress: &Progress,
) -> anyhow::Result<Reference> {
    let halves = seeds.map(|seed| {
        let overrides = RenderOverrides {
            spp: Some(half_spp),
            seed: Some(seed),
            resolution: None,
            threads: None,
        };
        scene.render(&overrides, progress)
    });
    let [a, b] = halves;
    let (a, b) = (a?, b?);
    let mut image = LinearImage::new(a.width(), a.height());
    for y in 0..a.height() {
        for x in 0..a.width() {
            image.set(x, y, 0.5 * (a.get(x, y) + b.get(x, y)));
        }
    }
    // (A − B)/2 has the variance of the mean (A + B)/2 when A and B are independent.
    let pixels = a.pixels().len() as f64;
    let own_rmse = (a.squared_error(&b) / pixels).sqrt() / 2.0;
    Ok(Reference {
        image,
        info: ReferenceInfo {
            half_spp,
            seeds,
            own_rmse,
        },
    })
}

/// Writes `reference` as `cornell-box.exr` and `cornell-box.toml` into `dir`.
///
/// # Errors
/// When a file cannot be written.
pub fn write(reference: &Reference, dir: &Path) -> anyhow::Result<()> {
    write_named(reference, dir, "cornell-box", "ch08-area-lights reference")
}

/// Writes `reference` as `STEM.exr` and `STEM.toml` into `dir`, the latter saying it was made
/// by `command`.
///
/// # Errors
/// When a file cannot be written.
pub fn write_named(
    reference: &Reference,
    dir: &Path,
    stem: &str,
    command: &str,
) -> anyhow::Result<()> {
    reference.image.write(&dir.join(format!("{stem}.exr")))?;
    let text = format!(
        "# How {stem}.exr was made: `{command}`.\n{}",
        toml::to_string(&reference.info)?
    );
    write_text(&dir.join(format!("{stem}.toml")), &text)?;
    Ok(())
}

/// The shipped reference.
///
/// # Errors
/// When its files are missing or malformed.
pub fn load() -> anyhow::Result<Reference> {
    load_named(&folder(), "cornell-box")
}

/// The reference shipped in `dir` as `STEM.exr` and `STEM.toml`.
///
/// # Errors
/// When its files are missing or malformed.
pub fn load_named(dir: &Path, stem: &str) -> anyhow::Result<Reference> {
    let image = LinearImage::read_exr(&dir.join(format!("{stem}.exr")))?;
    let path = dir.join(format!("{stem}.toml"));
    let text = std::fs::read_to_string(&path)
        .map_err(|e| anyhow::anyhow!("cannot read {}: {e}", path.display()))?;
    let info = drt_common::scene::parse_toml(&path, &text)?;
    Ok(Reference { image, info })
}
