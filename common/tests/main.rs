//! The common crate's integration tests. Every file here is a module of this one test binary, which
//! is linked once instead of once per file.

mod bvh;
mod render;
mod robustness;
mod sampler;
mod scene_format;
mod watertight;
mod whitted;
