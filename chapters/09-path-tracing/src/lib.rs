//! Chapter 09 — path tracing: the rendering equation.
//!
//! The lecture ends where Cook's distribution ray tracing ends: light that arrives at a surface
//! straight from a light source, and the mirror's and glass's rays. Kajiya's rendering equation
//! (1986) carries light from every surface to every other: the light leaving a surface is what
//! it emits and what it reflects of the light leaving all the others. A path estimates it by one
//! direction at each surface, drawn from the surface's own lobe ([`lobes`], on chapter 02's
//! cosine-weighted hemisphere and chapter 07's microfacets), its throughput the product of the
//! bounces' `f·cos θ / p` ([`integrator`]).
//!
//! The light arriving straight from the light sources is found three ways ([`estimator`]): by
//! the lobe's rays alone, by chapter 08's light samples ([`next_event`]), or by both weighed by
//! the power heuristic ([`mis`]), which needs both densities — the light's of a direction the
//! lobe drew ([`light_density`]) and the lobe's of a direction the light drew ([`scattering`]).
//! Paths end at the depth cap or by chapter 06's Russian roulette.
//!
//! References: J. T. Kajiya, "The Rendering Equation", SIGGRAPH 1986; E. Veach and L. J. Guibas,
//! "Optimally Combining Sampling Techniques for Monte Carlo Rendering", SIGGRAPH 1995; E. Veach,
//! *Robust Monte Carlo Methods for Light Transport Simulation*, PhD thesis, Stanford, 1997,
//! ch. 9; M. Pharr, W. Jakob and G. Humphreys, *Physically Based Rendering*, 4th edition, 2023,
//! §13 (path tracing) and §2.2.3 (MIS).

mod chapter;
mod cli;
pub mod estimator;
pub mod experiment;
pub mod gallery;
pub mod integrator;
pub mod light_density;
pub mod light_surface;
pub mod lobes;
pub mod material;
pub mod material_description;
pub mod mis;
pub mod mitsuba;
pub mod next_event;
pub mod reference;
pub mod roulette;
pub mod scattering;
pub mod scene_file;
pub mod scenes;
pub mod strategy;
pub mod tracer;

pub use chapter::PathTracing;
pub use cli::{ABOUT, Args, Command, run};
