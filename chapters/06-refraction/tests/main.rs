//! Chapter 06's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod choice;
mod dielectric;
mod fresnel;
mod furnace;
mod scene_files;
mod slab_and_invisible_glass;
mod snapshots;
