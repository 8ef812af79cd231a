//! The chapter's figures, with fixed names:
//!
//! - `aperture-sweep.png`: the shipped `focus.toml` scene, left to right through apertures of
//!   radius 0 (the pinhole), 0.04, 0.12 and 0.36: the third sphere stays sharp, the others blur
//!   more as the aperture opens.
//! - `focus-pull.png`: the same scene at aperture 0.12 with the focal plane pulled from the
//!   nearest sphere to the middle one to the farthest.
//! - `bokeh.png`: small bright lamps far behind the focal plane through a wide aperture: with
//!   the naive disc map (a bright core: its lens points crowd the centre) and with the
//!   concentric map (even discs).
//! - `correlated-strata.png`: the blurred near spheres at 4 samples per pixel, magnified 3×, with
//!   stratified pixel offsets and lens points stratified in the same order (stratum `i` of the
//!   pixel with stratum `i` of the lens) and with the lens strata shuffled per pixel.

use drt_common::integrator::Whitted;
use std::path::{Path, PathBuf};

use ch03_antialiasing::gallery::{magnified_crop, side_by_side};
use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::pinhole::Pinhole;
use ch03_antialiasing::scene_file::{
    CameraDescription, FilmDescription, RenderOverrides, render_world,
};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::sampler::Dimensions;
use glam::{UVec2, Vec3};

use crate::lens::LensSampler;
use drt_common::scene::{Scene, SceneFormat};

use crate::DepthOfField;
use crate::thin_lens::ThinLens;

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 4] = [
    "aperture-sweep.png",
    "focus-pull.png",
    "bokeh.png",
    "correlated-strata.png",
];

/// The seed of every figure's render.
const SEED: u64 = 3;

/// The size of a panel.
const PANEL: UVec2 = UVec2::new(240, 160);

/// The shipped scene of the row of spheres.
pub const FOCUS_SCENE: &str = include_str!("../scenes/focus.toml");

/// The shipped scene of lamps far behind the focal plane.
pub const BOKEH_SCENE: &str = include_str!("../scenes/bokeh.toml");

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a render is refused or a file cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    let scene = DepthOfField::parse(Path::new("scenes/focus.toml"), FOCUS_SCENE)?;
    aperture_sweep(&scene)?.write(&paths[0])?;
    progress.step();
    focus_pull(&scene)?.write(&paths[1])?;
    progress.step();
    bokeh()?.write(&paths[2])?;
    progress.step();
    correlated_strata(&scene)?.write(&paths[3])?;
    progress.step();
    Ok(paths)
}

/// How one panel is rendered.
#[derive(Debug, Clone, Copy)]
struct Panel {
    aperture: f32,
    /// The distance of the focal plane; the camera's focal length when `None`.
    focus: Option<f32>,
    sampler: LensSampler,
    dimensions: Dimensions,
    spp: u32,
}

impl Panel {
    fn new(aperture: f32, spp: u32) -> Self {
        Self {
            aperture,
            focus: None,
            sampler: LensSampler::Concentric,
            dimensions: Dimensions::Stratified,
            spp,
        }
    }
}

/// `scene` rendered as `panel` says, at [`PANEL`] pixels.
fn render_panel(scene: &Scene<DepthOfField>, panel: Panel) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(panel.spp),
        seed: Some(SEED),
        resolution: Some(PANEL),
        threads: None,
    };
    let tables = &scene.description.tables;
    let fov = tables.required::<CameraDescription>().fov;
    let lens = |pinhole: Pinhole| {
        let pinhole = match panel.focus {
            // The same view with the focal plane elsewhere: only the focal vector's length moves.
            Some(distance) => Pinhole::new(
                pinhole.origin(),
                pinhole.focal().normalize() * distance,
                -pinhole.s_y(),
                fov,
                pinhole.resolution(),
            )?,
            None => pinhole,
        };
        Ok(ThinLens::new(pinhole, panel.aperture, panel.sampler)?)
    };
    render_world(
        tables,
        &overrides,
        panel.dimensions,
        lens,
        &Whitted(&scene.world),
        &Progress::hidden(),
    )
}

fn aperture_sweep(scene: &Scene<DepthOfField>) -> anyhow::Result<LinearImage> {
    let apertures = [0.0, 0.04, 0.12, 0.36];
    let panels = apertures
        .map(|aperture| render_panel(scene, Panel::new(aperture, 64)))
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    let labels = apertures.map(|r| format!("r = {r}"));
    Ok(side_by_side(&panels, &labels, 6))
}

fn focus_pull(scene: &Scene<DepthOfField>) -> anyhow::Result<LinearImage> {
    let camera = scene.description.required::<CameraDescription>();
    let origin = camera.origin.vec3();
    let axis = camera.focal.vec3().normalize();
    // The depths of the nearest, the middle and the farthest sphere along the view axis.
    let depths = [
        Vec3::new(-1.5, 0.5, 3.5),
        Vec3::new(0.2, 0.5, 0.0),
        Vec3::new(1.9, 0.5, -6.0),
    ]
    .map(|centre| (centre - origin).dot(axis));
    let panels = depths
        .map(|depth| {
            let panel = Panel {
                focus: Some(depth),
                ..Panel::new(0.12, 64)
            };
            render_panel(scene, panel)
        })
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    let labels = depths.map(|depth| format!("focus at {depth:.1}"));
    Ok(side_by_side(&panels, &labels, 6))
}

/// Small bright lamps 24 units away, the focal plane at 4, through an aperture of radius 0.2,
/// by the naive and the concentric disc map.
fn bokeh() -> anyhow::Result<LinearImage> {
    let scene = DepthOfField::parse(Path::new("scenes/bokeh.toml"), BOKEH_SCENE)?;
    let panels = [LensSampler::Naive, LensSampler::Concentric]
        .map(|sampler| {
            let panel = Panel {
                sampler,
                ..Panel::new(0.2, 256)
            };
            render_panel(&scene, panel)
        })
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(side_by_side(
        &panels,
        &["naive disc map", "concentric map"],
        6,
    ))
}

fn correlated_strata(scene: &Scene<DepthOfField>) -> anyhow::Result<LinearImage> {
    debug_assert_eq!(
        scene.description.required::<FilmDescription>().pattern,
        PatternName::Stratified
    );
    // The blurred near spheres, magnified 3×: at 4 samples per pixel a 2 × 2 grid of pixel
    // strata meets a 2 × 2 grid of lens strata.
    let panels = [Dimensions::Correlated, Dimensions::Stratified]
        .map(|dimensions| {
            let panel = Panel {
                dimensions,
                ..Panel::new(0.36, 4)
            };
            let image = render_panel(scene, panel)?;
            Ok(magnified_crop(&image, UVec2::new(40, 80), 80, 3))
        })
        .into_iter()
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(side_by_side(
        &panels,
        &["lens strata paired", "lens strata shuffled"],
        6,
    ))
}
