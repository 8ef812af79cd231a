//! The `drt` command's integration tests. Every file here is a module of this one test binary,
//! which is linked once instead of once per file.

mod assignment;
mod bit_identity;
mod book;
mod book_command;
mod cli;
mod jobs;
mod render;
mod render_motion_blur;
mod scene_mutations;
