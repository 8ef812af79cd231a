//! Chapter 02's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod boundaries;
mod chi_square;
mod cli;
mod densities;
mod experiment;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod snapshots;
