//! Fuzzy surfaces in a scene file: an optional `fuzz = g` on chapter 06's `mirror` and
//! `dielectric`, and `type = "microfacet"` (a GGX metal: `reflectance`, and `fuzz`, the lecture's
//! `g` its roughness is matched to), every key read at its position. A surface of no fuzz is
//! chapter 06's smooth one.

use ch06_refraction::dielectric::{Dielectric, FresnelModel};
use ch06_refraction::material_description::GlassMaterialDescription;
use drt_common::material::{MaterialError, Mirror};
use drt_common::scene::describe::keys::{Kind, deserialize_kind, none_of, only, required};
use drt_common::scene::describe::{Colour, MaterialFields, MaterialKind};
use drt_common::scene::{BuildMaterial, MaterialDescription, Refusal, optional_by_name};
use serde::Deserialize;

use crate::fuzz::{Fuzz, WrongSide};
use crate::fuzzy_glass::FuzzyGlass;
use crate::fuzzy_mirror::FuzzyMirror;
use crate::material::FuzzyMaterial;
use crate::microfacet::Ggx;
use crate::rough_metal::RoughMetal;

/// A material as a chapter 07 scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "FuzzyFields")]
pub enum FuzzyMaterialDescription {
    /// One of chapter 06's materials, or a mirror or glass of no fuzz.
    Smooth(GlassMaterialDescription),
    /// A mirror blurred by a disc of radius `fuzz`.
    FuzzyMirror {
        /// The reflected fraction per channel.
        reflectance: Colour,
        /// The disc's radius `g`.
        fuzz: f32,
        /// What a perturbed ray below the surface does: the scene's `[tracing]` says.
        wrong_side: WrongSide,
    },
    /// Glass blurred by a disc of radius `fuzz`.
    FuzzyGlass {
        /// The index of refraction.
        eta: f32,
        /// The Fresnel reflectance.
        fresnel: FresnelModel,
        /// The disc's radius `g`.
        fuzz: f32,
        /// What a perturbed ray on the wrong side does: the scene's `[tracing]` says.
        wrong_side: WrongSide,
    },
    /// A GGX metal whose roughness is matched to the disc of radius `fuzz`.
    Microfacet {
        /// The reflected fraction per channel.
        reflectance: Colour,
        /// The lecture's `g` the roughness is matched to.
        fuzz: f32,
    },
}

impl FuzzyMaterialDescription {
    /// The same, its perturbed rays on the wrong side handled as `wrong_side` says.
    #[must_use]
    pub fn with_wrong_side(self, wrong_side: WrongSide) -> Self {
        match self {
            Self::FuzzyMirror {
                reflectance, fuzz, ..
            } => Self::FuzzyMirror {
                reflectance,
                fuzz,
                wrong_side,
            },
            Self::FuzzyGlass {
                eta, fresnel, fuzz, ..
            } => Self::FuzzyGlass {
                eta,
                fresnel,
                fuzz,
                wrong_side,
            },
            other => other,
        }
    }
}

/// The `type` of a chapter 07 material.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum FuzzyKind {
    Whitted(MaterialKind),
    Dielectric,
    Microfacet,
}

impl Kind for FuzzyKind {
    const ITEM: &'static str = "material";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("lambertian", Self::Whitted(MaterialKind::Lambertian)),
        ("mirror", Self::Whitted(MaterialKind::Mirror)),
        ("emissive", Self::Whitted(MaterialKind::Emissive)),
        ("dielectric", Self::Dielectric),
        ("microfacet", Self::Microfacet),
    ];
}

/// Every key a chapter 07 material may have.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a material: a table with a `type` and its keys, written [materials.NAME]"
)]
struct FuzzyFields {
    #[serde(rename = "type", deserialize_with = "deserialize_kind")]
    kind: FuzzyKind,
    albedo: Option<Colour>,
    reflectance: Option<Colour>,
    radiance: Option<Colour>,
    eta: Option<f32>,
    #[serde(default, deserialize_with = "optional_by_name")]
    fresnel: Option<FresnelModel>,
    fuzz: Option<f32>,
}

impl TryFrom<FuzzyFields> for FuzzyMaterialDescription {
    type Error = String;

    fn try_from(f: FuzzyFields) -> Result<Self, String> {
        let present = [
            ("albedo", f.albedo.is_some()),
            ("reflectance", f.reflectance.is_some()),
            ("radiance", f.radiance.is_some()),
            ("eta", f.eta.is_some()),
            ("fresnel", f.fresnel.is_some()),
            ("fuzz", f.fuzz.is_some()),
        ];
        let wrong_side = WrongSide::default();
        let fuzz = f.fuzz.unwrap_or(0.0);
        match f.kind {
            FuzzyKind::Microfacet => {
                only("microfacet", &["reflectance", "fuzz"], &present)?;
                Ok(Self::Microfacet {
                    reflectance: required("microfacet", "reflectance", f.reflectance)?,
                    fuzz: required("microfacet", "fuzz", f.fuzz)?,
                })
            }
            FuzzyKind::Dielectric => {
                only("dielectric", &["eta", "fresnel", "fuzz"], &present)?;
                let eta = required("dielectric", "eta", f.eta)?;
                let fresnel = f.fresnel.unwrap_or_default();
                if fuzz == 0.0 {
                    return Ok(Self::Smooth(GlassMaterialDescription::Dielectric {
                        eta,
                        fresnel,
                    }));
                }
                Ok(Self::FuzzyGlass {
                    eta,
                    fresnel,
                    fuzz,
                    wrong_side,
                })
            }
            FuzzyKind::Whitted(kind) => {
                let fuzzy_mirror = kind == MaterialKind::Mirror && fuzz != 0.0;
                if fuzzy_mirror {
                    only("mirror", &["reflectance", "fuzz"], &present)?;
                    return Ok(Self::FuzzyMirror {
                        reflectance: required("mirror", "reflectance", f.reflectance)?,
                        fuzz,
                        wrong_side,
                    });
                }
                if f.fuzz.is_some() && kind != MaterialKind::Mirror {
                    return Err(
                        "only a mirror, a dielectric or a microfacet metal has the key `fuzz`"
                            .to_owned(),
                    );
                }
                none_of("dielectric", &["eta", "fresnel"], &present)?;
                let fields = MaterialFields {
                    kind,
                    albedo: f.albedo,
                    reflectance: f.reflectance,
                    radiance: f.radiance,
                };
                MaterialDescription::try_from(fields)
                    .map(|d| Self::Smooth(GlassMaterialDescription::Whitted(d)))
            }
        }
    }
}

impl BuildMaterial for FuzzyMaterialDescription {
    type Material = FuzzyMaterial;

    fn kind(&self) -> &'static str {
        match self {
            Self::Smooth(description) => description.kind(),
            Self::FuzzyMirror { .. } => FuzzyKind::Whitted(MaterialKind::Mirror).name(),
            Self::FuzzyGlass { .. } => FuzzyKind::Dielectric.name(),
            Self::Microfacet { .. } => FuzzyKind::Microfacet.name(),
        }
    }

    /// The material; refused for a fuzz that is negative or not finite, a reflectance outside
    /// `[0, 1]`, and glass whose index lies outside `[1/MAX_ETA, MAX_ETA]`.
    fn build(&self) -> Result<FuzzyMaterial, Refusal> {
        let fuzz_of = |fuzz| Fuzz::new(fuzz).map_err(|e| (e.to_string(), Some("fuzz")));
        let built = match *self {
            Self::Smooth(ref description) => description.build()?.into(),
            Self::FuzzyMirror {
                reflectance,
                fuzz,
                wrong_side,
            } => FuzzyMaterial::FuzzyMirror(FuzzyMirror {
                mirror: mirror_of("mirror", reflectance)?,
                fuzz: fuzz_of(fuzz)?,
                wrong_side,
            }),
            Self::FuzzyGlass {
                eta,
                fresnel,
                fuzz,
                wrong_side,
            } => FuzzyMaterial::FuzzyGlass(FuzzyGlass {
                glass: Dielectric::new(eta, fresnel).map_err(|e| (e.to_string(), Some("eta")))?,
                fuzz: fuzz_of(fuzz)?,
                wrong_side,
            }),
            Self::Microfacet { reflectance, fuzz } => {
                let mirror = mirror_of("microfacet", reflectance)?;
                let g = fuzz_of(fuzz)?.g();
                match Ggx::matched_to_disc(g) {
                    Some(ggx) => FuzzyMaterial::RoughMetal(RoughMetal { mirror, ggx }),
                    None => FuzzyMaterial::Smooth(mirror_material(mirror)),
                }
            }
        };
        Ok(built)
    }
}

/// The mirror of `reflectance`, refused in the words of a material of type `kind`.
fn mirror_of(kind: &'static str, reflectance: Colour) -> Result<Mirror, Refusal> {
    Mirror::new(reflectance.vec3()).map_err(|e| {
        let renamed = match e {
            MaterialError::NotNonNegative { what, value, .. } => MaterialError::NotNonNegative {
                material: kind,
                what,
                value,
            },
            MaterialError::AboveOne { what, value, .. } => MaterialError::AboveOne {
                material: kind,
                what,
                value,
            },
        };
        (renamed.to_string(), Some("reflectance"))
    })
}

/// A microfacet metal of no roughness: chapter 03's mirror.
fn mirror_material(mirror: Mirror) -> ch06_refraction::material::GlassMaterial {
    drt_common::material::WhittedMaterial::Mirror(mirror).into()
}
