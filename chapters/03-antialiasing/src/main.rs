//! The chapter as a program of its own: a thin wrapper over [`ch03_antialiasing::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch03_antialiasing::run(ch03_antialiasing::Args::parse()))
}
