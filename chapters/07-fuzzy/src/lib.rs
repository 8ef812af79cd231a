//! Chapter 07 — fuzzy reflection and refraction: the lecture's empirical model of surfaces that
//! are not quite smooth.
//!
//! A real mirror or pane of glass is never perfectly smooth. The lecture approximates it by
//! perturbing the ideal reflected or refracted direction within a blur disc of radius `g`
//! perpendicular to it ([`perturbation`]), drawn with chapter 02's disc sampler, and by ignoring a
//! perturbed ray that ends up on the wrong side of the surface.
//!
//! References: R. L. Cook, T. Porter and L. Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984
//! (gloss); P. Shirley, *Ray Tracing in One Weekend*, 2016 (fuzzy metal, the same rule).

pub mod perturbation;
