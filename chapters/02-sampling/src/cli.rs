//! The chapter's command line: `dump`, `figures` and `experiment`.

use std::io::{self, BufWriter, Write};
use std::path::PathBuf;

use anyhow::Context;
use clap::{Parser, Subcommand};
use drt_common::chapter::Chapter;
use drt_common::cli::{Progress, ensure_folder};
use drt_common::experiment::{efficiency_table, write_experiment_files};
use drt_common::rng::{UnitInterval, stream_rng};

use crate::demo::{DemoPoint, DemoShapes};
use crate::{Sampling, ShapeName};

/// Chapter 02: sampling points on shapes.
#[derive(Debug, Parser)]
#[command(
    name = "ch02-sampling",
    about = "Shape sampling: naive against uniform"
)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The chapter's commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print samples of a shape as CSV: `x,y` for the plane shapes (the parallelogram and
    /// triangle on (0,0), (2,0), (1,1); the discs on the unit disc), `x,y,z` for directions.
    Dump {
        /// The sampler.
        #[arg(long, value_enum)]
        shape: ShapeName,
        /// The seed of the stream of uniforms, `stream_rng(seed, [])`.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// How many samples.
        #[arg(long, default_value_t = 1000)]
        count: u64,
    },
    /// Write the chapter's figures (SVG) into a folder.
    Figures {
        /// The folder, created if needed.
        #[arg(long)]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Run the speed-against-error experiment; write CSV, Markdown table and SVG plot.
    Experiment {
        /// The folder, created if needed.
        #[arg(long)]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
    },
}

/// Runs the chapter's command line.
///
/// # Errors
/// When a folder or file cannot be written, or standard output fails (other than by a closed
/// pipe, which ends the dump quietly).
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Dump { shape, seed, count } => {
            let mut out = BufWriter::new(io::stdout().lock());
            match dump_csv(shape, seed, count, &mut out).and_then(|()| out.flush()) {
                Err(e) if e.kind() != io::ErrorKind::BrokenPipe => {
                    Err(e).context("cannot write the samples to standard output")
                }
                _ => Ok(()),
            }
        }
        Command::Figures { out, quiet } => {
            ensure_folder(&out)?;
            let chapter = Sampling;
            let progress = Progress::new(chapter.gallery_steps(), "figures", quiet);
            let written = chapter.gallery(&out, &progress)?;
            progress.finish();
            println!("wrote {} figures into {}", written.len(), out.display());
            Ok(())
        }
        Command::Experiment { out, quiet } => {
            ensure_folder(&out)?;
            let progress = Progress::new(0, "experiment", quiet);
            let experiment = Sampling.experiment(&progress)?;
            progress.finish();
            write_experiment_files(&out, &Sampling, &experiment)?;
            print!("{}", efficiency_table(&experiment.measurements));
            Ok(())
        }
    }
}

/// Writes `count` samples of `shape` as CSV to `out`: the header `x,y` (or `x,y,z` for
/// directions), then one sample per line, from the uniforms of `stream_rng(seed, &[])`.
///
/// # Errors
/// When `out` fails.
pub fn dump_csv(shape: ShapeName, seed: u64, count: u64, out: &mut impl Write) -> io::Result<()> {
    let shapes = DemoShapes::new();
    let mut rng = stream_rng(seed, &[]);
    writeln!(out, "{}", if shape.is_planar() { "x,y" } else { "x,y,z" })?;
    for _ in 0..count {
        match shapes.sample(shape, rng.unit_pair()) {
            DemoPoint::Plane(p) => writeln!(out, "{},{}", p.x, p.y)?,
            DemoPoint::Direction(w) => writeln!(out, "{},{},{}", w.x, w.y, w.z)?,
        }
    }
    Ok(())
}
