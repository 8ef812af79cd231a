//! The materials of a chapter 08 scene: chapter 07's, as the file describes them, and one
//! emitter per area light, which the file describes through the light.

use ch07_fuzzy::material_description::FuzzyMaterialDescription;
use drt_common::scene::{BuildMaterial, Refusal};
use serde::Deserialize;

use crate::emitter::Emitter;
use crate::material::LitMaterial;

/// A material of a chapter 08 scene.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(from = "FuzzyMaterialDescription")]
pub enum LitMaterialDescription {
    /// A `[materials.NAME]` table, as chapter 07 reads it.
    File(FuzzyMaterialDescription),
    /// The surface of an area light.
    Emitter(Emitter),
}

impl From<FuzzyMaterialDescription> for LitMaterialDescription {
    fn from(description: FuzzyMaterialDescription) -> Self {
        Self::File(description)
    }
}

impl BuildMaterial for LitMaterialDescription {
    type Material = LitMaterial;

    fn kind(&self) -> &'static str {
        match self {
            Self::File(description) => description.kind(),
            Self::Emitter(_) => "area light",
        }
    }

    /// The material, refused as chapter 07 refuses it.
    fn build(&self) -> Result<LitMaterial, Refusal> {
        match self {
            Self::File(description) => description.build().map(LitMaterial::Fuzzy),
            Self::Emitter(emitter) => Ok(LitMaterial::Emitter(*emitter)),
        }
    }
}
