//! The chapter as a program of its own: a thin wrapper over [`ch04_depth_of_field::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch04_depth_of_field::run(ch04_depth_of_field::Args::parse()))
}
