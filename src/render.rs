//! `drt render SCENE.toml`: a scene file rendered into a PNG or EXR image.
//!
//! It reads the newest chapter's scene format (chapter 04's, for now: chapter 03's with a lens and
//! a sampler; see the book's appendix on the scene format). The same file, overrides and seed give a bit-identical image on any
//! number of threads; the image is written atomically, so a failed render leaves no file.

use std::path::{Path, PathBuf};

use anyhow::Context;
use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::scene_file::{load_scene, render_scene};
use clap::Parser;
use drt_common::cli::{Progress, ensure_folder};
use drt_common::glam::UVec2;
use drt_common::output::LinearImage;

/// Render a scene file (in the newest chapter's format, chapter 04's for now) into an image.
#[derive(Debug, Parser)]
pub struct Args {
    /// The scene file (TOML): camera, lens, film, sampler, materials, shapes, lights, background.
    scene: PathBuf,
    /// Samples per pixel instead of the film's (a square for the stratified pattern).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    spp: Option<u32>,
    /// The seed of the pixels' streams instead of the film's.
    #[arg(long)]
    seed: Option<u64>,
    /// The image width in pixels instead of the film's (with --height).
    #[arg(long, requires = "height", value_parser = clap::value_parser!(u32).range(1..))]
    width: Option<u32>,
    /// The image height in pixels instead of the film's (with --width).
    #[arg(long, requires = "width", value_parser = clap::value_parser!(u32).range(1..))]
    height: Option<u32>,
    /// The output image, `.png` (sRGB) or `.exr` (linear); `out/<scene file stem>.png` when
    /// absent. Its folder must exist; it is checked before the render.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Show no progress bar.
    #[arg(long)]
    quiet: bool,
}

/// The default output of `scene`: `out/<stem>.png`, with `out/` created.
fn default_output(scene: &Path) -> anyhow::Result<PathBuf> {
    let stem = scene
        .file_stem()
        .with_context(|| format!("{} names no file", scene.display()))?;
    let folder = PathBuf::from("out");
    ensure_folder(&folder)?;
    Ok(folder.join(stem).with_extension("png"))
}

/// Renders the scene of `args` and writes its image.
///
/// Everything that could refuse is checked before the render starts: the scene, the overrides
/// against the limits on work, and the output (its name, its folder, that the folder takes new
/// files).
pub fn run(args: Args) -> anyhow::Result<()> {
    let out = match args.out {
        Some(out) => out,
        None => default_output(&args.scene)?,
    };
    LinearImage::check_output(&out)?;
    let scene = load_scene(&args.scene)?;
    let overrides = RenderOverrides {
        spp: args.spp,
        seed: args.seed,
        resolution: args.width.zip(args.height).map(|(w, h)| UVec2::new(w, h)),
        threads: None,
    };
    let progress = Progress::new(0, "render", args.quiet);
    let image = render_scene(&scene, &overrides, &progress)
        .with_context(|| format!("cannot render {}", args.scene.display()))?;
    progress.finish();
    image
        .write(&out)
        .with_context(|| format!("cannot save the render to {}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}
