//! Chapter 04 — depth of field: the integral over the lens, estimated.
//!
//! A pinhole camera sees everything sharp. A real lens gathers light over its aperture, and only
//! what lies on the focal plane comes to a point; the rest spreads over a disc that grows with the
//! lens radius `r`, which the lecture calls the radius of the circle of confusion.
//! The lecture builds the thin lens on the pinhole ([`thin_lens`]): each ray starts at a random
//! point of the aperture, drawn with one of chapter 02's disc samplers ([`lens`]), and aims at
//! the point of the focal plane that the pinhole's ray of the same film point reaches. The lens
//! point is a second 2-D dimension of each pixel sample, drawn by the workspace's sampler
//! (`drt_common::sampler`): independently, stratified with shuffled strata, or from scrambled
//! Sobol′ points. Scene files ([`scene_file`]) are chapter 03's with an `aperture` in the camera.
//!
//! References: M. Potmesil and I. Chakravarty, "A Lens and Aperture Camera Model for Synthetic
//! Image Generation", SIGGRAPH 1981; R. L. Cook, T. Porter and L. Carpenter, "Distributed Ray
//! Tracing", SIGGRAPH 1984; P. Shirley and K. Chiu, "A Low Distortion Map Between Disk and
//! Square", Journal of Graphics Tools 2(3), 1997; M. Pharr, W. Jakob and G. Humphreys,
//! *Physically Based Rendering*, 4th edition, 2023 (pbrt-v4), §5.2.3.

mod chapter;
pub mod experiment;
pub mod gallery;
pub mod lens;
pub mod scene_file;
pub mod thin_lens;

pub use chapter::{ABOUT, Args, DepthOfField, run};
