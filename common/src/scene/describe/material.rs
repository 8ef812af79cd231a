//! Named materials: `[materials.red] type = "lambertian", albedo = [0.8, 0.1, 0.1]`.

use std::collections::BTreeMap;

use serde::Deserialize;

use super::keys::{Kind, deserialize_kind, only, required};
use super::{Colour, DescriptionError, KeyPath, Refusal};
use crate::material::{Emissive, Lambertian, Mirror, WhittedMaterial};

/// A material as a scene file describes it, tagged by `type`.
///
/// Read through a flat table of its keys, so that every key keeps its position in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "MaterialFields")]
pub enum MaterialDescription {
    /// An ideal diffuse surface reflecting the fraction `albedo` (each in `[0, 1]`).
    Lambertian {
        /// The reflected fraction per channel.
        albedo: Colour,
    },
    /// A perfect mirror reflecting the fraction `reflectance` (each in `[0, 1]`).
    Mirror {
        /// The reflected fraction per channel.
        reflectance: Colour,
    },
    /// A two-sided emitter of constant, non-negative `radiance`.
    Emissive {
        /// The emitted radiance per channel.
        radiance: Colour,
    },
}

/// The `type` of a material.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MaterialKind {
    /// `lambertian`.
    Lambertian,
    /// `mirror`.
    Mirror,
    /// `emissive`.
    Emissive,
}

impl Kind for MaterialKind {
    const ITEM: &'static str = "material";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("lambertian", Self::Lambertian),
        ("mirror", Self::Mirror),
        ("emissive", Self::Emissive),
    ];
}

/// Every key a material of any type may have (see the `keys` module); a chapter with materials of
/// its own reads its keys beside these and hands these on.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a material: a table with a `type` and its keys, written [materials.NAME]"
)]
pub struct MaterialFields {
    /// The `type`.
    #[serde(rename = "type", deserialize_with = "deserialize_kind")]
    pub kind: MaterialKind,
    /// A Lambertian surface's albedo.
    pub albedo: Option<Colour>,
    /// A mirror's reflectance.
    pub reflectance: Option<Colour>,
    /// An emitter's radiance.
    pub radiance: Option<Colour>,
}

impl TryFrom<MaterialFields> for MaterialDescription {
    type Error = String;

    fn try_from(f: MaterialFields) -> Result<Self, String> {
        let present = [
            ("albedo", f.albedo.is_some()),
            ("reflectance", f.reflectance.is_some()),
            ("radiance", f.radiance.is_some()),
        ];
        let (key, value) = match f.kind {
            MaterialKind::Lambertian => ("albedo", f.albedo),
            MaterialKind::Mirror => ("reflectance", f.reflectance),
            MaterialKind::Emissive => ("radiance", f.radiance),
        };
        let name = match f.kind {
            MaterialKind::Lambertian => "lambertian material",
            MaterialKind::Mirror => "mirror",
            MaterialKind::Emissive => "emissive material",
        };
        only(name, &[key], &present)?;
        let value = required(name, key, value)?;
        Ok(match f.kind {
            MaterialKind::Lambertian => Self::Lambertian { albedo: value },
            MaterialKind::Mirror => Self::Mirror { reflectance: value },
            MaterialKind::Emissive => Self::Emissive { radiance: value },
        })
    }
}

/// A material as a scene file describes it: its `type` for messages, and what it builds.
pub trait BuildMaterial {
    /// The material it builds.
    type Material;

    /// The `type` as the file writes it.
    fn kind(&self) -> &'static str;

    /// The material.
    ///
    /// # Errors
    /// The constructor's refusal as a message without the item's name, and the key at fault if
    /// one is.
    fn build(&self) -> Result<Self::Material, Refusal>;
}

impl BuildMaterial for MaterialDescription {
    type Material = WhittedMaterial;

    fn kind(&self) -> &'static str {
        let kind = match self {
            Self::Lambertian { .. } => MaterialKind::Lambertian,
            Self::Mirror { .. } => MaterialKind::Mirror,
            Self::Emissive { .. } => MaterialKind::Emissive,
        };
        kind.name()
    }

    /// The material; refused for a reflectance outside `[0, 1]` or a negative radiance.
    fn build(&self) -> Result<WhittedMaterial, Refusal> {
        let (built, key) = match *self {
            Self::Lambertian { albedo } => {
                (Lambertian::new(albedo.vec3()).map(Into::into), "albedo")
            }
            Self::Mirror { reflectance } => (
                Mirror::new(reflectance.vec3()).map(Into::into),
                "reflectance",
            ),
            Self::Emissive { radiance } => {
                (Emissive::new(radiance.vec3()).map(Into::into), "radiance")
            }
        };
        built.map_err(|e| (e.to_string(), Some(key)))
    }
}

/// A scene's materials by index, with the names that shapes refer to them by.
///
/// The indices follow the names' sorted order, so they do not depend on how the file orders its
/// tables.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialTable<M = WhittedMaterial> {
    materials: Vec<M>,
    names: Vec<String>,
}

impl<M> MaterialTable<M> {
    /// Builds every material of `descriptions`.
    ///
    /// # Errors
    /// [`DescriptionError`] naming the first material (`materials.NAME (type)`, and the key at
    /// fault if one is) that its constructor refuses.
    pub fn build<D: BuildMaterial<Material = M>>(
        descriptions: &BTreeMap<String, D>,
    ) -> Result<Self, DescriptionError> {
        let mut table = Self {
            materials: Vec::new(),
            names: Vec::new(),
        };
        for (name, description) in descriptions {
            let material = description.build().map_err(|refusal| {
                let path = KeyPath::table("materials").key(name);
                DescriptionError::refused(path, Some(description.kind()), refusal)
            })?;
            table.materials.push(material);
            table.names.push(name.clone());
        }
        Ok(table)
    }

    /// The index of the material called `name`.
    #[must_use]
    pub fn index(&self, name: &str) -> Option<u32> {
        let i = self.names.binary_search_by(|n| n.as_str().cmp(name)).ok()?;
        u32::try_from(i).ok()
    }

    /// The names, sorted (which is the order of the indices).
    #[must_use]
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The materials by index, for the integrator.
    #[must_use]
    pub fn into_materials(self) -> Vec<M> {
        self.materials
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(value: f32) -> Colour {
        Colour::grey(value).expect("a colour")
    }

    fn table(entries: &[(&str, MaterialDescription)]) -> Result<MaterialTable, DescriptionError> {
        let map = entries
            .iter()
            .map(|(n, d)| ((*n).to_owned(), d.clone()))
            .collect();
        MaterialTable::build(&map)
    }

    #[test]
    fn names_index_in_sorted_order() {
        let t = table(&[
            (
                "white",
                MaterialDescription::Lambertian { albedo: grey(0.5) },
            ),
            (
                "lamp",
                MaterialDescription::Emissive {
                    radiance: grey(4.0),
                },
            ),
        ])
        .expect("valid materials");
        assert_eq!((t.index("lamp"), t.index("white")), (Some(0), Some(1)));
        assert_eq!(t.index("red"), None);
    }

    #[test]
    fn an_albedo_above_one_is_an_error_naming_the_material() {
        let e = table(&[(
            "hot",
            MaterialDescription::Lambertian {
                albedo: Colour::new(glam::Vec3::new(1.5, 0.0, 0.0)).expect("a colour"),
            },
        )])
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("materials.hot.albedo (lambertian): "),
            "{e}"
        );
        assert_eq!(e.path, KeyPath::table("materials").key("hot"));
        assert_eq!(e.key, Some("albedo"));
    }
}
