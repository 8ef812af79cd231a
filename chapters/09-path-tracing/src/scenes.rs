//! The chapter's shipped scenes, which its gallery, experiment, reference and tests all read.

/// The Cornell box path traced.
pub const CORNELL_SCENE: &str = include_str!("../scenes/cornell-box-path.toml");

/// Where it lies.
pub const CORNELL_SCENE_PATH: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/cornell-box-path.toml");

/// Veach's figure: four lights of equal power over four plates from glossy to rough.
pub const VEACH_SCENE: &str = include_str!("../scenes/veach-mis.toml");

/// Where it lies.
pub const VEACH_SCENE_PATH: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/veach-mis.toml");

/// Chapter 08's capstone path traced.
pub const CAPSTONE_SCENE: &str = include_str!("../scenes/capstone-path.toml");

/// Where it lies.
pub const CAPSTONE_SCENE_PATH: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/scenes/capstone-path.toml");
