//! The chapter as a program of its own: a thin wrapper over [`ch08_area_lights::run`].

fn main() -> std::process::ExitCode {
    let args = ch08_area_lights::Args::parse_for("ch08-area-lights", ch08_area_lights::ABOUT);
    drt_common::cli::exit_code(ch08_area_lights::run(args))
}
