//! An area light's surface in a path-traced scene: chapter 08's emitter, and which light it is,
//! so that a path's ray that finds it can be weighed against that light's samples.

use ch08_area_lights::emitter::Emitter;

/// The surface of the world's light number `light`: chapter 08's emitter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LightSurface {
    /// What it emits, and from which faces.
    pub emitter: Emitter,
    /// Its light, by its index among the world's lights.
    pub light: usize,
}
