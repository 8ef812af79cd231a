//! The chapter as a program of its own: a thin wrapper over [`ch06_refraction::run`].

fn main() -> std::process::ExitCode {
    let args = ch06_refraction::Args::parse_for("ch06-refraction", ch06_refraction::ABOUT);
    drt_common::cli::exit_code(ch06_refraction::run(args))
}
