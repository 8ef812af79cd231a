//! The render loop's interfaces, which chapters implement: where in a pixel samples go
//! ([`PixelPattern`]), how they are weighted into pixels ([`Filter`], [`Film`]), and what
//! radiance a ray brings back ([`Integrator`]).

mod film;
mod filter;
mod integrator;
mod pattern;

pub use film::{Film, PixelRect};
pub use filter::Filter;
pub use integrator::Integrator;
pub use pattern::PixelPattern;
