//! Lights (`[[lights]] type = "point"`) and the background (`[background] radiance = …`).

use serde::Deserialize;

use super::{DescriptionError, Triple, vec3};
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
        position: Triple,
        /// Its radiant intensity `I` per channel (power per steradian), non-negative.
        intensity: Triple,
    },
}

/// The `type` of a light.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
enum LightKind {
    Point,
}

/// Every key a light of any type may have: one type so far, so every key is required.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LightFields {
    #[serde(rename = "type")]
    kind: LightKind,
    position: Triple,
    intensity: Triple,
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

/// Builds every light of `descriptions`, in order.
///
/// # Errors
/// [`DescriptionError`] naming the first light (`lights[i] (point)`) its constructor refuses.
pub fn build_lights(
    descriptions: &[LightDescription],
) -> Result<Vec<PointLight>, DescriptionError> {
    descriptions
        .iter()
        .enumerate()
        .map(|(i, description)| match *description {
            LightDescription::Point {
                position,
                intensity,
            } => PointLight::new(vec3(position), vec3(intensity)).map_err(|e| {
                DescriptionError::new(
                    format!("lights[{i}] (point)"),
                    vec!["lights".into(), i.to_string()],
                    e.to_string(),
                )
            }),
        })
        .collect()
}

/// The background as a scene file describes it: a constant radiance. A scene without a
/// `[background]` table has a black one.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BackgroundDescription {
    /// The radiance of every direction that leaves the scene, non-negative.
    pub radiance: Triple,
}

impl BackgroundDescription {
    /// The background.
    ///
    /// # Errors
    /// [`DescriptionError`] for a negative or non-finite radiance.
    pub fn build(&self) -> Result<Background, DescriptionError> {
        Background::constant(vec3(self.radiance)).map_err(|e| {
            DescriptionError::new(
                "background".into(),
                vec!["background".into()],
                e.to_string(),
            )
            .at_key("radiance")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_negative_intensity_is_an_error_naming_the_light() {
        let lights = [
            LightDescription::Point {
                position: [0.0; 3],
                intensity: [1.0; 3],
            },
            LightDescription::Point {
                position: [0.0; 3],
                intensity: [-1.0; 3],
            },
        ];
        let e = build_lights(&lights).unwrap_err();
        assert!(e.to_string().starts_with("lights[1] (point): "), "{e}");
    }

    #[test]
    fn a_negative_background_is_an_error() {
        let e = BackgroundDescription {
            radiance: [0.0, -0.1, 0.0],
        }
        .build()
        .unwrap_err();
        assert!(e.to_string().starts_with("background: "), "{e}");
    }
}
