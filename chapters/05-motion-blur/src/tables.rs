//! The tables chapter 05 adds to the scene format, `[shutter]` and `[[moving]]`, and what a
//! render reads from them.

use drt_common::scene::describe::Triple;
use drt_common::scene::{DescriptionError, Keys, ReadError, SceneShape, Table, Tables};

use crate::shutter::{Shutter, ShutterError};
use crate::strobe::StrobeInstants;

/// The shutter as a scene file describes it.
#[derive(Debug, Clone, PartialEq)]
pub struct ShutterDescription {
    /// When the shutter opens, `t0`.
    pub open: f32,
    /// When it closes, `t1 ≥ t0`.
    pub close: f32,
    /// Strobed: this many images, each at one instant, superimposed; a time per ray when absent.
    pub images: Option<u32>,
    /// How the strobed images' instants are chosen, by name; the lecture's random instants when
    /// absent.
    pub instants: Option<StrobeInstants>,
}

/// A moving shape as a scene file describes it, one of the `[[moving]]` list.
#[derive(Debug, Clone, PartialEq)]
pub struct MovingDescription {
    /// How far the shape moves from the shutter's opening to its closing.
    pub translate: Triple,
    /// The shape at its keyframe when the shutter opens, `[moving.shape]`.
    pub shape: SceneShape,
}

impl Table for ShutterDescription {
    const NAME: &'static str = "shutter";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            open: keys.required("open")?,
            close: keys.required("close")?,
            images: keys.optional("images")?,
            instants: keys.optional_by_name("instants")?,
        })
    }
}

impl Table for MovingDescription {
    const NAME: &'static str = "moving";

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            translate: keys.required("translate")?,
            shape: keys.required_with("shape", |shape| {
                SceneShape::read_item(shape, "[moving.shape]")
            })?,
        })
    }
}

/// The shutter of a scene: `[shutter]`, or an instant at 0.
///
/// # Errors
/// [`DescriptionError`] at the time at fault, for a time that is not finite or beyond
/// `MAX_TIME`, or a shutter that closes before it opens.
pub fn shutter(tables: &Tables) -> Result<Shutter, DescriptionError> {
    build_shutter(tables.get())
}

/// The number of strobed images, or `None` for a time per ray.
#[must_use]
pub fn strobed_images(tables: &Tables) -> Option<u32> {
    tables.get::<ShutterDescription>().and_then(|s| s.images)
}

/// How the strobed images' instants are chosen: `[shutter] instants`, or the lecture's way.
#[must_use]
pub fn strobe_instants(tables: &Tables) -> StrobeInstants {
    tables
        .get::<ShutterDescription>()
        .and_then(|s| s.instants)
        .unwrap_or_default()
}

/// The shutter of `description`, or an instant at 0.
fn build_shutter(description: Option<&ShutterDescription>) -> Result<Shutter, DescriptionError> {
    let Some(s) = description else {
        return Shutter::instant(0.0)
            .map_err(|e| DescriptionError::of_table_key("shutter", "open", e.to_string()));
    };
    Shutter::new(s.open, s.close).map_err(|e| {
        let key = match e {
            ShutterError::Time(_) if Shutter::instant(s.open).is_err() => "open",
            _ => "close",
        };
        DescriptionError::of_table_key("shutter", key, e.to_string())
    })
}

/// Checks that `images` strobed images can share `spp` samples per pixel.
pub fn check_images(images: u32, spp: u32) -> Result<(), String> {
    if images == 0 || !spp.is_multiple_of(images) {
        return Err(format!(
            "{images} strobed images cannot share {spp} samples per pixel: the images must be at \
             least 1 and divide the samples per pixel"
        ));
    }
    Ok(())
}
