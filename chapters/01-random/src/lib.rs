//! Chapter 01 — random numbers: speed against evenness.
//!
//! Monte Carlo integration wants numbers ξ uniformly distributed in `[0, 1)`, and tuples of
//! them for higher dimensions. Pseudo-random generators trade speed against evenness: the
//! linear congruential generators ([`generators::Minstd`], [`generators::Randu`],
//! [`generators::Lcg64`]; Park & Miller 1988, Knuth TAOCP vol. 2) are a multiply and an add,
//! but their tuples lie on lattices (Marsaglia 1968); the Mersenne Twister (Matsumoto &
//! Nishimura 1998) and the small modern generators ([`generators::Pcg32`], O'Neill 2014;
//! [`generators::Xoshiro128PlusPlus`]) are even in many dimensions and still fast.
//!
//! [`evenness`] holds the tests that tell them apart, [`experiment`] the speed-against-error
//! experiment, [`figures`] the gallery, and [`cli`] the command line.

pub mod cli;
pub mod evenness;
pub mod experiment;
pub mod figures;
pub mod generators;

use std::path::{Path, PathBuf};

use drt_common::chapter::{Chapter, Experiment};
use drt_common::cli::Progress;

pub use cli::{Args, Command, run};

/// The chapter as the whole-workspace jobs see it.
pub struct Random;

impl Chapter for Random {
    fn crate_name(&self) -> &'static str {
        "ch01-random"
    }

    fn title(&self) -> &'static str {
        "Random numbers"
    }

    fn gallery_steps(&self) -> u64 {
        figures::FIGURES.len() as u64
    }

    fn gallery(&self, dir: &Path, progress: &Progress) -> anyhow::Result<Vec<PathBuf>> {
        figures::write_all(dir, progress)
    }

    fn experiment(&self, progress: &Progress) -> anyhow::Result<Experiment> {
        Ok(experiment::run(progress))
    }
}
