//! What a scene file may describe that `drt-common` knows how to build: named materials, shapes
//! that refer to them by name (OBJ meshes by a path relative to the scene file), point lights
//! and the background.
//!
//! Every table is read through [`Keys`], each value at its position; chapter 03's materials and
//! point lights are kinds ([`crate::scene::Kind`]), which later chapters list beside their own.
//! Building checks what reading cannot: every
//! constructor's refusal (a zero radius, collinear corners, an albedo above 1) and every
//! reference (an unknown material, a missing or malformed OBJ file) becomes a
//! [`DescriptionError`] that names the item and the key at fault, e.g.
//! `shapes[2].radius (sphere): …`, and that [`DescriptionError::locate`] places at a line and
//! column of the file. Errors found while reading name the key the same way
//! ([`place_read_error`]).
//!
//! Every number is checked against the supported range of [`crate::limits`] as it is read (see
//! the `value` module) or, where the check needs the whole item (a shape's bounding box), as it
//! is built.
//!
//! The materials and lights are those of the Whitted integrator (Whitted 1980, "An Improved
//! Illumination Model for Shaded Display", CACM 23(6)).

mod error;
mod keys;
mod kinds;
mod light;
mod material;
mod sections;
mod shape;
mod value;

pub use error::{DescriptionError, KeyPath, Refusal, Step, place_read_error};
pub use keys::{Keys, ReadError, read_value, read_value_with};
pub(crate) use kinds::read_item;
pub use kinds::{Described, Kind, KindList, ReadKind};
pub use light::{BackgroundDescription, PointLightDescription, build_lights};
pub use material::{
    EmissiveDescription, LambertianDescription, MaterialTable, MirrorDescription, WhittedMaterials,
};
pub(crate) use sections::type_of;
pub use sections::{read_list, read_table};
pub use shape::{BuiltShape, SceneShape, ShapeDescription, build_geometry};
pub use value::{Colour, Coordinates, Direction, Radius, Triple};
