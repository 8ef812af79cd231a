//! Chapter 06 — reflection and refraction: glass, and a random choice of the ray to trace.
//!
//! A dielectric interface splits a ray in two: a reflected ray, which carries the Fresnel
//! reflectance `R` of the light ([`fresnel`]), and a refracted one, bent by Snell's law
//! ([`refraction`]), which carries the rest. Tracing both at every surface makes a tree of rays
//! that grows as `2^depth`; the lecture picks one at random instead and compensates for the
//! choice ([`choice`]). Which side of the surface a ray arrives on decides the ratio of indices
//! it sees ([`interface`]); a [`dielectric`] puts them together, and the [`integrator`] traces
//! its rays among chapter 03's materials ([`material`]), asking each surface whether it is shaded or
//! only sends the path on ([`surface`]). Russian roulette ends paths without bias
//! ([`roulette`]). Scene files ([`scene_file`]) are chapter 05's with glass among the
//! materials; chapter 05's renders serve them through a [`tracer`] of glass.
//!
//! References: A. Glassner, *An Introduction to Ray Tracing*, 1989, ch. 4 (Snell and Fresnel);
//! C. Schlick, "An Inexpensive BRDF Model for Physically-based Rendering", Computer Graphics
//! Forum 13(3), 1994; M. Pharr, W. Jakob and G. Humphreys, *Physically Based Rendering*, 4th
//! edition, 2023 (pbrt-v4), §9.3 (specular reflection and transmission) and §9.5 (the Fresnel
//! equations).

mod chapter;
pub mod choice;
pub mod counting;
pub mod dielectric;
pub mod experiment;
pub mod fresnel;
pub mod gallery;
pub mod integrator;
pub mod interface;
pub mod material;
pub mod material_description;
pub mod refraction;
pub mod roulette;
pub mod scene_file;
pub mod surface;
pub mod tracer;

pub use chapter::{ABOUT, Args, Refraction, run};
