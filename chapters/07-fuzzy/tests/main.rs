//! Chapter 07's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod fuzzy_surfaces;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod microfacet;
mod perturbation;
mod scene_files;
mod snapshots;
