//! An area light's surface in a path-traced scene: chapter 08's emitter, and which light it is,
//! so that a path's ray that finds it can be weighed against that light's samples.

use std::path::Path;

use ch08_area_lights::emitter::Emitter;
use drt_common::scene::{Kind, Refusal};

use crate::material::TracedMaterial;

/// The surface of the world's light number `light`: chapter 08's emitter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSurface {
    /// What it emits, and from which faces.
    pub emitter: Emitter,
    /// Its light, by its index among the world's lights.
    pub light: usize,
}

/// The surface of an area light: a material no file names, made from the light.
impl Kind for LightSurface {
    const NAME: &'static str = "area light";
    type Built = TracedMaterial;

    fn build(&self, _scene_file: &Path) -> Result<TracedMaterial, Refusal> {
        Ok(TracedMaterial::Light(*self))
    }
}
