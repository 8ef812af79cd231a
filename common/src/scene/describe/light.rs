//! Lights (`[[lights]] type = "point"`) and the background (`[background] radiance = …`).

use std::path::Path;

use super::keys::{Keys, ReadError};
use super::kinds::{Described, Kind, ReadKind};
use super::{Colour, Coordinates, DescriptionError, KeyPath, Refusal};
use crate::light::{Background, PointLight};

/// `type = "point"`: a point light, hard shadows, irradiance `I·cos θ / r²`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointLightDescription {
    /// Where it is.
    pub position: Coordinates,
    /// Its radiant intensity `I` per channel (power per steradian), non-negative.
    pub intensity: Colour,
}

impl Kind for PointLightDescription {
    const NAME: &'static str = "point";
    type Built = PointLight;

    fn build(&self, _scene_file: &Path) -> Result<PointLight, Refusal> {
        PointLight::new(self.position.vec3(), self.intensity.vec3())
            .map_err(|e| (e.to_string(), None))
    }
}

impl ReadKind for PointLightDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            position: keys.required("position")?,
            intensity: keys.required("intensity")?,
        })
    }
}

/// Builds every light of `descriptions`, in order; paths are relative to `scene_file`.
///
/// # Errors
/// [`DescriptionError`] naming the first light (`lights[i] (point)`, and the key at fault if one
/// is) its constructor refuses.
pub fn build_lights<L>(
    descriptions: &[Described<L>],
    scene_file: &Path,
) -> Result<Vec<L>, DescriptionError> {
    descriptions
        .iter()
        .enumerate()
        .map(|(i, description)| {
            description.build(scene_file).map_err(|refusal| {
                DescriptionError::refused(
                    KeyPath::item("lights", i),
                    Some(description.name()),
                    refusal,
                )
            })
        })
        .collect()
}

/// The background as a scene file describes it: a constant radiance. A scene without a
/// `[background]` table has a black one.
#[derive(Debug, Clone, PartialEq)]
pub struct BackgroundDescription {
    /// The radiance of every direction that leaves the scene, non-negative.
    pub radiance: Colour,
}

impl BackgroundDescription {
    /// Reads the table's keys.
    ///
    /// # Errors
    /// The radiance's own error at its position, or a missing radiance.
    pub fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            radiance: keys.required("radiance")?,
        })
    }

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
    use crate::scene::describe::{read_item, read_list, read_table};

    const LIGHT: &str = "[[lights]]\ntype = \"point\"\nposition = [0, 2, 0]\n";

    /// The point lights of `text`, each of its `[[lights]]` read as a scene file's are.
    fn lights(text: &str) -> Result<Vec<Described<PointLight>>, String> {
        let root = toml::de::DeTable::parse(text).map_err(|e| e.message().to_owned())?;
        let lights = root.into_inner().remove("lights").ok_or("no lights")?;
        read_list("lights", lights, |item| {
            read_item::<PointLightDescription, _>("light", "[[lights]]", item)
        })
        .map_err(|e| e.message)
    }

    #[test]
    fn lights_build_in_order() {
        let read = lights(&format!(
            "{LIGHT}intensity = [1, 2, 3]\n{LIGHT}intensity = [4, 4, 4]\n"
        ))
        .expect("valid lights");
        let built = build_lights(&read, Path::new("s.toml")).expect("valid lights");
        let intensities: Vec<_> = built.iter().map(PointLight::intensity).collect();
        assert_eq!(
            intensities,
            [glam::Vec3::new(1.0, 2.0, 3.0), glam::Vec3::splat(4.0)]
        );
    }

    #[test]
    fn a_negative_or_huge_intensity_and_a_far_position_are_refused_as_read() {
        let e = lights(&format!("{LIGHT}intensity = [1, -1, 1]\n")).unwrap_err();
        assert!(e.contains("negative channel"), "{e}");
        let e = lights(&format!("{LIGHT}intensity = [3e38, 1, 1]\n")).unwrap_err();
        assert!(e.contains("exceeds the supported maximum"), "{e}");
        let far = LIGHT.replace("[0, 2, 0]", "[0, 2e6, 0]");
        let e = lights(&format!("{far}intensity = [1, 1, 1]\n")).unwrap_err();
        assert!(e.contains("outside the supported range"), "{e}");
        let e = lights(LIGHT).unwrap_err();
        assert_eq!(e, "a point light needs the key `intensity`");
    }

    #[test]
    fn a_negative_background_is_refused_as_read() {
        let background = |text: &str| {
            let root = toml::de::DeTable::parse(text).expect("toml");
            let value = root
                .into_inner()
                .remove("background")
                .expect("a background");
            read_table("background", value, BackgroundDescription::read).map_err(|e| e.message)
        };
        let e = background("[background]\nradiance = [0, -0.1, 0]\n").unwrap_err();
        assert!(e.contains("negative channel"), "{e}");
        let built = background("[background]\nradiance = [0, 0.1, 0]\n")
            .expect("a background")
            .build()
            .expect("valid");
        assert_eq!(built.radiance(), glam::Vec3::new(0.0, 0.1, 0.0));
    }
}
