//! Lights (`[[lights]] type = "point"`) and the background (`[background] radiance = …`).

use std::path::Path;

use serde::Deserialize;

use super::keys::{Kind, deserialize_kind};
use super::{Colour, Coordinates, DescriptionError, KeyPath, Refusal};
use crate::light::{Background, PointLight};

/// A light as a scene file describes it, tagged by `type`.
///
/// Read through a flat table of its keys, so that every key keeps its position in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(from = "LightFields")]
pub enum LightDescription {
    /// A point light: hard shadows, irradiance `I·cos θ / r²`.
    Point {
        /// Where it is.
        position: Coordinates,
        /// Its radiant intensity `I` per channel (power per steradian), non-negative.
        intensity: Colour,
    },
}

/// The `type` of a light.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LightKind {
    Point,
}

impl Kind for LightKind {
    const ITEM: &'static str = "light";
    const NAMES: &'static [(&'static str, Self)] = &[("point", Self::Point)];
}

/// Every key a light of any type may have: one type so far, so every key is required.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a light: a table with a `type` and its keys, written [[lights]]"
)]
struct LightFields {
    #[serde(rename = "type", deserialize_with = "deserialize_kind")]
    kind: LightKind,
    position: Coordinates,
    intensity: Colour,
}

impl From<LightFields> for LightDescription {
    fn from(f: LightFields) -> Self {
        match f.kind {
            LightKind::Point => Self::Point {
                position: f.position,
                intensity: f.intensity,
            },
        }
    }
}

/// A light as a scene file describes it: its `type` for messages, and what it builds.
pub trait BuildLight {
    /// The light it builds.
    type Light;

    /// The `type` as the file writes it.
    fn kind(&self) -> &'static str;

    /// The light; paths it names (a mesh) are relative to `scene_file`.
    ///
    /// # Errors
    /// The constructor's refusal as a message without the item's name, and the key at fault if
    /// one is.
    fn build(&self, scene_file: &Path) -> Result<Self::Light, Refusal>;
}

impl BuildLight for LightDescription {
    type Light = PointLight;

    fn kind(&self) -> &'static str {
        match self {
            Self::Point { .. } => LightKind::Point.name(),
        }
    }

    fn build(&self, _scene_file: &Path) -> Result<PointLight, Refusal> {
        match *self {
            Self::Point {
                position,
                intensity,
            } => PointLight::new(position.vec3(), intensity.vec3())
                .map_err(|e| (e.to_string(), None)),
        }
    }
}

/// Builds every light of `descriptions`, in order; paths are relative to `scene_file`.
///
/// # Errors
/// [`DescriptionError`] naming the first light (`lights[i] (point)`, and the key at fault if one
/// is) its constructor refuses.
pub fn build_lights<D: BuildLight>(
    descriptions: &[D],
    scene_file: &Path,
) -> Result<Vec<D::Light>, DescriptionError> {
    descriptions
        .iter()
        .enumerate()
        .map(|(i, description)| {
            description.build(scene_file).map_err(|refusal| {
                DescriptionError::refused(
                    KeyPath::item("lights", i),
                    Some(description.kind()),
                    refusal,
                )
            })
        })
        .collect()
}

/// The background as a scene file describes it: a constant radiance. A scene without a
/// `[background]` table has a black one.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, expecting = "the [background] table: radiance")]
pub struct BackgroundDescription {
    /// The radiance of every direction that leaves the scene, non-negative.
    pub radiance: Colour,
}

impl BackgroundDescription {
    /// The background.
    ///
    /// # Errors
    /// [`DescriptionError`] for a negative or non-finite radiance.
    pub fn build(&self) -> Result<Background, DescriptionError> {
        Background::constant(self.radiance.vec3())
            .map_err(|e| DescriptionError::of_table_key("background", "radiance", e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Scene {
        #[serde(default)]
        lights: Vec<LightDescription>,
        background: Option<BackgroundDescription>,
    }

    fn parse(text: &str) -> Result<Scene, String> {
        toml::from_str(text).map_err(|e| e.message().to_owned())
    }

    const LIGHT: &str = "[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\n";

    #[test]
    fn lights_build_in_order() {
        let scene = parse(&format!(
            "{LIGHT}intensity = [1, 2, 3]\n{LIGHT}intensity = [4, 4, 4]\n"
        ))
        .expect("valid lights");
        let lights = build_lights(&scene.lights, Path::new("s.toml")).expect("valid lights");
        let intensities: Vec<_> = lights.iter().map(PointLight::intensity).collect();
        assert_eq!(
            intensities,
            [glam::Vec3::new(1.0, 2.0, 3.0), glam::Vec3::splat(4.0)]
        );
    }

    #[test]
    fn a_negative_or_huge_intensity_and_a_far_position_are_refused_as_read() {
        let e = parse(&format!("{LIGHT}intensity = [1, -1, 1]\n")).unwrap_err();
        assert!(e.contains("negative channel"), "{e}");
        let e = parse(&format!("{LIGHT}intensity = [3e38, 1, 1]\n")).unwrap_err();
        assert!(e.contains("exceeds the supported maximum"), "{e}");
        let far = LIGHT.replace("[0, 2, 0]", "[0, 2e6, 0]");
        let e = parse(&format!("{far}intensity = [1, 1, 1]\n")).unwrap_err();
        assert!(e.contains("outside the supported range"), "{e}");
    }

    #[test]
    fn a_negative_background_is_refused_as_read() {
        let e = parse("[background]\nradiance = [0, -0.1, 0]\n").unwrap_err();
        assert!(e.contains("negative channel"), "{e}");
        let scene = parse("[background]\nradiance = [0, 0.1, 0]\n").expect("a background");
        let background = scene.background.expect("given").build().expect("valid");
        assert_eq!(background.radiance(), glam::Vec3::new(0.0, 0.1, 0.0));
    }
}
