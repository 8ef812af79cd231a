//! What every chapter of the distribution ray tracer stands on and that is not the lecture's
//! subject: deterministic RNG streams, bits-to-float conversion, statistics, atomic output of
//! images, plots and tables, the speed-against-error bookkeeping, the command-line conventions,
//! and the renderer: rays and shapes, the BVH, robust ray offsets, the interfaces chapters
//! implement (camera, pixel pattern, filter, film, material, light, integrator), the parallel
//! deterministic render loop, the world a scene is built into, the base Whitted integrator and
//! scene files.
//!
//! Chapters extend this crate through its traits; they do not edit it for their own sake.

pub mod accel;
pub mod camera;
pub mod chapter;
pub mod cli;
pub mod experiment;
pub mod geometry;
pub mod input;
pub mod integrator;
pub mod light;
pub mod limits;
pub mod material;
pub mod output;
pub mod render;
pub mod rng;
pub mod sampler;
pub mod scene;
pub mod shapes;
pub mod stats;
pub mod world;

/// The math library of the workspace, re-exported so every chapter uses the same version.
pub use glam;
/// The RNG traits of the workspace (rand's core), re-exported for the same reason.
pub use rand_core;
