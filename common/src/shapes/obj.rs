//! Wavefront OBJ meshes: `v`, `vn` and `f` records; polygons are triangulated as fans.
//!
//! A small reader of our own rather than a crate, so that every malformed record is reported with
//! its file and line. Faces may be written `v`, `v/vt`, `v/vt/vn` or `v//vn`, with 1-based or
//! negative (relative) indices, each checked against the records before it; texture coordinates
//! are counted but not kept, and groups, smoothing groups and materials are read past. A face
//! whose corners all carry a normal gets shading normals. Positions must lie in the supported
//! cube of [`crate::limits`]; normals may have any non-zero length and are normalised.

use std::path::{Path, PathBuf};

use glam::Vec3;

use super::TriangleMesh;
use crate::geometry::unit_vector;
use crate::input::{TextError, read_text};
use crate::limits::{check_coordinates, vector};

/// Why an OBJ file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum ObjError {
    /// The file could not be read, or is not UTF-8.
    #[error(transparent)]
    Text(#[from] TextError),
    /// A record is malformed.
    #[error("{}:{line}: {message}", path.display())]
    Malformed {
        /// The file.
        path: PathBuf,
        /// The 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
}

impl TriangleMesh {
    /// The mesh in the OBJ file at `path`.
    ///
    /// # Errors
    /// [`ObjError::Text`] when the file cannot be read or is not UTF-8 (with the line of the bad
    /// byte); [`ObjError::Malformed`] with the line for a bad number, a position outside the
    /// supported cube, a zero normal, an index out of range, a face with fewer than three
    /// corners, or a face of zero area.
    pub fn load_obj(path: &Path) -> Result<Self, ObjError> {
        Self::parse_obj(&read_text(path)?, path)
    }

    /// The mesh in the OBJ text `text`; `path` names it in errors.
    ///
    /// # Errors
    /// As [`TriangleMesh::load_obj`], less the reading.
    pub fn parse_obj(text: &str, path: &Path) -> Result<Self, ObjError> {
        let mut mesh = Self::default();
        let mut texture_coordinates = 0;
        for (index, line) in text.lines().enumerate() {
            let malformed = |message: String| ObjError::Malformed {
                path: path.to_owned(),
                line: index + 1,
                message,
            };
            let mut fields = line.split_whitespace();
            match fields.next() {
                Some("v") => mesh
                    .positions
                    .push(parse_position(fields).map_err(malformed)?),
                Some("vn") => mesh.normals.push(parse_normal(fields).map_err(malformed)?),
                Some("vt") => texture_coordinates += 1,
                Some("f") => add_face(&mut mesh, texture_coordinates, fields).map_err(malformed)?,
                _ => {}
            }
        }
        if mesh.triangle_normals.iter().all(Option::is_none) {
            mesh.triangle_normals.clear();
        }
        Ok(mesh)
    }
}

/// A vertex position: three numbers inside the supported cube.
fn parse_position<'a>(fields: impl Iterator<Item = &'a str>) -> Result<Vec3, String> {
    let position = parse_vector(fields)?;
    check_coordinates("the vertex coordinate", position).map_err(|e| e.to_string())?;
    Ok(position)
}

/// A vertex normal, normalised: three numbers, not all zero.
fn parse_normal<'a>(fields: impl Iterator<Item = &'a str>) -> Result<Vec3, String> {
    let normal = parse_vector(fields)?;
    unit_vector(normal)
        .ok_or_else(|| format!("the normal {} is zero: it has no direction", vector(normal)))
}

/// Three finite numbers (a fourth, `w`, is allowed and ignored).
fn parse_vector<'a>(mut fields: impl Iterator<Item = &'a str>) -> Result<Vec3, String> {
    let mut coordinate = || -> Result<f32, String> {
        let field = fields.next().ok_or("expected three coordinates")?;
        let value: f32 = field
            .parse()
            .map_err(|_| format!("`{field}` is not a number"))?;
        if value.is_finite() {
            Ok(value)
        } else {
            Err(format!("`{field}` is not finite"))
        }
    };
    Ok(Vec3::new(coordinate()?, coordinate()?, coordinate()?))
}

/// The 0-based index of the 1-based or negative OBJ index `field` into a list of `count` items.
fn resolve(field: &str, count: usize, what: &str) -> Result<u32, String> {
    let index: i64 = field
        .parse()
        .map_err(|_| format!("`{field}` is not a {what} index"))?;
    let count = count as i64;
    let resolved = if index > 0 { index - 1 } else { count + index };
    if index == 0 || resolved < 0 || resolved >= count {
        return Err(format!(
            "{what} index {index} is out of range (there are {count})"
        ));
    }
    u32::try_from(resolved).map_err(|_| format!("{what} index {index} is too large"))
}

/// Adds the face's fan of triangles; `texture_coordinates` is the number of `vt` records so far.
fn add_face<'a>(
    mesh: &mut TriangleMesh,
    texture_coordinates: usize,
    fields: impl Iterator<Item = &'a str>,
) -> Result<(), String> {
    let mut corners = Vec::new();
    for field in fields {
        let mut parts = field.split('/');
        let position = resolve(parts.next().unwrap_or(""), mesh.positions.len(), "vertex")?;
        if let Some(t) = parts.next().filter(|t| !t.is_empty()) {
            resolve(t, texture_coordinates, "texture coordinate")?;
        }
        let normal = match parts.next() {
            Some(n) if !n.is_empty() => Some(resolve(n, mesh.normals.len(), "normal")?),
            _ => None,
        };
        if parts.next().is_some() {
            return Err(format!("`{field}` has more than three indices (v/vt/vn)"));
        }
        corners.push((position, normal));
    }
    if corners.len() < 3 {
        return Err(format!(
            "a face needs three corners, this one has {}",
            corners.len()
        ));
    }
    for i in 1..corners.len() - 1 {
        let fan = [corners[0], corners[i], corners[i + 1]];
        let [p0, p1, p2] = fan.map(|(p, _)| mesh.positions[p as usize]);
        if !(p1 - p0).cross(p2 - p0).length_squared().is_normal() {
            return Err("the face has zero area (or too small an area for its normal)".into());
        }
        mesh.triangles.push(fan.map(|(p, _)| p));
        let normals = match fan.map(|(_, n)| n) {
            [Some(a), Some(b), Some(c)] => Some([a, b, c]),
            _ => None,
        };
        mesh.triangle_normals.push(normals);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<TriangleMesh, ObjError> {
        TriangleMesh::parse_obj(text, Path::new("test.obj"))
    }

    #[test]
    fn a_quad_with_normals_becomes_two_triangles_with_shading_normals() {
        let mesh = parse(
            "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\n\
             f 1//1 2//1 3//1 -1//-1\n",
        )
        .expect("a valid mesh");
        assert_eq!(mesh.triangles, vec![[0, 1, 2], [0, 2, 3]]);
        assert_eq!(mesh.triangle_normals, vec![Some([0, 0, 0]); 2]);
        assert_eq!(mesh.shapes().expect("valid triangles").len(), 2);
    }

    #[test]
    fn malformed_records_name_their_file_and_line() {
        let cases = [
            ("v 0 0 0\nv 1 x 0\n", "test.obj:2: `x` is not a number"),
            (
                "v 0 0 0\nv 1 0 0\nf 1 2 3\n",
                "test.obj:3: vertex index 3 is out of range",
            ),
            (
                "v 0 0 0\nv 1 0 0\nf 1 2\n",
                "test.obj:3: a face needs three corners",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n",
                "test.obj:4: the face has zero area",
            ),
            ("v 0 0\n", "test.obj:1: expected three coordinates"),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/99 2/99 3/99\n",
                "test.obj:4: texture coordinate index 99 is out of range (there are 0)",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1/1 2/1/1 3/1/1\n",
                "test.obj:5: normal index 1 is out of range (there are 0)",
            ),
            (
                "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/1/1 2 3\n",
                "test.obj:6: `1/1/1/1` has more than three indices",
            ),
            (
                "v 0 0 0\nvn 0 0 0\n",
                "test.obj:2: the normal [0, 0, 0] is zero",
            ),
            ("v 0 3.4e38 0\n", "test.obj:1: the vertex coordinate"),
            ("v 0 0 inf\n", "test.obj:1: `inf` is not finite"),
        ];
        for (text, expected) in cases {
            let message = parse(text).expect_err(text).to_string();
            assert!(message.starts_with(expected), "{message}");
        }
    }

    #[test]
    fn a_missing_file_is_an_error_naming_it() {
        let error = TriangleMesh::load_obj(Path::new("no-such-mesh.obj")).expect_err("missing");
        assert!(error.to_string().contains("no-such-mesh.obj"), "{error}");
    }

    #[test]
    fn a_negative_index_before_the_first_vertex_is_out_of_range() {
        let message = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 1 2\n")
            .expect_err("out of range")
            .to_string();
        assert_eq!(
            message,
            "test.obj:4: vertex index -4 is out of range (there are 3)"
        );
    }

    #[test]
    fn an_empty_normal_field_means_no_normal() {
        let mesh = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1/1/ 2/1/ 3/1/\n")
            .expect("a valid mesh");
        assert_eq!(mesh.triangles, vec![[0, 1, 2]]);
        assert!(mesh.triangle_normals.is_empty());
    }

    #[test]
    fn the_area_test_measures_edges_from_the_first_corner() {
        // Collinear corners off the origin are refused; a face whose corner sums would be
        // parallel (p1 + p0 ∥ p2 − p0) is not.
        let collinear = "v 0 1 0\nv 1 1 0\nv 2 1 0\nf 1 2 3\n";
        let message = parse(collinear).expect_err("zero area").to_string();
        assert!(
            message.starts_with("test.obj:4: the face has zero area"),
            "{message}"
        );
        let valid = parse("v 1 0 0\nv 0 1 0\nv 2 1 0\nf 1 2 3\n").expect("a valid face");
        assert_eq!(valid.triangles, vec![[0, 1, 2]]);
    }
}
