//! The materials of a path-traced scene as its description builds them: chapter 08's kinds, and
//! each area light's surface, which the file describes through the light.

use std::path::Path;

use drt_common::scene::{Kind, Refusal};

use crate::light_surface::LightSurface;
use crate::material::TracedMaterial;

/// The surface of an area light: a material no file names, made from the light.
impl Kind for LightSurface {
    const NAME: &'static str = "area light";
    type Built = TracedMaterial;

    fn build(&self, _scene_file: &Path) -> Result<TracedMaterial, Refusal> {
        Ok(TracedMaterial::Light(*self))
    }
}
