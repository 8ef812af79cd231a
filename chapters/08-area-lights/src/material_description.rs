//! The materials of a chapter 08 scene: chapter 07's kinds, as the file describes them, and an
//! emitter per area light, which the file describes through the light.

use std::path::Path;

use drt_common::scene::{Kind, Refusal};

use crate::emitter::Emitter;
use crate::material::LitMaterial;

/// The surface of an area light: a material no file names, made from the light.
impl Kind for Emitter {
    const NAME: &'static str = "area light";
    type Built = LitMaterial;

    fn build(&self, _scene_file: &Path) -> Result<LitMaterial, Refusal> {
        Ok(LitMaterial::Emitter(*self))
    }
}
