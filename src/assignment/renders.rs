//! The grader's pictures: each shipped scene of the chapter rendered small by the submission's
//! build of the chapter's program, beside the reference's render of it, with the RMSE between
//! the two and an error map.
//!
//! Both renders use the same settings and seed, and the workspace's renders are deterministic, so
//! a submission whose functions compute what the reference's compute gives the same image bit for
//! bit: an RMSE of 0. The error map shows `|Δ|` per pixel, the mean over its three channels, in
//! grey from black (equal) to white (the reference image's mean value, or more).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use anyhow::Context;
use drt_common::glam::Vec3;
use drt_common::output::LinearImage;

use super::each_test::{TestLimits, run_until};

/// The renders' size and samples per pixel (a square, as the stratified pattern needs), and
/// their seed: small, so that a class's renders take seconds.
const WIDTH: u32 = 128;
const HEIGHT: u32 = 96;
const SPP: u32 = 4;
const SEED: u64 = 1;

/// The chapter's program in cargo's JSON messages of its build: the binary target's artifact.
#[must_use]
pub fn chapter_program(messages: &str) -> Option<PathBuf> {
    messages
        .lines()
        .filter_map(|line| serde_json::from_str::<serde_json::Value>(line).ok())
        .filter(|m| m["reason"] == "compiler-artifact" && m["profile"]["test"] == false)
        .filter(|m| {
            m["target"]["kind"]
                .as_array()
                .is_some_and(|kinds| kinds.iter().any(|k| k == "bin"))
        })
        .find_map(|m| m["executable"].as_str().map(PathBuf::from))
}

/// The shipped scenes of the chapter at `folder` of the workspace at `root`, sorted: its
/// `scenes/*.toml`, none for a chapter without scene files.
///
/// # Errors
/// When the scenes' folder cannot be listed.
pub fn scenes(root: &Path, folder: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let dir = root.join(folder).join("scenes");
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut found = Vec::new();
    for entry in
        std::fs::read_dir(&dir).with_context(|| format!("cannot list {}", dir.display()))?
    {
        let path = entry
            .with_context(|| format!("cannot list {}", dir.display()))?
            .path();
        if path.extension().is_some_and(|e| e == "toml") {
            found.push(path.strip_prefix(root).unwrap_or(&path).to_path_buf());
        }
    }
    found.sort();
    Ok(found)
}

/// Renders `scene` (relative to `copy`) with `program` into the linear image `out`, with the
/// environment variables `env`, under `limits`. Returns why not, when it did not.
///
/// # Errors
/// When the program cannot be started.
pub fn render(
    program: &Path,
    copy: &Path,
    scene: &Path,
    out: &Path,
    env: &[(&str, &str)],
    limits: TestLimits,
) -> anyhow::Result<Option<String>> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get() as u64);
    let script = format!(
        "ulimit -v {}; ulimit -t {}; exec \"$0\" render \"$1\" --width {WIDTH} --height {HEIGHT} \
         --spp {SPP} --seed {SEED} --quiet --out \"$2\"",
        limits.memory_gib * 1024 * 1024,
        limits.seconds * cores
    );
    let mut command = Command::new("sh");
    command
        .args(["-c", &script])
        .arg(program)
        .arg(copy.join(scene))
        .arg(out)
        .current_dir(copy)
        .env("RUST_BACKTRACE", "0")
        .envs(env.iter().copied());
    let stop = Instant::now() + Duration::from_secs(limits.seconds);
    let (status, said) =
        run_until(command, stop).with_context(|| format!("cannot run {}", program.display()))?;
    Ok(match status {
        None => Some(format!("did not finish within {} s", limits.seconds)),
        Some(status) if status.success() => None,
        Some(status) => {
            // A panic's message is the line after its place; an error's is its first line.
            let mut lines = said.lines().filter(|l| !l.trim().is_empty());
            let first = lines.next().unwrap_or("");
            let message = if first.contains("panicked at") {
                format!("panicked: {}", lines.next().unwrap_or(""))
            } else {
                first.to_owned()
            };
            Some(format!("ended with {status}: {message}"))
        }
    })
}

/// The RMSE of `theirs` against `reference` over every pixel and channel, and the error map
/// written to `map` (a PNG).
///
/// # Errors
/// When the images differ in size or the map cannot be written.
pub fn compare(reference: &LinearImage, theirs: &LinearImage, map: &Path) -> anyhow::Result<f64> {
    let size = |i: &LinearImage| (i.width(), i.height());
    if size(reference) != size(theirs) {
        anyhow::bail!(
            "the render is {:?} pixels, the reference's {:?}",
            size(theirs),
            size(reference)
        );
    }
    let pixels = f64::from(reference.width()) * f64::from(reference.height());
    let rmse = (theirs.squared_error(reference) / pixels).sqrt();
    let mean = reference
        .pixels()
        .iter()
        .map(|p| f64::from(p.x + p.y + p.z) / 3.0)
        .sum::<f64>()
        / pixels;
    let white = if mean > 0.0 && mean.is_finite() {
        mean
    } else {
        1.0
    };
    let mut error = LinearImage::new(reference.width(), reference.height());
    for y in 0..reference.height() {
        for x in 0..reference.width() {
            let delta = (theirs.get(x, y) - reference.get(x, y)).abs();
            let grey = f64::from(delta.x + delta.y + delta.z) / 3.0 / white;
            // NaN (a pixel only one of them has finite) shows as white.
            let grey = if grey.is_nan() {
                1.0
            } else {
                grey.clamp(0.0, 1.0)
            } as f32;
            error.set(x, y, Vec3::splat(grey));
        }
    }
    error
        .write(map)
        .with_context(|| format!("cannot write {}", map.display()))?;
    Ok(rmse)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(values: &[f32]) -> LinearImage {
        let mut image = LinearImage::new(values.len() as u32, 1);
        for (x, v) in values.iter().enumerate() {
            image.set(x as u32, 0, Vec3::splat(*v));
        }
        image
    }

    #[test]
    fn the_rmse_is_over_every_pixel_and_the_map_is_white_at_the_reference_mean() {
        let dir = tempfile::tempdir().unwrap();
        let map = dir.path().join("error.png");
        let reference = image(&[0.5, 0.5, 0.5, 0.5]);
        assert_eq!(compare(&reference, &reference, &map).unwrap(), 0.0);
        // One pixel of four off by 0.5 in every channel: RMSE √(0.25 / 4) = 0.25.
        let theirs = image(&[0.5, 1.0, 0.5, 0.5]);
        assert!((compare(&reference, &theirs, &map).unwrap() - 0.25).abs() < 1e-12);
        assert!(map.is_file());
        let wrong_size = LinearImage::new(2, 2);
        let error = compare(&reference, &wrong_size, &map)
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("the render is (2, 2) pixels, the reference's (4, 1)"),
            "{error}"
        );
    }

    #[test]
    fn the_chapter_s_program_is_its_binary_artifact() {
        let messages = r#"{"reason":"compiler-artifact","profile":{"test":true},"target":{"kind":["bin"]},"executable":"/t/deps/ch04-x"}
{"reason":"compiler-artifact","profile":{"test":false},"target":{"kind":["lib"]},"executable":null}
{"reason":"compiler-artifact","profile":{"test":false},"target":{"kind":["bin"]},"executable":"/t/debug/ch04"}"#;
        assert_eq!(
            chapter_program(messages),
            Some(PathBuf::from("/t/debug/ch04"))
        );
    }
}
