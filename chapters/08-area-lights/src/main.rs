//! The chapter as a program of its own: a thin wrapper over [`ch08_area_lights::run`].

use clap::Parser;

fn main() -> std::process::ExitCode {
    drt_common::cli::exit_code(ch08_area_lights::run(ch08_area_lights::Args::parse()))
}
