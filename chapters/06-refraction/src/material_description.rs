//! Glass in a scene file: `[materials.glass] type = "dielectric", eta = 1.5`, beside chapter 03's
//! materials, every key read at its position.

use drt_common::scene::describe::keys::{Kind, deserialize_kind, none_of, only, required};
use drt_common::scene::describe::{Colour, MaterialFields, MaterialKind};
use drt_common::scene::{BuildMaterial, MaterialDescription, Refusal, optional_by_name};
use serde::Deserialize;

use crate::dielectric::{Dielectric, FresnelModel};
use crate::material::GlassMaterial;

/// A material as a chapter 06 scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "GlassFields")]
pub enum GlassMaterialDescription {
    /// One of chapter 03's materials.
    Whitted(MaterialDescription),
    /// Glass of index `eta` (relative to the vacuum around it), its reflectance by `fresnel`.
    Dielectric {
        /// The index of refraction.
        eta: f32,
        /// The Fresnel reflectance: exact unless the file says `schlick`.
        fresnel: FresnelModel,
    },
}

/// The `type` of a chapter 06 material.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum GlassKind {
    Whitted(MaterialKind),
    Dielectric,
}

impl Kind for GlassKind {
    const ITEM: &'static str = "material";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("lambertian", Self::Whitted(MaterialKind::Lambertian)),
        ("mirror", Self::Whitted(MaterialKind::Mirror)),
        ("emissive", Self::Whitted(MaterialKind::Emissive)),
        ("dielectric", Self::Dielectric),
    ];
}

/// Every key a chapter 06 material may have.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a material: a table with a `type` and its keys, written [materials.NAME]"
)]
struct GlassFields {
    #[serde(rename = "type", deserialize_with = "deserialize_kind")]
    kind: GlassKind,
    albedo: Option<Colour>,
    reflectance: Option<Colour>,
    radiance: Option<Colour>,
    eta: Option<f32>,
    #[serde(default, deserialize_with = "optional_by_name")]
    fresnel: Option<FresnelModel>,
}

impl TryFrom<GlassFields> for GlassMaterialDescription {
    type Error = String;

    fn try_from(f: GlassFields) -> Result<Self, String> {
        let present = [
            ("albedo", f.albedo.is_some()),
            ("reflectance", f.reflectance.is_some()),
            ("radiance", f.radiance.is_some()),
            ("eta", f.eta.is_some()),
            ("fresnel", f.fresnel.is_some()),
        ];
        match f.kind {
            GlassKind::Dielectric => {
                only("dielectric", &["eta", "fresnel"], &present)?;
                Ok(Self::Dielectric {
                    eta: required("dielectric", "eta", f.eta)?,
                    fresnel: f.fresnel.unwrap_or_default(),
                })
            }
            GlassKind::Whitted(kind) => {
                none_of("dielectric", &["eta", "fresnel"], &present)?;
                let fields = MaterialFields {
                    kind,
                    albedo: f.albedo,
                    reflectance: f.reflectance,
                    radiance: f.radiance,
                };
                MaterialDescription::try_from(fields).map(Self::Whitted)
            }
        }
    }
}

impl BuildMaterial for GlassMaterialDescription {
    type Material = GlassMaterial;

    fn kind(&self) -> &'static str {
        match self {
            Self::Whitted(description) => description.kind(),
            Self::Dielectric { .. } => GlassKind::Dielectric.name(),
        }
    }

    /// The material; glass is refused for an index outside `[1/MAX_ETA, MAX_ETA]`.
    fn build(&self) -> Result<GlassMaterial, Refusal> {
        match *self {
            Self::Whitted(ref description) => description.build().map(GlassMaterial::Whitted),
            Self::Dielectric { eta, fresnel } => Dielectric::new(eta, fresnel)
                .map(GlassMaterial::Dielectric)
                .map_err(|e| (e.to_string(), Some("eta"))),
        }
    }
}
