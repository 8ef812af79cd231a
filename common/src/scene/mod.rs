//! Scene files: TOML read with serde, with errors that name the file, line and column.
//!
//! Each chapter's scene types say what its scenes may hold (and derive `Deserialize` with
//! `#[serde(deny_unknown_fields)]`, so a misspelt key is an error rather than silently
//! ignored); this module reads the text and places the errors, and [`describe`] holds the
//! sections every chapter shares (materials, shapes, lights, background) and builds them.

pub mod describe;
mod file;
pub mod format;

pub use describe::{
    BackgroundDescription, DescriptionError, EmissiveDescription, KeyPath, LambertianDescription,
    MaterialTable, MirrorDescription, PointLightDescription, Refusal, ShapeDescription,
    WhittedMaterials, build_geometry, build_lights, place_read_error,
};
pub use file::{SceneFileError, by_name, load_toml, optional_by_name, parse_toml, relative_to};
pub use format::{
    Described, Keys, Kind, KindList, ReadError, ReadKind, Scene, SceneDescription, SceneFormat,
    Table, TableList, Tables, read_value,
};
