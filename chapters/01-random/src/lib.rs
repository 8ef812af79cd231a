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
//! experiment, [`gallery`] the figures, and [`cli`] the command line.

mod chapter;
pub mod cli;
pub mod evenness;
pub mod experiment;
pub mod gallery;
pub mod generators;

pub use chapter::Random;
pub use cli::{Args, Command, run};
