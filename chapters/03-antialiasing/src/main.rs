//! The chapter as a program of its own: a thin wrapper over [`ch03_antialiasing::run`].

fn main() -> std::process::ExitCode {
    let args = ch03_antialiasing::Args::parse_for("ch03-antialiasing", ch03_antialiasing::ABOUT);
    drt_common::cli::exit_code(ch03_antialiasing::run(args))
}
