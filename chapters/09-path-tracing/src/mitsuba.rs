//! The standard to beat: Mitsuba 3's path tracer on the same box, timed in the same run as the
//! project's strategies. `compare/mitsuba_box.py` renders Mitsuba's own Cornell box (the scene
//! chapter 08's was copied from) with its light's surface black, paths counted as the project
//! counts them, the same film and filter, once to compile its kernels and once timed; its image
//! is measured against the project's reference like every strategy's.
//!
//! It needs Python 3 with the `mitsuba` package (and, for its vectorised variant, LLVM 19): CI
//! installs them. Where they are missing, the report says so instead of measuring.

use std::path::Path;
use std::process::Command;

use drt_common::output::LinearImage;

/// Mitsuba's samplers, from its plainest to its most even.
pub const SAMPLERS: [&str; 4] = ["independent", "stratified", "multijitter", "ldsampler"];

/// The script that renders and times Mitsuba's box.
const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/compare/mitsuba_box.py");

/// One render of Mitsuba's box.
#[derive(Debug, Clone, PartialEq)]
pub struct MitsubaRender {
    /// Mitsuba's sampler.
    pub sampler: &'static str,
    /// Samples per pixel.
    pub spp: u32,
    /// Seconds of the timed render.
    pub seconds: f64,
    /// The image.
    pub image: LinearImage,
}

/// Mitsuba's box with `sampler` at `spp` and `seed`, rendered by `python3` into `dir`.
///
/// # Errors
/// When Python or Mitsuba is missing, the script fails, or its image cannot be read.
pub fn render(
    sampler: &'static str,
    spp: u32,
    seed: u64,
    dir: &Path,
) -> anyhow::Result<MitsubaRender> {
    let out = dir.join(format!("mitsuba-{sampler}-{spp}.exr"));
    let run = Command::new("python3")
        .args([SCRIPT, sampler, &spp.to_string(), &seed.to_string()])
        .arg(&out)
        .output()
        .map_err(|e| anyhow::anyhow!("cannot run python3: {e}"))?;
    if !run.status.success() {
        let stderr = String::from_utf8_lossy(&run.stderr);
        let last = stderr
            .lines()
            .rev()
            .find(|l| !l.trim().is_empty())
            .unwrap_or("");
        anyhow::bail!("Mitsuba's render failed: {last}");
    }
    let stdout = String::from_utf8_lossy(&run.stdout);
    let seconds: f64 = stdout
        .lines()
        .rev()
        .find_map(|line| line.trim().parse().ok())
        .ok_or_else(|| anyhow::anyhow!("Mitsuba's script printed no time: {stdout}"))?;
    Ok(MitsubaRender {
        sampler,
        spp,
        seconds,
        image: LinearImage::read_exr(&out)?,
    })
}
