//! Chapter 03's scene files: a pinhole `[camera]`, a `[film]` (size, samples per pixel, pattern,
//! filter, seed), and the sections `drt-common` describes: `[materials.NAME]`, `[[shapes]]`,
//! `[[lights]]`, `[background]`, rendered by the Whitted integrator (Whitted 1980) through the
//! chapter's pattern, filter and film.
//!
//! The chapter's format, [`AntiAliasing`] as a [`SceneFormat`], is the first: every later
//! chapter's starts from its tables. Every table denies unknown keys; loading builds everything
//! it can before the render (camera, pattern, shapes, meshes, materials, lights), so a bad file
//! fails at once with its file, line and column, never half-way through an image.

use std::path::Path;

use drt_common::camera::Camera;
use drt_common::cli::Progress;
use drt_common::integrator::Whitted;
use drt_common::light::PointLight;
use drt_common::limits::{MIN_RELATIVE_SIZE, check_depth, check_resolution, check_samples, number};
use drt_common::material::WhittedMaterial;
use drt_common::output::LinearImage;
pub use drt_common::render::RenderOverrides;
use drt_common::render::{Film, Integrator, PixelPattern, RenderSettings, RenderStats, render};
use drt_common::sampler::{Dimensions, Sampler};
use drt_common::scene::describe::{Coordinates, Direction};
use drt_common::scene::{
    DescriptionError, Keys, MaterialTable, PointLightDescription, ReadError, Scene,
    SceneDescription, SceneFormat, Table, Tables, WhittedMaterials, build_geometry, build_lights,
};
use drt_common::world::World;
use glam::{UVec2, Vec2};

use crate::AntiAliasing;
use crate::film::FilteredFilm;
use crate::filter::{AnyFilter, FilterName, Gaussian};
use crate::pattern::PatternName;
use crate::pinhole::Pinhole;
use crate::refine::{self, Refined, RefinedFilm, SampleMap};
use drt_common::render::Filter;

/// The seed of a scene whose film names none and that is not given one.
pub const DEFAULT_SEED: u64 = 1;

/// The mirror bounces of a scene without an `[integrator]` table.
pub const DEFAULT_MAX_DEPTH: u32 = 5;

/// The lecture's pinhole camera as a scene file describes it (see [`Pinhole::new`]).
#[derive(Debug, Clone, PartialEq)]
pub struct CameraDescription {
    /// The point of view `o`.
    pub origin: Coordinates,
    /// The focal vector `f`: the view direction, its length the focal length.
    pub focal: Coordinates,
    /// The up-vector `u` (not parallel to `f`; normalised as read).
    pub up: Direction,
    /// The horizontal field of view in degrees, in (0, 180).
    pub fov: f32,
}

/// The film as a scene file describes it.
#[derive(Debug, Clone, PartialEq)]
pub struct FilmDescription {
    /// The width in pixels, at least 1 (at most `MAX_PIXELS` in all, see `drt_common::limits`).
    pub width: u32,
    /// The height in pixels, at least 1.
    pub height: u32,
    /// Samples per pixel, from 1 to `MAX_SPP` (a square for the stratified pattern).
    pub spp: u32,
    /// Where in each pixel the samples go, by its command-line name (`stratified`, …).
    pub pattern: PatternName,
    /// How samples are weighted into pixels, by its command-line name (`box`, `mitchell`, …).
    pub filter: FilterName,
    /// The Gaussian's standard deviation in pixels; its default when absent.
    pub filter_sigma: Option<f32>,
    /// The Gaussian's radius of truncation in pixels; its default when absent.
    pub filter_radius: Option<f32>,
    /// The seed of the pixels' streams; [`DEFAULT_SEED`] when absent.
    pub seed: Option<u64>,
    /// The most samples a pixel may take, as a multiple of `spp` (4, 16 or 64), spent where two
    /// pilots find the image noisiest (see [`crate::refine`]); every pixel takes `spp` when absent.
    pub refine: Option<u32>,
}

/// The multiples of `spp` that `refine` takes: powers of four, so that square counts stay square.
pub const REFINE_FACTORS: [u32; 3] = [4, 16, 64];

/// The widest filter radius a film takes, in pixels: every sample is splatted into
/// `(2·radius)²` pixels.
pub const MAX_FILTER_RADIUS: f32 = 8.0;

impl FilmDescription {
    /// `refine`, checked against the pattern and the limits on work at `spp` samples per pixel.
    ///
    /// # Errors
    /// The message, for a factor not in [`REFINE_FACTORS`], a pattern that does not extend past
    /// its count (the centre, the stratified grid), or a count beyond the limits when every
    /// pixel takes the most.
    pub fn refine(&self, resolution: UVec2, spp: u32) -> Result<Option<u32>, String> {
        let Some(most) = self.refine else {
            return Ok(None);
        };
        if !REFINE_FACTORS.contains(&most) {
            return Err(format!(
                "refine, the most samples a pixel may take as a multiple of spp, must be 4, 16 \
                 or 64, not {most}"
            ));
        }
        if matches!(self.pattern, PatternName::Center | PatternName::Stratified) {
            return Err(format!(
                "refine needs a pattern that extends past its count (uniform, halton or sobol), \
                 not {}",
                self.pattern
            ));
        }
        check_samples(resolution, spp.saturating_mul(most)).map_err(|e| e.to_string())?;
        Ok(Some(most))
    }

    /// The film's filter: its name's default, or a Gaussian of the parameters given.
    ///
    /// # Errors
    /// The key at fault and why, for parameters given to another filter than the Gaussian, or
    /// outside `0 < σ`, `0 < radius ≤` [`MAX_FILTER_RADIUS`].
    pub fn filter(&self) -> Result<AnyFilter, (&'static str, String)> {
        let (sigma, radius) = (self.filter_sigma, self.filter_radius);
        if sigma.is_none() && radius.is_none() {
            return Ok(self.filter.build());
        }
        let key = if sigma.is_some() {
            "filter_sigma"
        } else {
            "filter_radius"
        };
        if self.filter != FilterName::Gaussian {
            return Err((
                key,
                format!(
                    "only the gaussian filter takes {key}, not the {}",
                    self.filter
                ),
            ));
        }
        let default = Gaussian::default();
        let sigma = sigma.unwrap_or(default.sigma());
        let radius = radius.unwrap_or(default.radius().x);
        if !(sigma > 0.0 && sigma.is_finite()) {
            return Err((
                "filter_sigma",
                format!("filter_sigma, the Gaussian's σ, must be positive and finite, not {sigma}"),
            ));
        }
        if !(radius > 0.0 && radius <= MAX_FILTER_RADIUS) {
            return Err((
                "filter_radius",
                format!(
                    "filter_radius must be above 0 and at most {MAX_FILTER_RADIUS} pixels, not {radius}"
                ),
            ));
        }
        Ok(AnyFilter::Gaussian(Gaussian::new(
            Vec2::splat(radius),
            sigma,
        )))
    }
}

/// The integrator's settings as a scene file describes them.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegratorDescription {
    /// How many mirror bounces a path may take after the camera ray's hit, at most `MAX_DEPTH`.
    pub max_depth: u32,
}

impl Table for CameraDescription {
    const NAME: &'static str = "camera";
    const REQUIRED: bool = true;

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            origin: keys.required("origin")?,
            focal: keys.required("focal")?,
            up: keys.required("up")?,
            fov: keys.required("fov")?,
        })
    }
}

impl Table for FilmDescription {
    const NAME: &'static str = "film";
    const REQUIRED: bool = true;

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            width: keys.required("width")?,
            height: keys.required("height")?,
            spp: keys.required("spp")?,
            pattern: keys.required_by_name("pattern")?,
            filter: keys.required_by_name("filter")?,
            filter_sigma: keys.optional("filter_sigma")?,
            filter_radius: keys.optional("filter_radius")?,
            seed: keys.optional("seed")?,
            refine: keys.optional("refine")?,
        })
    }
}

impl Table for IntegratorDescription {
    const NAME: &'static str = "integrator";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            max_depth: keys.required("max_depth")?,
        })
    }
}

// ANCHOR: format
/// Chapter 03's scene files: `[camera]`, `[film]` and `[integrator]`, and the shared sections
/// with common's materials and point lights, rendered by the Whitted integrator.
impl SceneFormat for AntiAliasing {
    type Tables = (CameraDescription, FilmDescription, IntegratorDescription);
    type Material = WhittedMaterial;
    type Materials = WhittedMaterials;
    type Light = PointLight;
    type Lights = PointLightDescription;
    type World = World<Self>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        check_view(&description.tables)?;
        build_world(description, file)
    }

    fn render(
        scene: &Scene<Self>,
        overrides: &RenderOverrides,
        progress: &Progress,
    ) -> anyhow::Result<LinearImage> {
        let tables = &scene.description.tables;
        render_world(
            tables,
            overrides,
            Dimensions::Independent,
            Ok,
            &Whitted(&scene.world),
            progress,
        )
    }
}
// ANCHOR_END: format

/// The error of the `film`'s key `key`.
fn film_error(key: &'static str, message: String) -> DescriptionError {
    DescriptionError::of_table_key("film", key, message)
}

/// The camera of `description` for an image of `resolution`.
///
/// # Errors
/// When the pinhole's constructor refuses it.
pub fn pinhole(description: &CameraDescription, resolution: UVec2) -> anyhow::Result<Pinhole> {
    Ok(Pinhole::new(
        description.origin.vec3(),
        description.focal.vec3(),
        description.up.vec3(),
        description.fov,
        resolution,
    )?)
}

/// Checks `[camera]`, `[film]` and `[integrator]` beyond what reading them checked.
///
/// # Errors
/// [`DescriptionError`] for an empty film or one beyond the limits on work, a pattern that
/// refuses the samples per pixel, a filter or refinement the film refuses, a camera its
/// constructor refuses or whose focal length is below `MIN_RELATIVE_SIZE`, or a depth beyond
/// `MAX_DEPTH`.
pub fn check_view(tables: &Tables) -> Result<(), DescriptionError> {
    let film = tables.required::<FilmDescription>();
    for (key, value) in [("width", film.width), ("height", film.height)] {
        if value == 0 {
            return Err(film_error(
                key,
                format!("the {key} must be at least 1 pixel"),
            ));
        }
    }
    let resolution = film.resolution();
    check_resolution(resolution).map_err(|e| film_error("width", e.to_string()))?;
    check_samples(resolution, film.spp).map_err(|e| film_error("spp", e.to_string()))?;
    film.pattern
        .build(film.spp, DEFAULT_SEED)
        .map_err(|e| film_error("spp", e.to_string()))?;
    film.filter()
        .map_err(|(key, message)| film_error(key, message))?;
    film.refine(resolution, film.spp)
        .map_err(|message| film_error("refine", message))?;
    let camera: &CameraDescription = tables.required();
    pinhole(camera, resolution).map_err(|e| DescriptionError::of_table("camera", e.to_string()))?;
    check_focal_length(camera)?;
    check_depth(max_depth(tables))
        .map_err(|e| DescriptionError::of_table_key("integrator", "max_depth", e.to_string()))?;
    Ok(())
}

/// Checks that the camera's focal length is at least [`MIN_RELATIVE_SIZE`]: a pinhole's rays
/// do not depend on where it stands, and its screen axes then stay far above f32's denormals.
///
/// # Errors
/// [`DescriptionError`] at `camera.focal` for a shorter focal vector.
pub fn check_focal_length(camera: &CameraDescription) -> Result<(), DescriptionError> {
    let length = camera.focal.vec3().length();
    if length >= MIN_RELATIVE_SIZE {
        return Ok(());
    }
    let message = format!(
        "the focal length {} is too small: it must be at least {MIN_RELATIVE_SIZE:e}, so that \
         the screen's axes stay far from f32's denormals",
        number(length)
    );
    Err(DescriptionError::of_table_key("camera", "focal", message))
}

/// The mirror bounces a path may take: `[integrator] max_depth`, or [`DEFAULT_MAX_DEPTH`].
#[must_use]
pub fn max_depth(tables: &Tables) -> u32 {
    tables
        .get::<IntegratorDescription>()
        .map_or(DEFAULT_MAX_DEPTH, |i| i.max_depth)
}

/// Builds the world of `description`: its materials, shapes (meshes read from paths relative to
/// `file`), lights and background under the Whitted integrator.
///
/// # Errors
/// [`DescriptionError`] for any item of the shared sections that cannot be built.
pub fn build_world<F: SceneFormat>(
    description: &SceneDescription<F>,
    file: &Path,
) -> Result<World<F>, DescriptionError> {
    let materials = MaterialTable::build(&description.materials, file)?;
    let geometry = build_geometry(&description.shapes, &materials, file)?;
    let background = match &description.background {
        Some(b) => b.build()?,
        None => drt_common::light::Background::BLACK,
    };
    let lights = build_lights(&description.lights, file)?;
    World::new(
        geometry,
        materials.into_materials(),
        lights,
        background,
        max_depth(&description.tables),
    )
    .map_err(|e| DescriptionError::of_table("materials", e.to_string()))
}

impl FilmDescription {
    /// The film's size in pixels.
    #[must_use]
    pub fn resolution(&self) -> UVec2 {
        UVec2::new(self.width, self.height)
    }

    /// The image size after `overrides`.
    #[must_use]
    pub fn resolution_with(&self, overrides: &RenderOverrides) -> UVec2 {
        overrides.resolution.unwrap_or(self.resolution())
    }

    /// The seed after `overrides`.
    #[must_use]
    pub fn seed_with(&self, overrides: &RenderOverrides) -> u64 {
        overrides.seed.or(self.seed).unwrap_or(DEFAULT_SEED)
    }

    /// The samples per pixel after `overrides`.
    #[must_use]
    pub fn spp_with(&self, overrides: &RenderOverrides) -> u32 {
        overrides.spp.unwrap_or(self.spp)
    }
}

/// Renders `world` through the scene's film with `overrides`, through the camera that `camera`
/// builds from the scene's pinhole (at the size rendered), drawing the dimensions after the
/// pixel's with `dimensions`: how every chapter puts its camera in front of this chapter's film.
///
/// # Errors
/// When an override is refused, before anything is allocated: an empty image or one beyond the
/// limits on work, 0 samples per pixel or more than the limits allow (or a non-square count for
/// the stratified pattern), 0 threads; and when `camera` or the sampler refuses (stratified
/// dimensions need a square count).
pub fn render_world<C: Camera>(
    tables: &Tables,
    overrides: &RenderOverrides,
    dimensions: Dimensions,
    camera: impl FnOnce(Pinhole) -> anyhow::Result<C>,
    world: &impl Integrator,
    progress: &Progress,
) -> anyhow::Result<LinearImage> {
    let film = tables.required::<FilmDescription>();
    let resolution = film.resolution_with(overrides);
    let seed = film.seed_with(overrides);
    let spp = film.spp_with(overrides);
    check_resolution(resolution)?;
    check_samples(resolution, spp)?;
    let camera = camera(pinhole(tables.required(), resolution)?)?;
    let filter = film
        .filter()
        .map_err(|(_, message)| anyhow::anyhow!(message))?;
    let refine = film.refine(resolution, spp).map_err(anyhow::Error::msg)?;
    let renders = Renders {
        camera: &camera,
        world,
        threads: overrides.threads,
        progress,
    };
    let pattern = |spp, seed| film.pattern.build(spp, seed);
    let Some(most) = refine else {
        let sampler = Sampler::new(pattern(spp, seed)?, dimensions)?;
        let mut film = FilteredFilm::new(resolution, filter);
        renders.run(&sampler, &mut film, seed)?;
        return Ok(film.image());
    };
    // ANCHOR: refined_render
    let pilots = refine::pilot_seeds(seed).map(|pilot_seed| -> anyhow::Result<_> {
        let sampler = Sampler::new(pattern(refine::pilot_spp(spp), pilot_seed)?, dimensions)?;
        let mut film = FilteredFilm::new(resolution, filter);
        renders.run(&sampler, &mut film, pilot_seed)?;
        Ok(film.image())
    });
    let [a, b] = pilots;
    let map = SampleMap::from_pilots(&a?, &b?, refine::reach(&filter), most);
    let sampler = Sampler::new(Refined::new(pattern(spp, seed)?, &map), dimensions)?;
    let mut film = RefinedFilm::new(FilteredFilm::new(resolution, filter), &map);
    renders.run(&sampler, &mut film, seed)?;
    Ok(film.image())
    // ANCHOR_END: refined_render
}

/// What the renders of one scene share: a plain render's one, a refined render's pilots and
/// image.
struct Renders<'a, C, I> {
    camera: &'a C,
    world: &'a I,
    threads: Option<usize>,
    progress: &'a Progress,
}

impl<C: Camera, I: Integrator> Renders<'_, C, I> {
    /// One render into `film` with `seed`, an error if it dropped a sample (see [`finished`]).
    fn run<P: PixelPattern>(
        &self,
        sampler: &Sampler<P>,
        film: &mut impl Film,
        seed: u64,
    ) -> anyhow::Result<()> {
        let mut settings = RenderSettings::new(seed);
        if let Some(threads) = self.threads {
            settings = settings.with_threads(threads);
        }
        let stats = render(
            self.camera,
            sampler,
            film,
            self.world,
            &settings,
            self.progress,
        )?;
        finished(stats)
    }
}

/// `Ok` when the render dropped no sample for a non-finite radiance.
fn finished(stats: RenderStats) -> anyhow::Result<()> {
    anyhow::ensure!(
        stats.non_finite == 0,
        "{} of {} samples had a non-finite radiance",
        stats.non_finite,
        stats.samples
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::{RenderStats, finished};

    #[test]
    fn a_render_that_dropped_a_non_finite_sample_is_an_error_that_counts_them() {
        let stats = |non_finite| RenderStats {
            samples: 4096,
            non_finite,
            seconds: 0.5,
        };
        assert!(
            finished(stats(0)).is_ok(),
            "no dropped sample: expected Ok, got {:?}",
            finished(stats(0)).err()
        );
        let error = finished(stats(3)).expect_err("three dropped samples");
        assert_eq!(
            error.to_string(),
            "3 of 4096 samples had a non-finite radiance",
            "message for three dropped samples"
        );
    }
}
