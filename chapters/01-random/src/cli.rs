//! The chapter's command line: `dump`, `evenness`, `figures` and `experiment`.

use std::io::{BufWriter, ErrorKind, Write};

use clap::{Parser, Subcommand};
use drt_common::cli::ChapterJob;

use crate::Random;
use crate::evenness::run_battery;
use crate::generators::{Generator, RngName};

/// Chapter 01: pseudo-random number generators.
#[derive(Debug, Parser)]
#[command(name = "ch01-random", about = "Random numbers: speed against evenness")]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The chapter's commands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print a generator's raw outputs, one decimal number per line.
    ///
    /// The first line is the first output, not the seed. MINSTD and RANDU have 31-bit outputs:
    /// they print their state x_n, which is their output by definition (RANDU seeded with 1
    /// prints 65539 first). The other generators print their 32-bit output word (mt19937
    /// seeded with 5489 prints 3499211612 first).
    Dump {
        /// The generator.
        #[arg(long, value_enum)]
        rng: RngName,
        /// The seed. minstd and minstd1993 need 1 ≤ seed < 2^31 − 1, randu an odd seed below
        /// 2^31, mt19937 a 32-bit seed; the others take any 64-bit seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// How many numbers to print.
        #[arg(long, default_value_t = 10)]
        count: u64,
    },
    /// Run the evenness tests on one generator: 1-D, 2-D and 3-D χ², and RANDU's planes.
    Evenness {
        /// The generator.
        #[arg(long, value_enum)]
        rng: RngName,
        /// The seed (the rules of `dump`).
        #[arg(long, default_value_t = 1)]
        seed: u64,
    },
    /// The jobs every chapter has: `figures` and `experiment`.
    #[command(flatten)]
    Job(ChapterJob),
}

/// Runs the chapter's command line.
///
/// # Errors
/// When a seed breaks its generator's rule, standard output fails (other than a closed pipe),
/// or a file cannot be written.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Dump { rng, seed, count } => dump(rng, seed, count),
        Command::Evenness { rng, seed } => {
            print!("{}", run_battery(rng, seed)?);
            Ok(())
        }
        Command::Job(job) => job.run(&Random),
    }
}

/// Prints `count` raw outputs of `name` seeded with `seed`; a closed pipe ends it quietly.
fn dump(name: RngName, seed: u64, count: u64) -> anyhow::Result<()> {
    let mut rng = name.build(seed)?;
    let stdout = std::io::stdout();
    let mut out = BufWriter::new(stdout.lock());
    let written = (0..count)
        .try_for_each(|_| writeln!(out, "{}", rng.next_raw()))
        .and_then(|()| out.flush());
    match written {
        Err(e) if e.kind() == ErrorKind::BrokenPipe => Ok(()),
        other => Ok(other?),
    }
}
