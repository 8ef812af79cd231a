//! Chapter 08 — area lights and soft shadows.
//!
//! Real lights have an area. The light an area sends to a surface point is an integral over it,
//! `E = ∫_A L · V(x, y) · cos θ_x · cos θ_y / |x − y|² dA`, which the lecture estimates by a
//! point `y` drawn on the light ([`area_shape`], on chapter 02's samplers) and the geometry term
//! ([`geometry_term`]); a sphere may be drawn over the cone of directions it fills instead
//! ([`cone`]). An [`area_light`] takes several such samples per shading point. Points of the
//! penumbra see part of the light: soft shadows, sharp for a small light and wide for a large one.
//!
//! References: R. L. Cook, T. Porter and L. Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984;
//! P. Shirley, C. Wang and K. Zimmerman, "Monte Carlo Techniques for Direct Lighting
//! Calculations", ACM TOG 15(1), 1996; M. Pharr, W. Jakob and G. Humphreys, *Physically Based
//! Rendering*, 4th edition, 2023, §12.2 (area lights) and §6.2 (sampling shapes).

pub mod area_light;
pub mod area_shape;
mod chapter;
mod cli;
pub mod cone;
pub mod emitter;
pub mod experiment;
pub mod feature_cost;
pub mod gallery;
pub mod geometry_term;
pub mod light_description;
pub mod material;
pub mod material_description;
pub mod reference;
pub mod scene_file;
pub mod scene_light;
pub mod scenes;
pub mod shadow_rays;
pub mod strategy;

pub use chapter::AreaLights;
pub use cli::{ABOUT, Args, Command, run};
