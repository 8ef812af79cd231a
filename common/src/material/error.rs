//! Why a material could not be built.

use glam::Vec3;

/// A material's constructor refused a colour.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MaterialError {
    /// A component was negative, NaN or infinite.
    #[error("{material}: {what} {value} must have finite, non-negative components")]
    NotNonNegative {
        /// The kind of material.
        material: &'static str,
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: Vec3,
    },
    /// A reflectance exceeded 1, so the surface would reflect more light than it receives.
    #[error("{material}: {what} {value} must not exceed 1 in any component")]
    AboveOne {
        /// The kind of material.
        material: &'static str,
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: Vec3,
    },
}

/// `value` if every component is finite and non-negative.
pub(super) fn non_negative(
    material: &'static str,
    what: &'static str,
    value: Vec3,
) -> Result<Vec3, MaterialError> {
    if value.is_finite() && value.cmpge(Vec3::ZERO).all() {
        Ok(value)
    } else {
        Err(MaterialError::NotNonNegative {
            material,
            what,
            value,
        })
    }
}

/// `value` if every component lies in `[0, 1]`.
pub(super) fn reflectance(
    material: &'static str,
    what: &'static str,
    value: Vec3,
) -> Result<Vec3, MaterialError> {
    let value = non_negative(material, what, value)?;
    if value.cmple(Vec3::ONE).all() {
        Ok(value)
    } else {
        Err(MaterialError::AboveOne {
            material,
            what,
            value,
        })
    }
}
