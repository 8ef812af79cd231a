//! Rays and what they hit: the geometry every rendering chapter traces.

mod ray;

pub use ray::Ray;
