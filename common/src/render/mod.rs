//! The render loop's interfaces, which chapters implement: where in a pixel samples go
//! ([`PixelPattern`]), how they are weighted into pixels ([`Filter`], [`Film`]), and what
//! radiance a ray brings back ([`Integrator`]); and the loop that drives them ([`render`]).

mod clock;
mod film;
mod filter;
mod integrator;
mod pattern;
mod render_loop;
mod settings;
mod tiles;

pub use film::{Film, PixelRect};
pub use filter::Filter;
pub use integrator::Integrator;
pub use pattern::PixelPattern;
pub use render_loop::{RenderStats, render};
pub use settings::{DEFAULT_TILE_SIZE, RenderError, RenderOverrides, RenderSettings};
pub use tiles::tiles;
