//! The chapter's figures, with fixed names:
//!
//! - `cornell-box.png`: the shipped Cornell box, direct lighting.
//! - `penumbrae.png`: a ball over a floor under a small square light (left: a sharp penumbra)
//!   and a large one of the same power (right: a wide one).
//! - `capstone.png`: the whole lecture in one scene: depth of field, motion blur, glass, fuzzy
//!   surfaces and area lights.

use std::path::{Path, PathBuf};

use ch03_antialiasing::gallery::side_by_side;
use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use glam::{UVec2, Vec3};

use crate::scenes::{CORNELL_SCENE, CORNELL_SCENE_PATH};
use drt_common::scene::describe::{Colour, Coordinates};
use drt_common::scene::{Scene, SceneDescription, SceneFormat};

use crate::AreaLights;
use crate::light_description::AreaLightDescription;
pub use crate::scenes::{CAPSTONE_SCENE, CAPSTONE_SCENE_PATH};
use drt_common::scene::ShapeDescription;

/// The file names of the figures, in the order they are written.
pub const FIGURES: [&str; 3] = ["cornell-box.png", "penumbrae.png", "capstone.png"];

/// A ball over a floor under a square light of side 1 and radiance 10 at height 3.
const PENUMBRA_SCENE: &str = r#"
[camera]
origin = [0.0, 2.0, 5.0]
focal = [0.0, -1.4, -5.0]
up = [0.0, 1.0, 0.0]
fov = 45.0

[film]
width = 240
height = 180
spp = 64
pattern = "stratified"
filter = "mitchell"
seed = 3

[sampler]
dimensions = "sobol"

[materials.floor]
type = "lambertian"
albedo = [0.75, 0.75, 0.75]

[materials.ball]
type = "lambertian"
albedo = [0.8, 0.3, 0.2]

[[shapes]]
type = "plane"
point = [0.0, 0.0, 0.0]
normal = [0.0, 1.0, 0.0]
material = "floor"

[[shapes]]
type = "sphere"
centre = [0.0, 0.7, 0.0]
radius = 0.7
material = "ball"

[[lights]]
type = "parallelogram"
p0 = [-0.5, 3.0, -0.5]
p1 = [0.5, 3.0, -0.5]
p2 = [-0.5, 3.0, 0.5]
radiance = [10.0, 10.0, 10.0]
"#;

/// The penumbra scene under a square light of side `side` and the power of a side-1 light of
/// radiance 10.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn penumbra_scene(side: f32) -> anyhow::Result<Scene<AreaLights>> {
    let file = Path::new("penumbra.toml");
    let mut description = AreaLights::parse_description(file, PENUMBRA_SCENE)?;
    with_light_side(&mut description, side)?;
    Ok(Scene::build(description, file)?)
}

/// The penumbra scene's description as written: a square light of side 1.
///
/// # Errors
/// When the scene is refused (a bug here).
pub fn penumbra_description() -> anyhow::Result<SceneDescription<AreaLights>> {
    Ok(AreaLights::parse_description(
        Path::new("penumbra.toml"),
        PENUMBRA_SCENE,
    )?)
}

/// `description`'s square lights at height 3 resized to side `side` about their centre, their
/// radiance scaled to keep their power.
///
/// # Errors
/// When a corner or the radiance is out of range.
pub fn with_light_side(
    description: &mut SceneDescription<AreaLights>,
    side: f32,
) -> anyhow::Result<()> {
    let half = side / 2.0;
    for light in &mut description.lights {
        if let Some(AreaLightDescription {
            shape: ShapeDescription::Parallelogram { p0, p1, p2 },
            radiance,
            ..
        }) = light.get_mut()
        {
            let corner = |x, z| Coordinates::new(Vec3::new(x, 3.0, z)).map_err(anyhow::Error::msg);
            (*p0, *p1, *p2) = (
                corner(-half, -half)?,
                corner(half, -half)?,
                corner(-half, half)?,
            );
            *radiance = Colour::grey(10.0 / (side * side)).map_err(anyhow::Error::msg)?;
        }
    }
    Ok(())
}

fn render(scene: &Scene<AreaLights>, size: UVec2, spp: u32) -> anyhow::Result<LinearImage> {
    let overrides = RenderOverrides {
        spp: Some(spp),
        seed: None,
        resolution: Some(size),
        threads: None,
    };
    scene.render(&overrides, &Progress::hidden())
}

/// Writes every figure of [`FIGURES`] into `dir` (which exists), one progress step each.
///
/// # Errors
/// When a render is refused or a file cannot be written.
pub fn write_figures(dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
    let paths: Vec<PathBuf> = FIGURES.iter().map(|name| dir.join(name)).collect();
    let cornell = AreaLights::parse(Path::new(CORNELL_SCENE_PATH), CORNELL_SCENE)?;
    render(&cornell, UVec2::splat(256), 64)?.write(&paths[0])?;
    progress.step();
    let size = UVec2::new(240, 180);
    let small = render(&penumbra_scene(0.2)?, size, 64)?;
    let large = render(&penumbra_scene(2.0)?, size, 64)?;
    side_by_side(&[small, large], &["light side 0.2", "light side 2"], 4).write(&paths[1])?;
    progress.step();
    let capstone = AreaLights::parse(Path::new(CAPSTONE_SCENE_PATH), CAPSTONE_SCENE)?;
    render(&capstone, UVec2::new(480, 270), 64)?.write(&paths[2])?;
    progress.step();
    Ok(paths)
}
