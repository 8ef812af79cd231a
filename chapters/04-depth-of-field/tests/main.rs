//! Chapter 04's integration tests. Every file here is a module of this one test binary, which is
//! linked once instead of once per file.

mod circle_of_confusion;
mod held_back; // held back from hand-outs: drt assignment leaves this module out
mod scene_files;
mod snapshots;
mod thin_lens;
