//! The interfaces of the render loop that chapters implement: where in a pixel samples go
//! ([`PixelPattern`]) and how they are weighted into pixels ([`Filter`]).

mod filter;
mod pattern;

pub use filter::Filter;
pub use pattern::PixelPattern;
