//! Chapter 06's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod choice;
mod dielectric;
mod fresnel;
mod furnace;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod scene_files;
mod slab_and_invisible_glass;
mod snapshots;
