//! Fuzzy surfaces in a scene file: an optional `fuzz = g` on chapter 03's `mirror` and chapter
//! 06's `dielectric`, and `type = "microfacet"` (a GGX metal: `reflectance`, and `fuzz`, the
//! lecture's `g` its roughness is matched to). Each kind reads the earlier kind's keys, then
//! `fuzz`; a surface of no fuzz builds the earlier chapter's smooth material.

use std::path::Path;

use ch06_refraction::dielectric::Dielectric;
use ch06_refraction::material_description::DielectricDescription;
use drt_common::material::{MaterialError, Mirror, WhittedMaterial};
use drt_common::scene::describe::Colour;
use drt_common::scene::{Keys, Kind, MirrorDescription, ReadError, ReadKind, Refusal};

use crate::fuzz::{Fuzz, WrongSide};
use crate::fuzzy_glass::FuzzyGlass;
use crate::fuzzy_mirror::FuzzyMirror;
use crate::material::FuzzyMaterial;
use crate::microfacet::Ggx;
use crate::rough_metal::RoughMetal;

/// `type = "mirror"`: chapter 03's mirror, blurred by a disc of radius `fuzz`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FuzzyMirrorDescription {
    /// Chapter 03's keys: the reflectance.
    pub mirror: MirrorDescription,
    /// The disc's radius `g`; 0, a perfect mirror, when absent.
    pub fuzz: f32,
    /// What a perturbed ray below the surface does: not a key here, the scene's `[tracing]`
    /// says.
    pub wrong_side: WrongSide,
}

/// `type = "dielectric"`: chapter 06's glass, blurred by a disc of radius `fuzz`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FuzzyDielectricDescription {
    /// Chapter 06's keys: the index and the Fresnel model.
    pub glass: DielectricDescription,
    /// The disc's radius `g`; 0, smooth glass, when absent.
    pub fuzz: f32,
    /// What a perturbed ray on the wrong side does: the scene's `[tracing]` says.
    pub wrong_side: WrongSide,
}

/// `type = "microfacet"`: a GGX metal whose roughness is matched to the disc of radius `fuzz`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MicrofacetDescription {
    /// The reflected fraction per channel.
    pub reflectance: Colour,
    /// The lecture's `g` the roughness is matched to.
    pub fuzz: f32,
}

impl Kind for FuzzyMirrorDescription {
    const NAME: &'static str = "mirror";
    type Built = FuzzyMaterial;

    /// Refused for a fuzz that is negative or not finite, and as chapter 03 refuses a mirror.
    fn build(&self, scene_file: &Path) -> Result<FuzzyMaterial, Refusal> {
        if self.fuzz == 0.0 {
            return self.mirror.build(scene_file).map(Into::into);
        }
        Ok(FuzzyMaterial::FuzzyMirror(FuzzyMirror {
            mirror: mirror_of(Self::NAME, self.mirror.reflectance)?,
            fuzz: fuzz_of(self.fuzz)?,
            wrong_side: self.wrong_side,
        }))
    }
}

impl ReadKind for FuzzyMirrorDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            mirror: MirrorDescription::read(keys)?,
            fuzz: keys.optional("fuzz")?.unwrap_or(0.0),
            wrong_side: WrongSide::default(),
        })
    }
}

impl Kind for FuzzyDielectricDescription {
    const NAME: &'static str = "dielectric";
    type Built = FuzzyMaterial;

    /// Refused for a fuzz that is negative or not finite, and as chapter 06 refuses glass.
    fn build(&self, scene_file: &Path) -> Result<FuzzyMaterial, Refusal> {
        if self.fuzz == 0.0 {
            return self.glass.build(scene_file).map(Into::into);
        }
        let DielectricDescription { eta, fresnel } = self.glass;
        Ok(FuzzyMaterial::FuzzyGlass(FuzzyGlass {
            glass: Dielectric::new(eta, fresnel).map_err(|e| (e.to_string(), Some("eta")))?,
            fuzz: fuzz_of(self.fuzz)?,
            wrong_side: self.wrong_side,
        }))
    }
}

impl ReadKind for FuzzyDielectricDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            glass: DielectricDescription::read(keys)?,
            fuzz: keys.optional("fuzz")?.unwrap_or(0.0),
            wrong_side: WrongSide::default(),
        })
    }
}

impl Kind for MicrofacetDescription {
    const NAME: &'static str = "microfacet";
    type Built = FuzzyMaterial;

    /// Refused for a fuzz that is negative or not finite, or a reflectance outside `[0, 1]`; of
    /// no fuzz, chapter 03's mirror.
    fn build(&self, _scene_file: &Path) -> Result<FuzzyMaterial, Refusal> {
        let mirror = mirror_of(Self::NAME, self.reflectance)?;
        let g = fuzz_of(self.fuzz)?.g();
        Ok(match Ggx::matched_to_disc(g) {
            Some(ggx) => FuzzyMaterial::RoughMetal(RoughMetal { mirror, ggx }),
            None => WhittedMaterial::Mirror(mirror).into(),
        })
    }
}

impl ReadKind for MicrofacetDescription {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            reflectance: keys.required("reflectance")?,
            fuzz: keys.required("fuzz")?,
        })
    }
}

/// The disc of radius `fuzz`, refused at the key.
fn fuzz_of(fuzz: f32) -> Result<Fuzz, Refusal> {
    Fuzz::new(fuzz).map_err(|e| (e.to_string(), Some("fuzz")))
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
