//! Why a shape cannot be built.

/// A shape that no sampler can serve: its density `1/area` would be infinite or NaN.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum ShapeError {
    /// A corner, the centre, the radius or the area is infinite or NaN.
    #[error("the shape's {what} is not finite")]
    NotFinite {
        /// Which quantity.
        what: &'static str,
    },
    /// The shape encloses no area (collinear corners, a zero radius) or so little that
    /// `1/area` overflows.
    #[error("the shape is degenerate: its area {area} has no finite density 1/area")]
    Degenerate {
        /// The area as computed.
        area: f32,
    },
    /// A disc's radius is negative.
    #[error("a disc's radius must be positive, not {radius}")]
    NegativeRadius {
        /// The radius given.
        radius: f32,
    },
}
