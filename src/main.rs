//! `drt`: every chapter of the distribution ray tracer as one command, plus the jobs that span the
//! whole workspace (the gallery of figures, the speed-against-error report, assignments).

mod assignment;
mod book;
mod chapters;
mod gallery;
mod render;
mod report;

use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// Distribution ray tracing, step by step.
#[derive(Debug, Parser)]
#[command(name = "drt", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Chapter 01: random numbers, speed against evenness.
    Random(ch01_random::Args),
    /// Chapter 02: sampling shapes, naive against uniform.
    Sampling(ch02_sampling::Args),
    /// Chapter 03: anti-aliasing with pixel filters.
    Antialiasing(ch03_antialiasing::Args),
    /// Chapter 04: depth of field with the thin lens.
    DepthOfField(ch04_depth_of_field::Args),
    /// Chapter 05: motion blur over the shutter interval.
    MotionBlur(ch05_motion_blur::Args),
    /// Chapter 06: reflection and refraction, with a random choice of ray.
    Refraction(ch06_refraction::Args),
    /// Chapter 07: fuzzy reflection and refraction.
    Fuzzy(ch07_fuzzy::Args),
    /// Chapter 08: area lights and soft shadows.
    AreaLights(ch08_area_lights::Args),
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
    /// Render a scene file (the newest chapter's format: chapter 08's) into an image.
    Render(drt_common::cli::SceneRenderArgs),
    /// Write a student copy with a chapter's solution regions stubbed, or check that each is tested.
    Assignment(assignment::Args),
    /// Make the book: every figure, the report and the interactive figures, then mdBook; says
    /// what to install when a tool is missing.
    Book(book::Args),
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    drt_common::cli::exit_code(match cli.command {
        Command::Random(args) => ch01_random::run(args),
        Command::Sampling(args) => ch02_sampling::run(args),
        Command::Antialiasing(args) => ch03_antialiasing::run(args),
        Command::DepthOfField(args) => ch04_depth_of_field::run(args),
        Command::MotionBlur(args) => ch05_motion_blur::run(args),
        Command::Refraction(args) => ch06_refraction::run(args),
        Command::Fuzzy(args) => ch07_fuzzy::run(args),
        Command::AreaLights(args) => ch08_area_lights::run(args),
        Command::Gallery {
            out,
            quiet,
            chapters,
        } => gallery::run(&out, quiet, &chapters),
        Command::Report {
            out,
            quiet,
            chapters,
        } => report::run(&out, quiet, &chapters),
        Command::Render(args) => render::run(args),
        Command::Assignment(args) => assignment::run(args),
        Command::Book(args) => book::run(&args),
    })
}
