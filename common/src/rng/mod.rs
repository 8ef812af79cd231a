//! Random numbers as the renderer consumes them: one deterministic stream per purpose, and a
//! conversion of raw bits to floats in `[0, 1)` that can never return 1.

mod stream;
mod unit;

pub use stream::{StreamRng, stream_key, stream_rng};
pub use unit::{
    ONE_MINUS_EPSILON, UnitInterval, unit_f32_from_u32, unit_f64_from_u32, unit_f64_from_u64,
};
