//! The lights of a chapter 08 scene: chapter 03's points and the area lights, in one enum
//! dispatched by `match`.

use drt_common::light::{Light, LightSample, PointLight};
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::area_light::AreaLight;

/// A point light or an area light.
#[derive(Debug, Clone, PartialEq)]
pub enum SceneLight {
    /// Chapter 03's point light: hard shadows.
    Point(PointLight),
    /// An area light: soft shadows.
    Area(AreaLight),
}

impl Light for SceneLight {
    fn sample_count(&self) -> u32 {
        match self {
            Self::Point(l) => l.sample_count(),
            Self::Area(l) => l.sample_count(),
        }
    }

    fn sample_incident(&self, point: Vec3, samples: &mut SampleStream<'_>) -> Option<LightSample> {
        match self {
            Self::Point(l) => l.sample_incident(point, samples),
            Self::Area(l) => l.sample_incident(point, samples),
        }
    }
}

impl From<PointLight> for SceneLight {
    fn from(light: PointLight) -> Self {
        Self::Point(light)
    }
}
