//! Why a light could not be built.

/// A light's constructor refused its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LightError {
    /// A position was NaN or infinite.
    #[error("{light}: the position is not finite")]
    NonFinitePosition {
        /// The kind of light.
        light: &'static str,
    },
    /// A component of an intensity or radiance was negative, NaN or infinite.
    #[error("{light}: the {what} {value} must have finite, non-negative components")]
    NotNonNegative {
        /// The kind of light.
        light: &'static str,
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: glam::Vec3,
    },
}

/// `value` if every component is finite and non-negative.
pub(super) fn non_negative(
    light: &'static str,
    what: &'static str,
    value: glam::Vec3,
) -> Result<glam::Vec3, LightError> {
    if value.is_finite() && value.cmpge(glam::Vec3::ZERO).all() {
        Ok(value)
    } else {
        Err(LightError::NotNonNegative { light, what, value })
    }
}
