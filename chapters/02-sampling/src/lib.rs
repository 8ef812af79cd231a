//! Chapter 02 — shape sampling: naive against uniform.
//!
//! The lecture's estimate `R = ∫_D f(x) dx ≈ (|D|/n)·Σ f(x_i)` holds only when the `x_i` are
//! uniform in D. This crate samples the lecture's shapes (parallelogram, triangle by folding,
//! disc naive and uniform, Shirley & Chiu's concentric disc) and the directions later chapters
//! need (sphere, hemisphere, cosine-weighted hemisphere), checks each against its density with a
//! χ² test, and measures what the naive disc's clustering costs: a bias that no sample count
//! removes.
//!
//! References: P. Shirley and K. Chiu, "A Low Distortion Map Between Disk and Square", Journal of
//! Graphics Tools 2(3), 1997; M. Pharr, W. Jakob and G. Humphreys, *Physically Based Rendering:
//! From Theory to Implementation*, 4th edition, 2023 (pbrt-v4), whose sampler names this crate
//! follows.

mod chapter;
mod cli;
pub mod demo;
pub mod experiment;
pub mod gallery;
mod shape_name;
pub mod shapes;

pub use chapter::Sampling;
pub use cli::{Args, Command, dump_csv, run};
pub use shape_name::ShapeName;
