//! The chapter as a program of its own: a thin wrapper over [`ch01_random::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch01_random::run(ch01_random::Args::parse()))
}
