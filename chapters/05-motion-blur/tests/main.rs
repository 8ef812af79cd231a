//! Chapter 05's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod motion_geometry;
mod moving_edge;
mod scene_files;
mod secondary_rays;
mod snapshots;
mod strobed_instants;
