//! Chapter 03 — anti-aliasing: the integral over the pixel, estimated.
//!
//! One ray through each pixel centre samples the image at a grid of points, and whatever varies
//! faster than the grid aliases: jagged edges, false patterns. The lecture replaces the sample by
//! the integral over the pixel area, estimated with offsets `(x + ξ1, y + ξ2)` in the pixel
//! ([`pattern`]), and weights the samples into pixels with a reconstruction filter ([`filter`],
//! [`film`]): `L = Σ f(ξ_i)·L(ξ_i) / Σ f(ξ_i)`. The rays come from the lecture's pinhole camera
//! ([`pinhole`]); the test scenes are a textured plane ([`scene`]) whose exact box-filtered
//! pixels follow from [`coverage`]; [`experiment`] measures error against samples per pixel;
//! [`refine`] spends more samples in the pixels that two pilots find noisiest.
//!
//! References: R. L. Cook, "Stochastic Sampling in Computer Graphics", ACM Transactions on
//! Graphics 5(1), 1986; D. P. Mitchell and A. N. Netravali, "Reconstruction Filters in Computer
//! Graphics", SIGGRAPH 1988; P. Shirley, "Discrepancy as a Quality Measure for Sample
//! Distributions", Eurographics 1991; T. Kollig and A. Keller, "Efficient Multidimensional
//! Sampling", Eurographics 2002; M. Pharr, W. Jakob and G. Humphreys, *Physically Based
//! Rendering*, 4th edition, 2023 (pbrt-v4).

mod chapter;
mod cli;
pub mod coverage;
pub mod experiment;
pub mod film;
pub mod filter;
pub mod gallery;
pub mod pattern;
pub mod pinhole;
pub mod refine;
pub mod scene;
pub mod scene_file;

pub use chapter::AntiAliasing;
pub use cli::{ABOUT, Args, Command, run};
