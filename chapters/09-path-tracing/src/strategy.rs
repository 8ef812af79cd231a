//! The ways of path tracing the Cornell box that the experiment compares and the reference is
//! rendered with, each the shipped box changed as a value.

use std::path::Path;

use ch03_antialiasing::pattern::PatternName;
use ch03_antialiasing::scene_file::FilmDescription;
use ch04_depth_of_field::scene_file::SamplerDescription;
use ch06_refraction::integrator::Termination;
use ch07_fuzzy::scene_file::TracingDescription;
use drt_common::sampler::Dimensions;
use drt_common::scene::{Scene, SceneFormat};

use crate::PathTracing;
use crate::estimator::Estimator;
use crate::scene_file::PathDescription;
use crate::scenes::{CORNELL_SCENE, CORNELL_SCENE_PATH};

/// A way to path trace the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Strategy {
    /// Which strategies find the light arriving straight from the light.
    pub estimator: Estimator,
    /// How the dimensions after the pixel's are drawn, each bounce's its own.
    pub dimensions: Dimensions,
    /// The depth roulette starts at; `None` for the depth cap alone.
    pub roulette_depth: Option<u32>,
    /// How the pixels' positions are drawn.
    pub pattern: PatternName,
    /// The most samples a pixel may take, as a multiple of the count, where two pilots find the
    /// image noisiest (chapter 03's refinement); `None` for the same count in every pixel.
    pub refine: Option<u32>,
}

/// The refined strategy's most samples per pixel, as a multiple of the count.
pub const REFINE: u32 = 16;

/// The box's own depth of roulette: the fifth vertex (Mitsuba's `rr_depth = 5`).
pub const ROULETTE_DEPTH: u32 = 4;

impl Strategy {
    /// The box as shipped: MIS, Sobol′ dimensions, roulette from its fifth vertex.
    #[must_use]
    pub fn shipped() -> Self {
        Self {
            estimator: Estimator::Mis,
            dimensions: Dimensions::Sobol,
            roulette_depth: Some(ROULETTE_DEPTH),
            pattern: PatternName::Stratified,
            refine: None,
        }
    }

    /// The compared: the three estimators; MIS with independent dimensions; MIS with roulette
    /// from the first vertex, the third, and not at all; and MIS with Sobol′ pixels, as they are
    /// and refined (which needs a pattern that extends past its count).
    #[must_use]
    pub fn all() -> Vec<Self> {
        let shipped = Self::shipped();
        let mut all: Vec<Self> = Estimator::ALL
            .map(|estimator| Self {
                estimator,
                ..shipped
            })
            .into();
        all.push(Self {
            dimensions: Dimensions::Independent,
            ..shipped
        });
        for roulette_depth in [Some(0), Some(2), None] {
            all.push(Self {
                roulette_depth,
                ..shipped
            });
        }
        for refine in [None, Some(REFINE)] {
            all.push(Self {
                pattern: PatternName::Sobol,
                refine,
                ..shipped
            });
        }
        all
    }

    /// Its name in the report: the estimator, the dimensions, the roulette, the pixels when they
    /// are not stratified, the refinement.
    #[must_use]
    pub fn name(self) -> String {
        let roulette = match self.roulette_depth {
            Some(depth) => format!("roulette from {depth}"),
            None => "no roulette".to_owned(),
        };
        let name = format!(
            "{} + {} + {roulette}",
            self.estimator,
            self.dimensions.name()
        );
        let name = match self.pattern {
            PatternName::Stratified => name,
            pattern => format!("{name} + {} pixels", pattern.name()),
        };
        match self.refine {
            None => name,
            Some(most) => format!("{name} refined to {most}×"),
        }
    }

    /// The box path traced this way.
    ///
    /// # Errors
    /// When the scene is refused (a bug here).
    pub fn scene(self) -> anyhow::Result<Scene<PathTracing>> {
        let file = Path::new(CORNELL_SCENE_PATH);
        let mut description = PathTracing::parse_description(file, CORNELL_SCENE)?;
        let film = description.required::<FilmDescription>().clone();
        description.tables.set(FilmDescription {
            pattern: self.pattern,
            refine: self.refine,
            ..film
        });
        description.tables.set(SamplerDescription {
            dimensions: self.dimensions,
        });
        let mut tracing = description
            .table::<TracingDescription>()
            .copied()
            .unwrap_or_default();
        tracing.glass.termination = match self.roulette_depth {
            Some(_) => Termination::Roulette,
            None => Termination::Depth,
        };
        description.tables.set(tracing);
        description.tables.set(PathDescription {
            estimator: self.estimator,
            roulette_depth: self.roulette_depth.unwrap_or(0),
        });
        Ok(Scene::build(description, file)?)
    }
}
