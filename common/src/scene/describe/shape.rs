//! Shapes (`[[shapes]] type = "sphere"`), each referring to a material by name.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::tagged::{Tag, deserialize_kind, only, required};
use super::{Coordinates, DescriptionError, Direction, KeyPath, MaterialTable, Radius, Refusal};
use crate::accel::{Geometry, GeometryBuilder};
use crate::limits::{check_coordinates, check_radius};
use crate::scene::relative_to;
use crate::shapes::{Disc, Parallelogram, Plane, Sphere, Triangle, TriangleMesh};

/// A shape as a scene file describes it, tagged by `type`; `material` names an entry of the
/// scene's `[materials]`.
///
/// Read through a flat table of its keys, so that every key keeps its position in the file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "ShapeFields")]
pub enum ShapeDescription {
    /// A sphere of positive `radius` (at least [`crate::limits::min_radius`] of its centre).
    Sphere {
        /// Its centre.
        centre: Coordinates,
        /// Its radius.
        radius: Radius,
        /// The name of its material.
        material: String,
    },
    /// The triangle `p0, p1, p2` (not collinear).
    Triangle {
        /// The first corner.
        p0: Coordinates,
        /// The second corner.
        p1: Coordinates,
        /// The third corner.
        p2: Coordinates,
        /// The name of its material.
        material: String,
    },
    /// The lecture's parallelogram `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`, `u, v ∈ [0, 1]`.
    Parallelogram {
        /// The corner the two sides start from.
        p0: Coordinates,
        /// The end of the first side.
        p1: Coordinates,
        /// The end of the second side.
        p2: Coordinates,
        /// The name of its material.
        material: String,
    },
    /// A disc of positive `radius` (at least [`crate::limits::min_radius`] of its centre) facing
    /// `normal` (non-zero).
    Disc {
        /// Its centre.
        centre: Coordinates,
        /// Its normal (normalised).
        normal: Direction,
        /// Its radius.
        radius: Radius,
        /// The name of its material.
        material: String,
    },
    /// The infinite plane through `point` facing `normal` (non-zero).
    Plane {
        /// A point of the plane.
        point: Coordinates,
        /// Its normal (normalised).
        normal: Direction,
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
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum ShapeKind {
    Sphere,
    Triangle,
    Parallelogram,
    Disc,
    Plane,
    Mesh,
}

impl Tag for ShapeKind {
    const ITEM: &'static str = "shape";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("sphere", Self::Sphere),
        ("triangle", Self::Triangle),
        ("parallelogram", Self::Parallelogram),
        ("disc", Self::Disc),
        ("plane", Self::Plane),
        ("mesh", Self::Mesh),
    ];
}

/// Every key a shape of any type may have (see the `keys` module).
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a shape: a table with a `type` and its keys, written [[shapes]]"
)]
struct ShapeFields {
    #[serde(rename = "type", deserialize_with = "deserialize_kind")]
    kind: ShapeKind,
    material: String,
    centre: Option<Coordinates>,
    radius: Option<Radius>,
    p0: Option<Coordinates>,
    p1: Option<Coordinates>,
    p2: Option<Coordinates>,
    normal: Option<Direction>,
    point: Option<Coordinates>,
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
        let name = kind.name();
        let corners = |allowed: &[&str]| -> Result<[Coordinates; 3], String> {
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
        let kind = match self {
            Self::Sphere { .. } => ShapeKind::Sphere,
            Self::Triangle { .. } => ShapeKind::Triangle,
            Self::Parallelogram { .. } => ShapeKind::Parallelogram,
            Self::Disc { .. } => ShapeKind::Disc,
            Self::Plane { .. } => ShapeKind::Plane,
            Self::Mesh { .. } => ShapeKind::Mesh,
        };
        kind.name()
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
    /// The constructor's refusal, a radius too small for where the shape lies, a shape that
    /// reaches outside the supported cube, or the OBJ reader's error, with the key to blame
    /// (`radius`, or `path` for a mesh) when there is one.
    fn add_to(
        &self,
        builder: &mut GeometryBuilder,
        material: u32,
        scene_file: &Path,
    ) -> Result<(), Refusal> {
        let shape_error = |e: crate::shapes::ShapeError| (e.to_string(), None);
        let radius_error = |e: crate::limits::LimitError| (e.to_string(), Some("radius"));
        let before = builder.primitives_len();
        match *self {
            Self::Sphere { centre, radius, .. } => {
                check_radius(centre.vec3(), radius.get()).map_err(radius_error)?;
                let shape = Sphere::new(centre.vec3(), radius.get()).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Triangle { p0, p1, p2, .. } => {
                let shape = Triangle::new(p0.vec3(), p1.vec3(), p2.vec3()).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Parallelogram { p0, p1, p2, .. } => {
                let shape =
                    Parallelogram::new(p0.vec3(), p1.vec3(), p2.vec3()).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Disc {
                centre,
                normal,
                radius,
                ..
            } => {
                check_radius(centre.vec3(), radius.get()).map_err(radius_error)?;
                let shape =
                    Disc::new(centre.vec3(), normal.vec3(), radius.get()).map_err(shape_error)?;
                builder.push(shape, material);
            }
            Self::Plane { point, normal, .. } => {
                let shape = Plane::new(point.vec3(), normal.vec3()).map_err(shape_error)?;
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
        // A shape whose box leaves the supported cube (a sphere reaching past it) is refused as a
        // whole: its points, not only the numbers written, must lie inside.
        let bounds = builder.bounds_from(before).into_iter();
        for corner in bounds.flat_map(|b| [b.min, b.max]) {
            check_coordinates("a point of the shape at", corner)
                .map_err(|e| (e.to_string(), None))?;
        }
        Ok(())
    }
}

/// The geometry of `shapes`, each with its material's index in `materials`; meshes are read
/// from paths relative to `scene_file`.
///
/// # Errors
/// [`DescriptionError`] naming the first shape (`shapes[i] (type)`, and the key at fault if one
/// is) whose material is not in
/// `materials`, whose constructor refuses it, or whose mesh cannot be read.
pub fn build_geometry<M>(
    shapes: &[ShapeDescription],
    materials: &MaterialTable<M>,
    scene_file: &Path,
) -> Result<Geometry, DescriptionError> {
    let mut builder = GeometryBuilder::new();
    for (i, shape) in shapes.iter().enumerate() {
        shape.build_into(
            &mut builder,
            materials,
            scene_file,
            KeyPath::item("shapes", i),
        )?;
    }
    Ok(builder.build())
}

impl ShapeDescription {
    /// Adds the shape to `builder` with its material's index in `materials`; a mesh is read from
    /// its path relative to `scene_file`. A chapter whose scene files hold shapes in a section
    /// of its own builds them with this, its errors naming the table at `path` and the shape's
    /// type.
    ///
    /// # Errors
    /// [`DescriptionError`] when the material is not in `materials`, the constructor refuses the
    /// shape, or its mesh cannot be read (the builder may then hold part of the shape).
    pub fn build_into<M>(
        &self,
        builder: &mut GeometryBuilder,
        materials: &MaterialTable<M>,
        scene_file: &Path,
        path: KeyPath,
    ) -> Result<(), DescriptionError> {
        let error =
            |message: String| DescriptionError::new(path.clone(), Some(self.kind()), message);
        let Some(material) = materials.index(self.material()) else {
            let known = match materials.names() {
                [] => "the scene defines no [materials]".to_owned(),
                names => format!("the scene defines {}", names.join(", ")),
            };
            let message = format!("unknown material \"{}\"; {known}", self.material());
            return Err(error(message).at_key("material"));
        };
        self.add_to(builder, material, scene_file)
            .map_err(|refusal| DescriptionError::refused(path.clone(), Some(self.kind()), refusal))
    }
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use glam::Vec3;

    use super::*;
    use crate::scene::Described;
    use crate::scene::describe::{Colour, LambertianDescription};

    fn materials() -> MaterialTable {
        let mut map = BTreeMap::new();
        let albedo = Colour::grey(0.5).expect("a colour");
        map.insert(
            "white".to_owned(),
            Described::new(LambertianDescription { albedo }),
        );
        MaterialTable::build(&map, Path::new("s.toml")).expect("valid materials")
    }

    fn at(x: f32, y: f32, z: f32) -> Coordinates {
        Coordinates::new(Vec3::new(x, y, z)).expect("inside the cube")
    }

    fn sphere_at(centre: Coordinates, radius: f32, material: &str) -> ShapeDescription {
        ShapeDescription::Sphere {
            centre,
            radius: Radius::new(radius).expect("a radius"),
            material: material.to_owned(),
        }
    }

    fn sphere(radius: f32, material: &str) -> ShapeDescription {
        sphere_at(at(0.0, 0.0, 0.0), radius, material)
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
                centre: at(0.0, 0.0, 0.0),
                normal: Direction::new(Vec3::Z).expect("a direction"),
                radius: Radius::new(2.0).expect("a radius"),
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
                point: at(0.0, -1.0, 0.0),
                normal: Direction::new(Vec3::new(0.0, 1e20, 0.0)).expect("a direction"),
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
    fn a_radius_too_small_for_where_it_lies_is_an_error_at_the_radius() {
        let far = at(5e5, 0.0, 0.0);
        let shapes = [sphere(1e-4, "white"), sphere_at(far, 49.0, "white")];
        let e = build_geometry(&shapes, &materials(), Path::new("s.toml")).unwrap_err();
        assert!(
            e.to_string()
                .starts_with("shapes[1].radius (sphere): the radius 49 "),
            "{e}"
        );
        assert!(e.to_string().contains("at least 50 ("), "{e}");
        assert_eq!(e.key, Some("radius"));
        let shapes = [sphere_at(far, 50.0, "white")];
        assert!(build_geometry(&shapes, &materials(), Path::new("s.toml")).is_ok());
    }

    #[test]
    fn a_shape_reaching_out_of_the_supported_cube_is_an_error_naming_it() {
        let e = build_geometry(
            &[sphere_at(at(9e5, 0.0, 0.0), 2e5, "white")],
            &materials(),
            Path::new("s.toml"),
        )
        .unwrap_err();
        assert!(
            e.to_string()
                .starts_with("shapes[0] (sphere): a point of the shape at "),
            "{e}"
        );
        assert!(e.to_string().contains("outside the supported range"), "{e}");
        assert_eq!(e.key, None);
    }

    #[test]
    fn numbers_outside_the_range_are_refused_as_read() {
        let sphere = "[[shapes]]\ntype = \"sphere\"\nmaterial = \"m\"\n";
        for (keys, expected) in [
            (
                "centre = [3e38, 0, 0]\nradius = 1",
                "outside the supported range",
            ),
            ("centre = [0, 0, 0, 5]\nradius = 1", "invalid length 4"),
            (
                "centre = [0, 0, 0]\nradius = 0",
                "a radius must be positive",
            ),
            (
                "centre = [0, 0, 0]\nradius = 1e39",
                "not a finite 32-bit float",
            ),
        ] {
            let e = parse(&format!("{sphere}{keys}\n")).unwrap_err();
            assert!(e.contains(expected), "{keys}: {e}");
        }
        let plane = "[[shapes]]\ntype = \"plane\"\nmaterial = \"m\"\npoint = [0, 0, 0]\n";
        let e = parse(&format!("{plane}normal = [0, 0, 0]\n")).unwrap_err();
        assert!(e.contains("is zero"), "{e}");
    }

    #[test]
    fn an_unknown_material_is_an_error_at_the_material_key() {
        let e =
            build_geometry(&[sphere(1.0, "whte")], &materials(), Path::new("s.toml")).unwrap_err();
        assert_eq!(
            e.to_string(),
            "shapes[0].material (sphere): unknown material \"whte\"; the scene defines white"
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
