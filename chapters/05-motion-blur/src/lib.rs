//! Chapter 05 — motion blur: the integral over the shutter interval, estimated.
//!
//! A real camera's shutter is open from `t0` to `t1`, and what moves meanwhile is smeared along
//! its path. Each ray gets a time `t = t0 + (t1 − t0)·ξ` ([`shutter`], [`camera`]); shapes that
//! move are intersected where they are at the ray's time ([`moving`]), found through a BVH over
//! their boxes swept over the shutter ([`geometry`]). Against this smooth estimate, the lecture
//! sets the segmented one ([`strobe`]): a constant random time per image, several images
//! superimposed, each with an index of its own. Scene files ([`scene_file`]) are chapter 04's
//! with a `[shutter]` and `[[moving]]` shapes; a scene in which nothing moves renders exactly as
//! in chapter 04.
//!
//! References: R. L. Cook, T. Porter and L. Carpenter, "Distributed Ray Tracing", SIGGRAPH 1984;
//! M. Pharr, W. Jakob and G. Humphreys, *Physically Based Rendering*, 4th edition, 2023
//! (pbrt-v4), §5.1 (the camera's shutter) and §3.10 (animated transformations and their
//! bounds).

pub mod camera;
mod chapter;
pub mod edge;
pub mod experiment;
pub mod gallery;
pub mod geometry;
pub mod moving;
pub mod render;
pub mod scene_file;
pub mod shutter;
pub mod strobe;
pub mod tables;
pub mod tracer;
pub mod world;

pub use chapter::{ABOUT, Args, MotionBlur, run};
