//! Glass in a scene file: `[materials.glass] type = "dielectric", eta = 1.5`, and an optional
//! `fresnel = "schlick"`, beside chapter 03's materials.

use std::path::Path;

use drt_common::scene::{Keys, Kind, ReadError, ReadKind, Refusal};

use crate::dielectric::{Dielectric, FresnelModel};
use crate::material::GlassMaterial;

// ANCHOR: kind
/// `type = "dielectric"`: glass of index `eta` (relative to the vacuum around it), its
/// reflectance by `fresnel`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DielectricDescription {
    /// The index of refraction, within `[1/MAX_ETA, MAX_ETA]`.
    pub eta: f32,
    /// The Fresnel reflectance: exact unless the file says `schlick`.
    pub fresnel: FresnelModel,
}

impl Kind for DielectricDescription {
    const NAME: &'static str = "dielectric";
    type Built = GlassMaterial;

    /// Refused for an index outside `[1/MAX_ETA, MAX_ETA]`.
    fn build(&self, _scene_file: &Path) -> Result<GlassMaterial, Refusal> {
        Dielectric::new(self.eta, self.fresnel)
            .map(GlassMaterial::Dielectric)
            .map_err(|e| (e.to_string(), Some("eta")))
    }
}

impl ReadKind for DielectricDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            eta: keys.required("eta")?,
            fresnel: keys.optional_by_name("fresnel")?.unwrap_or_default(),
        })
    }
}
// ANCHOR_END: kind
