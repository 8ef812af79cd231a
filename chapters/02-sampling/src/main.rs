//! The chapter as a program of its own: a thin wrapper over [`ch02_sampling::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch02_sampling::run(ch02_sampling::Args::parse()))
}
