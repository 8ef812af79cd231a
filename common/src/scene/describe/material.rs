//! Named materials: `[materials.red] type = "lambertian", albedo = [0.8, 0.1, 0.1]`, and the
//! kinds chapter 03 names, each a struct of its keys.

use std::collections::BTreeMap;
use std::path::Path;

use super::keys::{Keys, ReadError};
use super::kinds::{Described, Kind, ReadKind};
use super::{Colour, DescriptionError, KeyPath, Refusal};
use crate::material::{Emissive, Lambertian, Mirror, WhittedMaterial};

/// The kinds of material of chapter 03's files, which every later chapter's start from.
pub type WhittedMaterials = (
    LambertianDescription,
    MirrorDescription,
    EmissiveDescription,
);

/// `type = "lambertian"`: an ideal diffuse surface reflecting the fraction `albedo`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LambertianDescription {
    /// The reflected fraction per channel, each in `[0, 1]`.
    pub albedo: Colour,
}

/// `type = "mirror"`: a perfect mirror reflecting the fraction `reflectance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MirrorDescription {
    /// The reflected fraction per channel, each in `[0, 1]`.
    pub reflectance: Colour,
}

/// `type = "emissive"`: a two-sided emitter of constant `radiance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EmissiveDescription {
    /// The emitted radiance per channel, non-negative.
    pub radiance: Colour,
}

impl Kind for LambertianDescription {
    const NAME: &'static str = "lambertian";
    type Built = WhittedMaterial;

    /// Refused for an albedo above 1.
    fn build(&self, _scene_file: &Path) -> Result<WhittedMaterial, Refusal> {
        Lambertian::new(self.albedo.vec3())
            .map(Into::into)
            .map_err(|e| (e.to_string(), Some("albedo")))
    }
}

impl ReadKind for LambertianDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            albedo: keys.required("albedo")?,
        })
    }
}

impl Kind for MirrorDescription {
    const NAME: &'static str = "mirror";
    type Built = WhittedMaterial;

    /// Refused for a reflectance above 1.
    fn build(&self, _scene_file: &Path) -> Result<WhittedMaterial, Refusal> {
        Mirror::new(self.reflectance.vec3())
            .map(Into::into)
            .map_err(|e| (e.to_string(), Some("reflectance")))
    }
}

impl ReadKind for MirrorDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            reflectance: keys.required("reflectance")?,
        })
    }
}

impl Kind for EmissiveDescription {
    const NAME: &'static str = "emissive";
    type Built = WhittedMaterial;

    /// Refused for a negative radiance.
    fn build(&self, _scene_file: &Path) -> Result<WhittedMaterial, Refusal> {
        Emissive::new(self.radiance.vec3())
            .map(Into::into)
            .map_err(|e| (e.to_string(), Some("radiance")))
    }
}

impl ReadKind for EmissiveDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            radiance: keys.required("radiance")?,
        })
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
    /// Builds every material of `descriptions`; paths are relative to `scene_file`.
    ///
    /// # Errors
    /// [`DescriptionError`] naming the first material (`materials.NAME (type)`, and the key at
    /// fault if one is) that its constructor refuses.
    pub fn build(
        descriptions: &BTreeMap<String, Described<M>>,
        scene_file: &Path,
    ) -> Result<Self, DescriptionError> {
        let mut table = Self {
            materials: Vec::new(),
            names: Vec::new(),
        };
        for (name, description) in descriptions {
            let material = description.build(scene_file).map_err(|refusal| {
                let path = KeyPath::table("materials").key(name);
                DescriptionError::refused(path, Some(description.name()), refusal)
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

    fn table(
        entries: &[(&str, Described<WhittedMaterial>)],
    ) -> Result<MaterialTable, DescriptionError> {
        let map = entries
            .iter()
            .map(|(n, d)| ((*n).to_owned(), d.clone()))
            .collect();
        MaterialTable::build(&map, Path::new("s.toml"))
    }

    #[test]
    fn names_index_in_sorted_order() {
        let white = LambertianDescription { albedo: grey(0.5) };
        let lamp = EmissiveDescription {
            radiance: grey(4.0),
        };
        let t = table(&[
            ("white", Described::new(white)),
            ("lamp", Described::new(lamp)),
        ])
        .expect("valid materials");
        assert_eq!((t.index("lamp"), t.index("white")), (Some(0), Some(1)));
        assert_eq!(t.index("red"), None);
    }

    #[test]
    fn an_albedo_above_one_is_an_error_naming_the_material() {
        let hot = LambertianDescription {
            albedo: Colour::new(glam::Vec3::new(1.5, 0.0, 0.0)).expect("a colour"),
        };
        let e = table(&[("hot", Described::new(hot))]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("materials.hot.albedo (lambertian): "),
            "{e}"
        );
        assert_eq!(e.path, KeyPath::table("materials").key("hot"));
        assert_eq!(e.key, Some("albedo"));
    }
}
