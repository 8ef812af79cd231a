//! The chapter as a program of its own: a thin wrapper over [`ch05_motion_blur::run`].

fn main() -> std::process::ExitCode {
    let args = ch05_motion_blur::Args::parse_for("ch05-motion-blur", ch05_motion_blur::ABOUT);
    drt_common::cli::exit_code(ch05_motion_blur::run(args))
}
