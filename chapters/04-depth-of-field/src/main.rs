//! The chapter as a program of its own: a thin wrapper over [`ch04_depth_of_field::run`].

fn main() -> std::process::ExitCode {
    let args =
        ch04_depth_of_field::Args::parse_for("ch04-depth-of-field", ch04_depth_of_field::ABOUT);
    drt_common::cli::exit_code(ch04_depth_of_field::run(args))
}
