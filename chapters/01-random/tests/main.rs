//! Chapter 01's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod cli;
mod evenness;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod reference_crates;
mod snapshots;
