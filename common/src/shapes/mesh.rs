//! A triangle mesh: shared positions, optional vertex normals, and the triangles indexing them.

use glam::Vec3;

use super::{ShapeError, Triangle};

/// A triangle mesh. Each triangle indexes three positions and, if the mesh has normals for it,
/// three vertex normals used for shading.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TriangleMesh {
    /// The vertex positions.
    pub positions: Vec<Vec3>,
    /// The vertex normals (may be empty).
    pub normals: Vec<Vec3>,
    /// Per triangle, the indices of its corners in `positions`.
    pub triangles: Vec<[u32; 3]>,
    /// Per triangle, the indices of its corners' normals in `normals`, or `None` for a flat
    /// triangle. Empty when no triangle has normals.
    pub triangle_normals: Vec<Option<[u32; 3]>>,
}

impl TriangleMesh {
    /// The mesh's triangles as shapes, in order.
    ///
    /// # Errors
    /// [`ShapeError`] for the first triangle that is degenerate, has a degenerate normal or
    /// indexes past the positions or normals.
    pub fn shapes(&self) -> Result<Vec<Triangle>, ShapeError> {
        self.triangles
            .iter()
            .enumerate()
            .map(|(i, corners)| {
                let missing = ShapeError::IndexOutOfRange { triangle: i };
                let lookup = |list: &[Vec3], indices: [u32; 3]| -> Result<[Vec3; 3], ShapeError> {
                    let [a, b, c] = indices.map(|k| list.get(k as usize).copied());
                    a.zip(b)
                        .zip(c)
                        .map(|((a, b), c)| [a, b, c])
                        .ok_or(missing.clone())
                };
                let [p0, p1, p2] = lookup(&self.positions, *corners)?;
                let triangle = Triangle::new(p0, p1, p2)?;
                match self.triangle_normals.get(i).copied().flatten() {
                    Some(ns) => triangle.with_normals(lookup(&self.normals, ns)?),
                    None => Ok(triangle),
                }
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_index_past_the_positions_is_an_error_not_a_panic() {
        let mesh = TriangleMesh {
            positions: vec![Vec3::ZERO, Vec3::X, Vec3::Y],
            triangles: vec![[0, 1, 2], [0, 1, 3]],
            ..TriangleMesh::default()
        };
        assert_eq!(
            mesh.shapes(),
            Err(ShapeError::IndexOutOfRange { triangle: 1 })
        );
    }
}
