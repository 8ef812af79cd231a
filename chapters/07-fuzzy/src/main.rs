//! The chapter as a program of its own: a thin wrapper over [`ch07_fuzzy::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch07_fuzzy::run(ch07_fuzzy::Args::parse()))
}
