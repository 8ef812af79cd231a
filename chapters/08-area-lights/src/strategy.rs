//! The ways the Cornell box's pixels and light points are drawn that the experiment compares and
//! the reference is rendered with, each the shipped box changed as a value.

use std::path::Path;

use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene_file::FilmDescription;
use ch04_depth_of_field::scene_file::SamplerDescription;
use drt_common::sampler::Dimensions;
use drt_common::scene::{Scene, SceneFormat};

use crate::AreaLights;
use crate::light_description::AreaLightDescription;
use crate::scenes::{CORNELL_SCENE, CORNELL_SCENE_PATH};

/// A way to draw the pixels' positions and the light's points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Strategy {
    /// How the pixels' positions are drawn.
    pub pattern: PatternName,
    /// How the dimensions after the pixel's are drawn.
    pub dimensions: Dimensions,
    /// Light samples per shading point.
    pub light_samples: u32,
    /// The most samples a pixel may take, as a multiple of the count, where two pilots find the
    /// image noisiest (chapter 03's refinement); `None` for the same count in every pixel.
    pub refine: Option<u32>,
}

/// The refined strategy's most samples per pixel, as a multiple of the count.
pub const REFINE: u32 = 16;

impl Strategy {
    /// The ten compared: stratified pixels under each way of drawing the light, one or four
    /// light samples per pixel sample; then everything independent, Halton or Sobol′ pixels
    /// with Sobol′ light points, and the last refined.
    #[must_use]
    pub fn all() -> Vec<Self> {
        let mut all = Vec::new();
        for light_samples in [1, 4] {
            for dimensions in [
                Dimensions::Independent,
                Dimensions::Stratified,
                Dimensions::Sobol,
            ] {
                all.push(Self {
                    pattern: PatternName::Stratified,
                    dimensions,
                    light_samples,
                    refine: None,
                });
            }
        }
        for (pattern, dimensions, refine) in [
            (PatternName::Uniform, Dimensions::Independent, None),
            (PatternName::Halton, Dimensions::Sobol, None),
            (PatternName::Sobol, Dimensions::Sobol, None),
            (PatternName::Sobol, Dimensions::Sobol, Some(REFINE)),
        ] {
            all.push(Self {
                pattern,
                dimensions,
                light_samples: 1,
                refine,
            });
        }
        all
    }

    /// Its name in the report: the light's part, the pixels' when they are not stratified, and
    /// the refinement's most.
    #[must_use]
    pub fn name(self) -> String {
        let light = format!("{} × {}", self.light_samples, self.dimensions.name());
        let sampled = match self.pattern {
            PatternName::Stratified => light,
            pattern => format!("{light} + {} pixels", pattern.name()),
        };
        match self.refine {
            None => sampled,
            Some(most) => format!("{sampled} refined to {most}×"),
        }
    }

    /// The Cornell box drawn this way.
    ///
    /// # Errors
    /// When the scene is refused (a bug here).
    pub fn scene(self) -> anyhow::Result<Scene<AreaLights>> {
        let file = Path::new(CORNELL_SCENE_PATH);
        let mut description = AreaLights::parse_description(file, CORNELL_SCENE)?;
        let film = description.required::<FilmDescription>().clone();
        description.tables.set(FilmDescription {
            pattern: self.pattern,
            refine: self.refine,
            ..film
        });
        description.tables.set(SamplerDescription {
            dimensions: self.dimensions,
        });
        for light in &mut description.lights {
            if let Some(area) = light.get_mut::<AreaLightDescription>() {
                area.samples = self.light_samples;
            }
        }
        Ok(Scene::build(description, file)?)
    }
}
