//! Pixel reconstruction filters: the weights `f` of the lecture's weighted average
//! `L = Σ f(ξ_i)·L(ξ_i) / Σ f(ξ_i)`.
//!
//! Every filter here is separable, `f(x, y) = f₁(x)·f₁(y)`, and zero outside its radius:
//! [`BoxFilter`] (the plain average), [`Tent`], a truncated [`Gaussian`], Mitchell and
//! Netravali's cubic ([`Mitchell`]; "Reconstruction Filters in Computer Graphics", SIGGRAPH
//! 1988) and the windowed sinc [`Lanczos`]. The last two have negative lobes, which sharpen but
//! can make `Σ f` tiny: the film guards against that ([`crate::film`]). Radii and defaults
//! follow pbrt-v4 (`filters.h`).

mod box_filter;
mod gaussian;
mod lanczos;
mod mitchell;
mod tent;

pub use box_filter::BoxFilter;
pub use gaussian::{Gaussian, erf};
pub use lanczos::Lanczos;
pub use mitchell::Mitchell;
pub use tent::Tent;

use clap::ValueEnum;
use drt_common::render::Filter;
use glam::Vec2;

/// A separable filter, `f(x, y) = f₁(x)·f₁(y)`: its two 1-D factors at once. The film evaluates
/// them once per column and once per row that a sample reaches, instead of `f` once per pixel.
pub trait Separable: Filter {
    /// `(f₁(x), f₁(y))` for `offset = (x, y)`: the weight along each axis, whose product is
    /// [`Filter::evaluate`].
    #[must_use]
    fn axis_weights(&self, offset: Vec2) -> Vec2;

    /// Whether some weight is negative (Mitchell–Netravali, Lanczos). Only for such a filter
    /// does the film keep the sums of `|f|` that guard its weighted average: for the others they
    /// are the plain sums, term by term.
    #[must_use]
    fn has_negative_lobes(&self) -> bool;
}

/// `f(x, y)` of a separable filter, the product of its two factors.
#[must_use]
pub fn product_of_axes(filter: &impl Separable, offset: Vec2) -> f32 {
    let w = filter.axis_weights(offset);
    w.x * w.y
}

/// What every filter of the chapter offers besides [`Filter`]: its integral.
pub trait FilterIntegral: Filter {
    /// `∫∫ f(x, y) dx dy` over the support, in pixels². The weighted average divides by `Σ f`,
    /// so a filter need not integrate to 1; the integral says how it compares with the box.
    #[must_use]
    fn integral(&self) -> f64;
}

/// A filter, by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum FilterName {
    /// The box over one pixel, radius 1/2: the plain average.
    Box,
    /// The tent (bilinear) filter, radius 1.
    Tent,
    /// A Gaussian with σ = 1/2, truncated at radius 3/2 and lowered to reach 0 there.
    Gaussian,
    /// Mitchell–Netravali with B = C = 1/3, radius 2.
    Mitchell,
    /// Lanczos: a sinc windowed by a sinc three times as wide, radius 3.
    Lanczos,
}

impl FilterName {
    /// Every filter, from the narrowest support to the widest.
    pub const ALL: [Self; 5] = [
        Self::Box,
        Self::Tent,
        Self::Gaussian,
        Self::Mitchell,
        Self::Lanczos,
    ];

    /// The name as the command line spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Box => "box",
            Self::Tent => "tent",
            Self::Gaussian => "gaussian",
            Self::Mitchell => "mitchell",
            Self::Lanczos => "lanczos",
        }
    }

    /// The filter with its default parameters.
    #[must_use]
    pub fn build(self) -> AnyFilter {
        match self {
            Self::Box => AnyFilter::Box(BoxFilter::default()),
            Self::Tent => AnyFilter::Tent(Tent::default()),
            Self::Gaussian => AnyFilter::Gaussian(Gaussian::default()),
            Self::Mitchell => AnyFilter::Mitchell(Mitchell::default()),
            Self::Lanczos => AnyFilter::Lanczos(Lanczos::default()),
        }
    }
}

impl std::fmt::Display for FilterName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Any of the chapter's filters, chosen at run time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AnyFilter {
    /// See [`BoxFilter`].
    Box(BoxFilter),
    /// See [`Tent`].
    Tent(Tent),
    /// See [`Gaussian`].
    Gaussian(Gaussian),
    /// See [`Mitchell`].
    Mitchell(Mitchell),
    /// See [`Lanczos`].
    Lanczos(Lanczos),
}

impl Filter for AnyFilter {
    fn radius(&self) -> Vec2 {
        match self {
            Self::Box(f) => f.radius(),
            Self::Tent(f) => f.radius(),
            Self::Gaussian(f) => f.radius(),
            Self::Mitchell(f) => f.radius(),
            Self::Lanczos(f) => f.radius(),
        }
    }

    fn evaluate(&self, offset: Vec2) -> f32 {
        product_of_axes(self, offset)
    }
}

impl Separable for AnyFilter {
    fn axis_weights(&self, offset: Vec2) -> Vec2 {
        match self {
            Self::Box(f) => f.axis_weights(offset),
            Self::Tent(f) => f.axis_weights(offset),
            Self::Gaussian(f) => f.axis_weights(offset),
            Self::Mitchell(f) => f.axis_weights(offset),
            Self::Lanczos(f) => f.axis_weights(offset),
        }
    }

    fn has_negative_lobes(&self) -> bool {
        match self {
            Self::Box(f) => f.has_negative_lobes(),
            Self::Tent(f) => f.has_negative_lobes(),
            Self::Gaussian(f) => f.has_negative_lobes(),
            Self::Mitchell(f) => f.has_negative_lobes(),
            Self::Lanczos(f) => f.has_negative_lobes(),
        }
    }
}

impl FilterIntegral for AnyFilter {
    fn integral(&self) -> f64 {
        match self {
            Self::Box(f) => f.integral(),
            Self::Tent(f) => f.integral(),
            Self::Gaussian(f) => f.integral(),
            Self::Mitchell(f) => f.integral(),
            Self::Lanczos(f) => f.integral(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_command_line_names() {
        assert_eq!(
            FilterName::value_variants(),
            &FilterName::ALL,
            "clap's variants against FilterName::ALL"
        );
        for f in FilterName::ALL {
            assert_eq!(
                FilterName::from_str(f.name(), false),
                Ok(f),
                "parsing {:?}",
                f.name()
            );
        }
    }
}
