//! Shapes (`[[shapes]] type = "sphere"`), each referring to a material by name.

use std::path::{Path, PathBuf};

use toml::Spanned;
use toml::de::DeValue;

use super::keys::{Keys, ReadError};
use super::sections::read_typed;
use super::{Coordinates, DescriptionError, Direction, KeyPath, MaterialTable, Radius, Refusal};
use crate::accel::{Geometry, GeometryBuilder};
use crate::limits::{check_coordinates, check_radius};
use crate::scene::relative_to;
use crate::shapes::{Disc, Parallelogram, Plane, Primitive, Sphere, Triangle, TriangleMesh};

/// A shape as a scene file describes it, by its `type`.
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeDescription {
    /// A sphere of positive `radius` (at least [`crate::limits::min_radius`] of its centre).
    Sphere {
        /// Its centre.
        centre: Coordinates,
        /// Its radius.
        radius: Radius,
    },
    /// The triangle `p0, p1, p2` (not collinear).
    Triangle {
        /// The first corner.
        p0: Coordinates,
        /// The second corner.
        p1: Coordinates,
        /// The third corner.
        p2: Coordinates,
    },
    /// The lecture's parallelogram `p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2`, `u, v ∈ [0, 1]`.
    Parallelogram {
        /// The corner the two sides start from.
        p0: Coordinates,
        /// The end of the first side.
        p1: Coordinates,
        /// The end of the second side.
        p2: Coordinates,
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
    },
    /// The infinite plane through `point` facing `normal` (non-zero).
    Plane {
        /// A point of the plane.
        point: Coordinates,
        /// Its normal (normalised).
        normal: Direction,
    },
    /// The triangles of a Wavefront OBJ file, `path` relative to the scene file.
    Mesh {
        /// The OBJ file.
        path: PathBuf,
    },
}

/// A shape of the scene, `[[shapes]]`: its geometry, and the name of its material, an entry of
/// the scene's `[materials]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneShape {
    /// The shape.
    pub shape: ShapeDescription,
    /// The name of its material.
    pub material: String,
}

impl ShapeDescription {
    /// Every shape's `type`, as the file writes it.
    pub const NAMES: [&'static str; 6] = [
        "sphere",
        "triangle",
        "parallelogram",
        "disc",
        "plane",
        "mesh",
    ];

    /// The `type` as the file writes it.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        let index = match self {
            Self::Sphere { .. } => 0,
            Self::Triangle { .. } => 1,
            Self::Parallelogram { .. } => 2,
            Self::Disc { .. } => 3,
            Self::Plane { .. } => 4,
            Self::Mesh { .. } => 5,
        };
        Self::NAMES[index]
    }

    /// Reads the keys of a shape of type [`Keys::kind`], one of [`Self::NAMES`].
    ///
    /// # Errors
    /// A value's own error at its position, or a missing key.
    pub fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        let corners = |keys: &mut Keys<'_>| -> Result<_, ReadError> {
            Ok((
                keys.required("p0")?,
                keys.required("p1")?,
                keys.required("p2")?,
            ))
        };
        Ok(match keys.kind() {
            "sphere" => Self::Sphere {
                centre: keys.required("centre")?,
                radius: keys.required("radius")?,
            },
            "triangle" => {
                let (p0, p1, p2) = corners(keys)?;
                Self::Triangle { p0, p1, p2 }
            }
            "parallelogram" => {
                let (p0, p1, p2) = corners(keys)?;
                Self::Parallelogram { p0, p1, p2 }
            }
            "disc" => Self::Disc {
                centre: keys.required("centre")?,
                normal: keys.required("normal")?,
                radius: keys.required("radius")?,
            },
            "plane" => Self::Plane {
                point: keys.required("point")?,
                normal: keys.required("normal")?,
            },
            _ => Self::Mesh {
                path: keys.required("path")?,
            },
        })
    }

    /// The shape as its constructor builds it; a mesh is read from its path relative to
    /// `scene_file`.
    ///
    /// # Errors
    /// The constructor's refusal, a radius too small for where the shape lies, a bounded shape
    /// that reaches outside the supported cube, or the OBJ reader's error, with the key to blame
    /// (`radius`, or `path` for a mesh) when there is one.
    pub fn build(&self, scene_file: &Path) -> Result<BuiltShape, Refusal> {
        let shape_error = |e: crate::shapes::ShapeError| (e.to_string(), None);
        let radius_error = |e: crate::limits::LimitError| (e.to_string(), Some("radius"));
        let primitive: Primitive = match *self {
            Self::Sphere { centre, radius } => {
                check_radius(centre.vec3(), radius.get()).map_err(radius_error)?;
                Sphere::new(centre.vec3(), radius.get())
                    .map_err(shape_error)?
                    .into()
            }
            Self::Triangle { p0, p1, p2 } => Triangle::new(p0.vec3(), p1.vec3(), p2.vec3())
                .map_err(shape_error)?
                .into(),
            Self::Parallelogram { p0, p1, p2 } => {
                Parallelogram::new(p0.vec3(), p1.vec3(), p2.vec3())
                    .map_err(shape_error)?
                    .into()
            }
            Self::Disc {
                centre,
                normal,
                radius,
            } => {
                check_radius(centre.vec3(), radius.get()).map_err(radius_error)?;
                Disc::new(centre.vec3(), normal.vec3(), radius.get())
                    .map_err(shape_error)?
                    .into()
            }
            Self::Plane { point, normal } => {
                let plane = Plane::new(point.vec3(), normal.vec3()).map_err(shape_error)?;
                return Ok(BuiltShape::Plane(plane));
            }
            Self::Mesh { ref path } => {
                let path = relative_to(scene_file, path);
                let mesh =
                    TriangleMesh::load_obj(&path).map_err(|e| (e.to_string(), Some("path")))?;
                if mesh.triangles.is_empty() {
                    let message = format!("the mesh {} has no faces", path.display());
                    return Err((message, Some("path")));
                }
                return Ok(BuiltShape::Mesh(mesh));
            }
        };
        // A shape whose box leaves the supported cube (a sphere reaching past it) is refused as a
        // whole: its points, not only the numbers written, must lie inside. A mesh's vertices
        // were checked as they were read.
        let bounds = primitive.bounds();
        for corner in [bounds.min, bounds.max] {
            check_coordinates("a point of the shape at", corner)
                .map_err(|e| (e.to_string(), None))?;
        }
        Ok(BuiltShape::Primitive(primitive))
    }
}

/// A shape of a scene file as its constructor builds it.
#[derive(Debug, Clone)]
pub enum BuiltShape {
    /// A bounded shape: a sphere, triangle, parallelogram or disc.
    Primitive(Primitive),
    /// An infinite plane.
    Plane(Plane),
    /// The triangles of an OBJ file.
    Mesh(TriangleMesh),
}

/// The geometry of `shapes`, each with its material's index in `materials`; meshes are read
/// from paths relative to `scene_file`.
///
/// # Errors
/// [`DescriptionError`] naming the first shape (`shapes[i] (type)`, and the key at fault if one
/// is) whose material is not in
/// `materials`, whose constructor refuses it, or whose mesh cannot be read.
pub fn build_geometry<M>(
    shapes: &[SceneShape],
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

impl SceneShape {
    /// The `[[shapes]]` item at `value`: its shape's keys, then `material`.
    ///
    /// # Errors
    /// A missing or unknown `type`, a value's own error at its position, a missing key or one
    /// the shape does not have.
    pub fn read_item(value: Spanned<DeValue<'_>>, written: &str) -> Result<Self, ReadError> {
        read_typed("shape", written, &ShapeDescription::NAMES, value, |keys| {
            Ok(Self {
                shape: ShapeDescription::read(keys)?,
                material: keys.required("material")?,
            })
        })
    }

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
        let kind = Some(self.shape.kind());
        let error = |message: String| DescriptionError::new(path.clone(), kind, message);
        let Some(material) = materials.index(&self.material) else {
            let known = match materials.names() {
                [] => "the scene defines no [materials]".to_owned(),
                names => format!("the scene defines {}", names.join(", ")),
            };
            let message = format!("unknown material \"{}\"; {known}", self.material);
            return Err(error(message).at_key("material"));
        };
        let refused = |refusal| DescriptionError::refused(path.clone(), kind, refusal);
        match self.shape.build(scene_file).map_err(refused)? {
            BuiltShape::Primitive(primitive) => _ = builder.push(primitive, material),
            BuiltShape::Plane(plane) => _ = builder.push_plane(plane, material),
            BuiltShape::Mesh(mesh) => {
                let refusal = |e: crate::shapes::ShapeError| (e.to_string(), None);
                builder
                    .push_mesh(&mesh, material)
                    .map_err(|e| refused(refusal(e)))?;
            }
        }
        Ok(())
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

    fn sphere_at(centre: Coordinates, radius: f32, material: &str) -> SceneShape {
        let radius = Radius::new(radius).expect("a radius");
        SceneShape {
            shape: ShapeDescription::Sphere { centre, radius },
            material: material.to_owned(),
        }
    }

    fn sphere(radius: f32, material: &str) -> SceneShape {
        sphere_at(at(0.0, 0.0, 0.0), radius, material)
    }

    fn parse(text: &str) -> Result<Vec<SceneShape>, String> {
        let root = toml::de::DeTable::parse(text).map_err(|e| e.message().to_owned())?;
        let (_, shapes) = root.into_inner().into_iter().next().expect("[[shapes]]");
        let read = |item| SceneShape::read_item(item, "[[shapes]]");
        crate::scene::describe::sections::read_list("shapes", shapes, read).map_err(|e| e.message)
    }

    #[test]
    fn each_type_reads_its_keys_and_refuses_the_others() {
        let disc = "[[shapes]]\ntype = \"disc\"\ncentre = [0, 0, 0]\nnormal = [0, 0, 1]\n\
                    material = \"m\"\n";
        assert_eq!(
            parse(&format!("{disc}radius = 2.0\n")),
            Ok(vec![SceneShape {
                shape: ShapeDescription::Disc {
                    centre: at(0.0, 0.0, 0.0),
                    normal: Direction::new(Vec3::Z).expect("a direction"),
                    radius: Radius::new(2.0).expect("a radius"),
                },
                material: "m".into(),
            }])
        );
        // `material`, read after `radius`, is not taken for its misspelling; `radus` is.
        assert_eq!(
            parse(disc),
            Err("a disc shape needs the key `radius`".into())
        );
        assert_eq!(
            parse(&format!("{disc}radus = 2.0\n")),
            Err("a disc shape needs the key `radius` (and has no key `radus`)".into())
        );
        let e = parse(&format!("{disc}radius = 2.0\np0 = [0, 0, 0]\n")).unwrap_err();
        assert_eq!(
            e,
            "a disc shape has no key `p0` (its keys: type, centre, normal, radius, material)"
        );
    }

    #[test]
    fn valid_shapes_build_in_order() {
        let shapes = [
            sphere(1.0, "white"),
            SceneShape {
                shape: ShapeDescription::Plane {
                    point: at(0.0, -1.0, 0.0),
                    normal: Direction::new(Vec3::new(0.0, 1e20, 0.0)).expect("a direction"),
                },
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
        let mesh = SceneShape {
            shape: ShapeDescription::Mesh {
                path: "meshes/none.obj".into(),
            },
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
