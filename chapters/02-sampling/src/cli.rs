//! The chapter's command line: `dump`, `figures` and `experiment`.

use std::io::{self, BufWriter, Write};

use anyhow::Context;
use clap::{Parser, Subcommand};
use drt_common::cli::ChapterJob;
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
    /// The jobs every chapter has: `figures` and `experiment`.
    #[command(flatten)]
    Job(ChapterJob),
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
        Command::Job(job) => job.run(&Sampling),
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
