//! The chapters, in lecture order: the one list that the whole-workspace jobs walk.

use drt_common::chapter::Chapter;

/// Every chapter of the workspace, in lecture order.
pub const CHAPTERS: &[&dyn Chapter] = &[
    &ch01_random::Random,
    &ch02_sampling::Sampling,
    &ch03_antialiasing::AntiAliasing,
    &ch04_depth_of_field::DepthOfField,
    &ch05_motion_blur::MotionBlur,
    &ch06_refraction::Refraction,
    &ch07_fuzzy::Fuzzy,
    &ch08_area_lights::AreaLights,
];
