//! The chapter's command line: `dump`, `evenness`, `figures` and `experiment`.

use std::io::{BufWriter, ErrorKind, Write};
use std::path::{Path, PathBuf};

use clap::{Parser, Subcommand};
use drt_common::chapter::Chapter;
use drt_common::cli::{Progress, ensure_folder};
use drt_common::experiment::{efficiency_table, write_experiment_files};

use crate::evenness::run_battery;
use crate::generators::{Generator, RngName};
use crate::{Random, figures};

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
    /// Write the chapter's figures (SVG) into a folder.
    Figures {
        /// The folder for the figures (created if needed).
        #[arg(long)]
        out: PathBuf,
        /// Show no progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Run the speed-against-error experiment; write its CSV, plot and table into a folder.
    Experiment {
        /// The folder for ch01-random.csv, .svg and .md (created if needed).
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
/// When a seed breaks its generator's rule, standard output fails (other than a closed pipe),
/// or a file cannot be written.
pub fn run(args: Args) -> anyhow::Result<()> {
    match args.command {
        Command::Dump { rng, seed, count } => dump(rng, seed, count),
        Command::Evenness { rng, seed } => {
            print!("{}", run_battery(rng, seed)?);
            Ok(())
        }
        Command::Figures { out, quiet } => write_figures(&out, quiet),
        Command::Experiment { out, quiet } => run_experiment(&out, quiet),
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

fn write_figures(out: &Path, quiet: bool) -> anyhow::Result<()> {
    ensure_folder(out)?;
    let progress = Progress::new(figures::FIGURES.len() as u64, "ch01-random figures", quiet);
    let written = figures::write_all(out, &progress)?;
    progress.finish();
    println!("wrote {} figures into {}", written.len(), out.display());
    Ok(())
}

fn run_experiment(out: &Path, quiet: bool) -> anyhow::Result<()> {
    ensure_folder(out)?;
    let progress = Progress::new(0, "ch01-random experiment", quiet);
    let result = Random.experiment(&progress)?;
    progress.finish();
    write_experiment_files(out, &Random, &result)?;
    print!("{}", efficiency_table(&result.measurements));
    Ok(())
}
