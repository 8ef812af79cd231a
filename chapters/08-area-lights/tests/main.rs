//! Chapter 08's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod closed_forms;
mod feature_cost;
mod penumbra;
mod reference;
mod scene_files;
mod snapshots;
