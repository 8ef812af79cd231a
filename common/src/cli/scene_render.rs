//! `render SCENE.toml`: the command of every chapter that reads scene files, and of `drt render`
//! with the newest chapter's format. A chapter names its format ([`SceneFormat`]); the command
//! checks the output, loads, renders with the overrides and writes the image atomically, so a
//! failed render leaves no file.

use std::path::{Path, PathBuf};

use anyhow::Context;
use glam::UVec2;

use super::{Progress, ensure_folder};
use crate::output::LinearImage;
use crate::render::RenderOverrides;
use crate::scene::SceneFormat;

/// Render a scene file into an image.
#[derive(Debug, clap::Args)]
pub struct SceneRenderArgs {
    /// The scene file (TOML).
    pub scene: PathBuf,
    /// Samples per pixel instead of the film's (a square for the stratified pattern).
    #[arg(long, value_parser = clap::value_parser!(u32).range(1..))]
    pub spp: Option<u32>,
    /// The seed of the pixels' streams instead of the film's.
    #[arg(long)]
    pub seed: Option<u64>,
    /// The image width in pixels instead of the film's (with --height).
    #[arg(long, requires = "height", value_parser = clap::value_parser!(u32).range(1..))]
    pub width: Option<u32>,
    /// The image height in pixels instead of the film's (with --width).
    #[arg(long, requires = "width", value_parser = clap::value_parser!(u32).range(1..))]
    pub height: Option<u32>,
    /// The output image, `.png` (sRGB) or `.exr` (linear); `out/<scene file stem>.png` when
    /// absent. Its folder must exist; it is checked before the render.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Show no progress bar.
    #[arg(long)]
    pub quiet: bool,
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

/// Renders the scene of `args` in format `F` and writes its image.
///
/// Everything that could refuse is checked before the render starts: the output (its name, its
/// folder, that the folder takes new files), the scene, and the overrides against the limits on
/// work.
///
/// # Errors
/// When the output cannot be written, the scene is refused, or an override is.
pub fn render_scene_file<F: SceneFormat>(args: SceneRenderArgs) -> anyhow::Result<()> {
    let out = match args.out {
        Some(out) => out,
        None => default_output(&args.scene)?,
    };
    LinearImage::check_output(&out)?;
    let scene = F::load(&args.scene)?;
    let overrides = RenderOverrides {
        spp: args.spp,
        seed: args.seed,
        resolution: args.width.zip(args.height).map(|(w, h)| UVec2::new(w, h)),
        threads: None,
    };
    let progress = Progress::new(0, "render", args.quiet);
    let image = scene
        .render(&overrides, &progress)
        .with_context(|| format!("cannot render {}", args.scene.display()))?;
    progress.finish();
    image
        .write(&out)
        .with_context(|| format!("cannot save the render to {}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}
