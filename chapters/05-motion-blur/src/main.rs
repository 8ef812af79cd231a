//! The chapter as a program of its own: a thin wrapper over [`ch05_motion_blur::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch05_motion_blur::run(ch05_motion_blur::Args::parse()))
}
