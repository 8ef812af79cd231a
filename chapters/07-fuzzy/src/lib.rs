//! Chapter 07 — fuzzy reflection and refraction: the lecture's empirical model of surfaces that
//! are not quite smooth.
//!
//! A real mirror or pane of glass is never perfectly smooth. The lecture approximates it by
//! perturbing the ideal reflected or refracted direction within a blur disc of radius `g`
//! perpendicular to it ([`perturbation`]), drawn with chapter 02's disc sampler, and by ignoring a
//! perturbed ray that ends up on the wrong side of the surface ([`fuzz`]), or, as measured here,
//! by drawing again. A fuzzy mirror ([`fuzzy_mirror`]) and frosted glass ([`fuzzy_glass`]) blur
//! chapter 03's mirror and chapter 06's glass this way; a GGX metal ([`rough_metal`],
//! [`microfacet`]) stands beside them as what comes next. Chapter 06's integrator traces them all
//! ([`material`]); one more strategy splits a camera ray into several perturbed rays at its first
//! fuzzy hit ([`integrator`]). Scene files ([`scene_file`]) are chapter 06's with `fuzz`.
//!
//! References: R. L. Cook, T. Porter and L. Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984
//! (gloss); P. Shirley, *Ray Tracing in One Weekend*, 2016 (fuzzy metal, the same rule).

mod chapter;
pub mod experiment;
pub mod furnace;
pub mod fuzz;
pub mod fuzzy_glass;
pub mod fuzzy_mirror;
pub mod gallery;
pub mod integrator;
pub mod material;
pub mod material_description;
pub mod microfacet;
pub mod perturbation;
pub mod rough_metal;
pub mod scene_file;
pub mod tracer;

pub use chapter::{ABOUT, Args, Fuzzy, run};
