//! The chapter as a program of its own: a thin wrapper over [`ch06_refraction::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch06_refraction::run(ch06_refraction::Args::parse()))
}
