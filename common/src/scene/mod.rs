//! Scene files: TOML read key by key, with errors that name the file, line and column.
//!
//! [`describe`] holds what a file may describe and how its items are read: the sections every
//! chapter shares (shapes, background, chapter 03's materials and lights), the kinds of
//! material and light later chapters add to them ([`Kind`]), every key read where it is written,
//! and the errors' places. [`format`](mod@format) builds on it the one mechanism through which a chapter
//! extends the format ([`SceneFormat`]).

pub mod describe;
mod file;
pub mod format;

pub use describe::{
    BackgroundDescription, BuiltShape, Described, DescriptionError, EmissiveDescription, KeyPath,
    Keys, Kind, KindList, LambertianDescription, MaterialTable, MirrorDescription,
    PointLightDescription, ReadError, ReadKind, Refusal, SceneShape, ShapeDescription,
    WhittedMaterials, build_geometry, build_lights, place_read_error, read_value,
};
pub use file::{SceneFileError, by_name, load_toml, parse_toml, relative_to};
pub use format::{Scene, SceneDescription, SceneFormat, Table, TableList, Tables};
