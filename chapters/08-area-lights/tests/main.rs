//! Chapter 08's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod closed_forms;
mod feature_cost;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod penumbra;
mod reference;
mod scene_files;
mod snapshots;
