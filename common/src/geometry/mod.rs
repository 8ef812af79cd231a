//! Rays and what they hit: the geometry every rendering chapter traces.
//!
//! A [`Ray`] meets a shape in a [`Hit`]; [`Bounds3`] boxes a shape for the acceleration
//! structure; [`offset_ray_origin`] and [`spawn_ray`] start secondary rays off a surface without
//! hitting it again (Wächter & Binder 2019).

mod bounds;
mod hit;
mod offset;
mod ray;
mod unit;

pub use bounds::Bounds3;
pub use hit::{Hit, Intersection};
pub use offset::{
    SHADOW_EPSILON, offset_ray_origin, spawn_ray, spawn_ray_to, spawn_ray_to_surface,
};
pub use ray::Ray;
pub use unit::unit_vector;
