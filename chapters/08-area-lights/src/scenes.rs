//! The chapter's shipped scenes, which its gallery, experiment, reference and tests all read.

/// The shipped Cornell box.
pub const CORNELL_SCENE: &str = include_str!("../scenes/cornell-box.toml");

/// Where it lies.
pub const CORNELL_SCENE_PATH: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/cornell-box.toml");

/// The shipped scene of the whole lecture.
pub const CAPSTONE_SCENE: &str = include_str!("../scenes/capstone.toml");

/// Where it lies.
pub const CAPSTONE_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/capstone.toml");
