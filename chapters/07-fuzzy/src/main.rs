//! The chapter as a program of its own: a thin wrapper over [`ch07_fuzzy::run`].

fn main() -> std::process::ExitCode {
    let args = ch07_fuzzy::Args::parse_for("ch07-fuzzy", ch07_fuzzy::ABOUT);
    drt_common::cli::exit_code(ch07_fuzzy::run(args))
}
