//! Chapter 03's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod cli;
mod coverage;
mod experiment;
mod film;
mod filtered_reference;
mod filters;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod patterns;
mod pinhole;
mod refine;
mod scene_files;
mod snapshots;
mod supported_range;
mod throughput;
