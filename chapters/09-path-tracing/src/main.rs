//! The chapter as a program of its own: a thin wrapper over [`ch09_path_tracing::run`].

fn main() -> std::process::ExitCode {
    let args = ch09_path_tracing::Args::parse_for("ch09-path-tracing", ch09_path_tracing::ABOUT);
    drt_common::cli::exit_code(ch09_path_tracing::run(args))
}
