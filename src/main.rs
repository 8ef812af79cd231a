//! `drt`: every chapter of the distribution ray tracer as one command, plus the jobs that span the
//! whole workspace (the gallery of figures, the speed-against-error report, assignments).

mod assignment;
mod book;
mod chapters;
mod gallery;
mod render;
mod report;

use std::path::PathBuf;

use clap::{FromArgMatches, Subcommand};

use crate::chapters::CHAPTERS;

/// The jobs that span the whole workspace, beside the chapters' own subcommands.
#[derive(Debug, Subcommand)]
enum Job {
    /// Write every chapter's figures into a folder.
    Gallery {
        /// The folder that receives one sub-folder per chapter.
        #[arg(long, default_value = "out")]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
        /// Only this chapter, by number (`03`) or crate name; repeat for several. Every chapter
        /// without it.
        #[arg(long = "chapter", value_name = "CHAPTER")]
        chapters: Vec<String>,
    },
    /// Run every chapter's speed-against-error experiment: CSV, plot and table per chapter.
    Report {
        /// The folder that receives the CSV files, plots and `report.md`.
        #[arg(long)]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
        /// Only this chapter, by number (`03`) or crate name; repeat for several. Every chapter
        /// without it.
        #[arg(long = "chapter", value_name = "CHAPTER")]
        chapters: Vec<String>,
    },
    /// Render a scene file, in the newest chapter's format, into an image.
    Render(drt_common::cli::SceneRenderArgs),
    /// Write a student copy with a chapter's solution regions stubbed, or check that each is tested.
    Assignment(assignment::Args),
    /// Make the book: every figure, the report and the interactive figures, then mdBook; says
    /// what to install when a tool is missing.
    Book(book::Args),
}

/// `drt`: one subcommand per chapter, in lecture order, then the jobs.
fn command() -> clap::Command {
    let chapters = CHAPTERS.iter().map(|chapter| chapter.command());
    let drt = clap::Command::new("drt")
        .subcommand_required(true)
        .subcommands(chapters);
    // After the jobs, whose own doc would otherwise describe the command.
    Job::augment_subcommands(drt)
        .version(env!("CARGO_PKG_VERSION"))
        .about(env!("CARGO_PKG_DESCRIPTION"))
}

fn main() -> std::process::ExitCode {
    let matches = command().get_matches();
    let chapter = matches.subcommand().and_then(|(name, arguments)| {
        let chapter = CHAPTERS
            .iter()
            .find(|chapter| chapter.command().get_name() == name)?;
        Some((chapter, arguments))
    });
    drt_common::cli::exit_code(match chapter {
        Some((chapter, arguments)) => chapter.run_command(arguments),
        None => match Job::from_arg_matches(&matches) {
            Ok(job) => run(job),
            Err(error) => error.exit(),
        },
    })
}

/// Runs one of the workspace's jobs.
fn run(job: Job) -> anyhow::Result<()> {
    match job {
        Job::Gallery {
            out,
            quiet,
            chapters,
        } => gallery::run(&out, quiet, &chapters),
        Job::Report {
            out,
            quiet,
            chapters,
        } => report::run(&out, quiet, &chapters),
        Job::Render(args) => render::run(args),
        Job::Assignment(args) => assignment::run(args),
        Job::Book(args) => book::run(&args),
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn every_chapter_and_job_is_a_subcommand_of_its_own_name() {
        let command = super::command();
        command.clone().debug_assert();
        let names: Vec<&str> = command.get_subcommands().map(|s| s.get_name()).collect();
        let chapters = super::CHAPTERS.len();
        assert_eq!(names[..chapters].first(), Some(&"random"), "{names:?}");
        assert_eq!(
            &names[chapters..],
            ["gallery", "report", "render", "assignment", "book"],
            "{names:?}"
        );
    }
}
