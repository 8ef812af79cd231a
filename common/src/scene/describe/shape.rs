//! Shapes (`[[shapes]] type = "sphere"`), each referring to a material by name.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::keys::{only, required};
use super::{DescriptionError, MaterialTable, Triple, vec3};
use crate::accel::{Geometry, GeometryBuilder};
use crate::scene::relative_to;
use crate::shapes::{Disc, Parallelogram, Plane, Sphere, Triangle, TriangleMesh};

/// A shape as a scene file describes it, tagged by `type`; `material` names an entry of the
/// scene's `[materials]`.
///
/// Read through a flat table of its keys, so that every key keeps its position in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "ShapeFields")]
pub enum ShapeDescription {
    /// A sphere of positive `radius`.
    Sphere {
        /// Its centre.
        centre: Triple,
        /// Its radius.
        radius: f32,
        /// The name of its material.
        material: String,
    },
    /// The triangle `p0, p1, p2` (not collinear).
    Triangle {
        /// The first corner.
        p0: Triple,
        /// The second corner.
        p1: Triple,
        /// The third corner.
        p2: Triple,
        /// The name of its material.
        material: String,
    },
    /// The lecture's parallelogram `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`, `u, v ∈ [0, 1]`.
    Parallelogram {
        /// The corner the two sides start from.
        p0: Triple,
        /// The end of the first side.
        p1: Triple,
        /// The end of the second side.
        p2: Triple,
        /// The name of its material.
        material: String,
    },
    /// A disc of positive `radius` facing `normal` (non-zero).
    Disc {
        /// Its centre.
        centre: Triple,
        /// Its normal.
        normal: Triple,
        /// Its radius.
        radius: f32,
        /// The name of its material.
        material: String,
    },
    /// The infinite plane through `point` facing `normal` (non-zero).
    Plane {
        /// A point of the plane.
        point: Triple,
        /// Its normal.
        normal: Triple,
        /// The name of its material.
        material: String,
    },
    /// The triangles of a Wavefront OBJ file, `path` relative to the scene file.
    Mesh {
        /// The OBJ file.
        path: PathBuf,
        /// The name of its material.
        material: String,
    },
}

/// The `type` of a shape.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
enum ShapeKind {
    Sphere,
    Triangle,
    Parallelogram,
    Disc,
    Plane,
    Mesh,
}

/// Every key a shape of any type may have (see the `keys` module).
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ShapeFields {
    #[serde(rename = "type")]
    kind: ShapeKind,
    material: String,
    centre: Option<Triple>,
    radius: Option<f32>,
    p0: Option<Triple>,
    p1: Option<Triple>,
    p2: Option<Triple>,
    normal: Option<Triple>,
    point: Option<Triple>,
    path: Option<PathBuf>,
}

impl TryFrom<ShapeFields> for ShapeDescription {
    type Error = String;

    fn try_from(f: ShapeFields) -> Result<Self, String> {
        let present = [
            ("centre", f.centre.is_some()),
            ("radius", f.radius.is_some()),
            ("p0", f.p0.is_some()),
            ("p1", f.p1.is_some()),
            ("p2", f.p2.is_some()),
            ("normal", f.normal.is_some()),
            ("point", f.point.is_some()),
            ("path", f.path.is_some()),
        ];
        let (kind, material) = (f.kind, f.material);
        let name = Self::kind_name(kind);
        let corners = |allowed: &[&str]| -> Result<[Triple; 3], String> {
            only(name, allowed, &present)?;
            Ok([
                required(name, "p0", f.p0)?,
                required(name, "p1", f.p1)?,
                required(name, "p2", f.p2)?,
            ])
        };
        Ok(match kind {
            ShapeKind::Sphere => {
                only(name, &["centre", "radius", "material"], &present)?;
                Self::Sphere {
                    centre: required(name, "centre", f.centre)?,
                    radius: required(name, "radius", f.radius)?,
                    material,
                }
            }
            ShapeKind::Triangle => {
                let [p0, p1, p2] = corners(&["p0", "p1", "p2", "material"])?;
                Self::Triangle {
                    p0,
                    p1,
                    p2,
                    material,
                }
            }
            ShapeKind::Parallelogram => {
                let [p0, p1, p2] = corners(&["p0", "p1", "p2", "material"])?;
                Self::Parallelogram {
                    p0,
                    p1,
                    p2,
                    material,
                }
            }
            ShapeKind::Disc => {
                only(name, &["centre", "normal", "radius", "material"], &present)?;
                Self::Disc {
                    centre: required(name, "centre", f.centre)?,
                    normal: required(name, "normal", f.normal)?,
                    radius: required(name, "radius", f.radius)?,
                    material,
                }
            }
            ShapeKind::Plane => {
                only(name, &["point", "normal", "material"], &present)?;
                Self::Plane {
                    point: required(name, "point", f.point)?,
                    normal: required(name, "normal", f.normal)?,
                    material,
                }
            }
            ShapeKind::Mesh => {
                only(name, &["path", "material"], &present)?;
                Self::Mesh {
                    path: required(name, "path", f.path)?,
                    material,
                }
            }
        })
    }
}

impl ShapeDescription {
    /// The `type` as the file writes it.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        Self::kind_name(match self {
            Self::Sphere { .. } => ShapeKind::Sphere,
            Self::Triangle { .. } => ShapeKind::Triangle,
            Self::Parallelogram { .. } => ShapeKind::Parallelogram,
            Self::Disc { .. } => ShapeKind::Disc,
            Self::Plane { .. } => ShapeKind::Plane,
            Self::Mesh { .. } => ShapeKind::Mesh,
        })
    }

    /// The name of `kind` as the file writes it.
    fn kind_name(kind: ShapeKind) -> &'static str {
        match kind {
            ShapeKind::Sphere => "sphere",
            ShapeKind::Triangle => "triangle",
            ShapeKind::Parallelogram => "parallelogram",
            ShapeKind::Disc => "disc",
            ShapeKind::Plane => "plane",
            ShapeKind::Mesh => "mesh",
        }
    }

    /// The name of its material.
    #[must_use]
    pub fn material(&self) -> &str {
        match self {
            Self::Sphere { material, .. }
            | Self::Triangle { material, .. }
            | Self::Parallelogram { material, .. }
            | Self::Disc { material, .. }
            | Self::Plane { material, .. }
            | Self::Mesh { material, .. } => material,
        }
    }

    /// Adds the shape to `builder` with `material`; a mesh is read from its path relative to
    /// `scene_file`.
    ///
    /// # Errors
    /// The constructor's refusal or the OBJ reader's error, with the key to blame (`path` for a
    /// mesh) when there is one.
    fn add_to(
        &self,
        builder: &mut GeometryBuilder,
        material: u32,
        scene_file: &Path,
    ) -> Result<(), (String, Option<&'static str>)> {
        let shape_error = |e: crate::shapes::ShapeError| (e.to_string(), None);
        match *self {
            Self::Sphere { centre, radius, .. } => {
                builder.push(
                    Sphere::new(vec3(centre), radius).map_err(shape_error)?,
                    material,
                );
            }
            Self::Triangle { p0, p1, p2, .. } => {
                let shape = Triangle::new(vec3(p0), vec3(p1), vec3(p2)).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Parallelogram { p0, p1, p2, .. } => {
                let shape =
                    Parallelogram::new(vec3(p0), vec3(p1), vec3(p2)).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Disc {
                centre,
                normal,
                radius,
                ..
            } => {
                let shape = Disc::new(vec3(centre), vec3(normal), radius).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Plane { point, normal, .. } => {
                let shape = Plane::new(vec3(point), vec3(normal)).map_err(shape_error)?;
                builder.push_plane(shape, material);
            }
            Self::Mesh { ref path, .. } => {
                let mesh = TriangleMesh::load_obj(&relative_to(scene_file, path))
                    .map_err(|e| (e.to_string(), Some("path")))?;
                if mesh.triangles.is_empty() {
                    let path = relative_to(scene_file, path);
                    let message = format!("the mesh {} has no faces", path.display());
                    return Err((message, Some("path")));
                }
                builder.push_mesh(&mesh, material).map_err(shape_error)?;
            }
        }
        Ok(())
    }
}

/// The geometry of `shapes`, each with its material's index in `materials`; meshes are read
/// from paths relative to `scene_file`.
///
/// # Errors
/// [`DescriptionError`] naming the first shape (`shapes[i] (type)`) whose material is not in
/// `materials`, whose constructor refuses it, or whose mesh cannot be read.
pub fn build_geometry(
    shapes: &[ShapeDescription],
    materials: &MaterialTable,
    scene_file: &Path,
) -> Result<Geometry, DescriptionError> {
    let mut builder = GeometryBuilder::new();
    for (i, shape) in shapes.iter().enumerate() {
        let error = |message: String| {
            DescriptionError::new(
                format!("shapes[{i}] ({})", shape.kind()),
                vec!["shapes".into(), i.to_string()],
                message,
            )
        };
        let Some(material) = materials.index(shape.material()) else {
            let known = match materials.names() {
                [] => "the scene defines no [materials]".to_owned(),
                names => format!("the scene defines {}", names.join(", ")),
            };
            let message = format!("unknown material \"{}\"; {known}", shape.material());
            return Err(error(message).at_key("material"));
        };
        shape
            .add_to(&mut builder, material, scene_file)
            .map_err(|(message, key)| match key {
                Some(key) => error(message).at_key(key),
                None => error(message),
            })?;
    }
    Ok(builder.build())
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;
    use crate::scene::describe::MaterialDescription;

    fn materials() -> MaterialTable {
        let mut map = BTreeMap::new();
        map.insert(
            "white".to_owned(),
            MaterialDescription::Lambertian { albedo: [0.5; 3] },
        );
        MaterialTable::build(&map).expect("valid materials")
    }

    fn sphere(radius: f32, material: &str) -> ShapeDescription {
        ShapeDescription::Sphere {
            centre: [0.0; 3],
            radius,
            material: material.to_owned(),
        }
    }

    #[derive(Debug, Deserialize)]
    struct Shapes {
        shapes: Vec<ShapeDescription>,
    }

    fn parse(text: &str) -> Result<Vec<ShapeDescription>, String> {
        toml::from_str::<Shapes>(text)
            .map(|s| s.shapes)
            .map_err(|e| e.message().to_owned())
    }

    #[test]
    fn each_type_reads_its_keys_and_refuses_the_others() {
        let disc = "[[shapes]]\ntype = \"disc\"\ncentre = [0, 0, 0]\nnormal = [0, 0, 1]\n\
                    material = \"m\"\n";
        assert_eq!(
            parse(&format!("{disc}radius = 2.0\n")),
            Ok(vec![ShapeDescription::Disc {
                centre: [0.0; 3],
                normal: [0.0, 0.0, 1.0],
                radius: 2.0,
                material: "m".into(),
            }])
        );
        assert_eq!(parse(disc), Err("a disc needs the key `radius`".into()));
        let e = parse(&format!("{disc}radius = 2.0\np0 = [0, 0, 0]\n")).unwrap_err();
        assert!(e.starts_with("a disc has no key `p0`"), "{e}");
    }

    #[test]
    fn valid_shapes_build_in_order() {
        let shapes = [
            sphere(1.0, "white"),
            ShapeDescription::Plane {
                point: [0.0, -1.0, 0.0],
                normal: [0.0, 1.0, 0.0],
                material: "white".into(),
            },
        ];
        let geometry =
            build_geometry(&shapes, &materials(), Path::new("s.toml")).expect("valid shapes");
        assert_eq!(
            (geometry.primitives().len(), geometry.planes().len()),
            (1, 1)
        );
    }

    #[test]
    fn a_zero_radius_is_an_error_naming_the_shape() {
        let shapes = [sphere(1.0, "white"), sphere(0.0, "white")];
        let e = build_geometry(&shapes, &materials(), Path::new("s.toml")).unwrap_err();
        assert!(e.to_string().starts_with("shapes[1] (sphere): "), "{e}");
        assert!(e.to_string().contains("radius"), "{e}");
        assert_eq!(e.key, None);
    }

    #[test]
    fn an_unknown_material_is_an_error_at_the_material_key() {
        let e =
            build_geometry(&[sphere(1.0, "whte")], &materials(), Path::new("s.toml")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "shapes[0] (sphere): unknown material \"whte\"; the scene defines white"
        );
        assert_eq!(e.key, Some("material"));
    }

    #[test]
    fn a_missing_mesh_is_an_error_naming_the_resolved_path() {
        let mesh = ShapeDescription::Mesh {
            path: "meshes/none.obj".into(),
            material: "white".into(),
        };
        let e = build_geometry(&[mesh], &materials(), Path::new("scenes/s.toml")).unwrap_err();
        let resolved = Path::new("scenes").join("meshes").join("none.obj");
        assert!(
            e.to_string().contains(&resolved.display().to_string()),
            "{e}"
        );
        assert_eq!(e.key, Some("path"));
    }
}
