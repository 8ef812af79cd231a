//! Chapter 09's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod densities;
mod depth_zero;
mod estimators;
mod finite;
mod furnace;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod reference;
mod scene_files;
mod scenes;
mod snapshots;
