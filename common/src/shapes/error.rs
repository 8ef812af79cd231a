//! Why a shape could not be built.

/// A shape's constructor refused its input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ShapeError {
    /// A coordinate, radius or normal was NaN or infinite.
    #[error("{shape}: {what} is not finite")]
    NonFinite {
        /// The kind of shape.
        shape: &'static str,
        /// Which input.
        what: &'static str,
    },
    /// The shape has no area (zero radius, collinear corners, a zero normal).
    #[error("{shape} is degenerate: {why}")]
    Degenerate {
        /// The kind of shape.
        shape: &'static str,
        /// What makes it so.
        why: &'static str,
    },
    /// A mesh triangle indexes a position or normal the mesh does not have.
    #[error("mesh triangle {triangle} indexes a vertex or normal the mesh does not have")]
    IndexOutOfRange {
        /// The triangle's index in the mesh.
        triangle: usize,
    },
}

/// `Ok(())` when every vector is finite, else the `NonFinite` error for `what`.
pub(crate) fn check_finite(
    shape: &'static str,
    what: &'static str,
    values: &[glam::Vec3],
) -> Result<(), ShapeError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(ShapeError::NonFinite { shape, what })
    }
}

/// `Ok(())` when the corners `p0, p1, p2` span a plane whose normal f32 can compute: the edges'
/// cross product is non-zero and its squared length is a normal, finite float (so
/// `normalize` neither divides by zero nor by infinity). Collinear corners, and corners so close
/// that the area is below about 1e-19, are degenerate.
pub(crate) fn check_area(
    shape: &'static str,
    [p0, p1, p2]: [glam::Vec3; 3],
) -> Result<(), ShapeError> {
    let area_squared = (p1 - p0).cross(p2 - p0).length_squared();
    if area_squared.is_normal() {
        Ok(())
    } else {
        Err(ShapeError::Degenerate {
            shape,
            why: "its corners are collinear or too close to give a normal (zero area)",
        })
    }
}
