//! Lights in a scene file: chapter 03's `type = "point"`, and area lights of the shapes
//! `parallelogram` (`p0`, `p1`, `p2`), `triangle` (`p0`, `p1`, `p2`), `disc` (`centre`,
//! `normal`, `radius`), `sphere` (`centre`, `radius`) and `mesh` (`path`, an OBJ file), each with
//! a `radiance` and optional `two_sided` (false: the front face alone emits), `samples` (1) and,
//! for a sphere, `sampling` (`cone` or `area`). Every key is read at its position.

use std::path::{Path, PathBuf};

use drt_common::light::PointLight;
use drt_common::limits::{check_coordinates, check_size};
use drt_common::scene::describe::keys::{Kind, deserialize_kind, only, required};
use drt_common::scene::describe::{Colour, Coordinates, Direction, Radius};
use drt_common::scene::{
    BuildLight, LightDescription, Refusal, ShapeDescription, optional_by_name, relative_to,
};
use drt_common::shapes::{Disc, Parallelogram, Sphere, Triangle, TriangleMesh};
use serde::Deserialize;

use crate::area_light::{AreaLight, SphereSampling};
use crate::area_shape::{AreaShape, TriangleSet};
use crate::scene_light::SceneLight;

/// The most samples an area light may take per shading point.
pub const MAX_LIGHT_SAMPLES: u32 = 1024;

/// An area light's `samples`: from 1 to [`MAX_LIGHT_SAMPLES`], refused where written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct LightSamples(u32);

impl<'de> Deserialize<'de> for LightSamples {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        let samples = u32::deserialize(deserializer)?;
        if (1..=MAX_LIGHT_SAMPLES).contains(&samples) {
            Ok(Self(samples))
        } else {
            Err(serde::de::Error::custom(format!(
                "{samples} samples per shading point: between 1 and {MAX_LIGHT_SAMPLES}"
            )))
        }
    }
}

/// The shape of an area light as a scene file describes it.
#[derive(Debug, Clone, PartialEq)]
pub enum AreaShapeDescription {
    /// `p0`, `p1`, `p2`: the lecture's parallelogram.
    Parallelogram([Coordinates; 3]),
    /// `p0`, `p1`, `p2`.
    Triangle([Coordinates; 3]),
    /// `centre`, `normal`, `radius`.
    Disc(Coordinates, Direction, Radius),
    /// `centre`, `radius`.
    Sphere(Coordinates, Radius),
    /// An OBJ file, relative to the scene file.
    Mesh(PathBuf),
}

/// A light as a chapter 08 scene file describes it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(try_from = "LightFields")]
pub enum SceneLightDescription {
    /// Chapter 03's point light.
    Point(LightDescription),
    /// An area light.
    Area {
        /// Its shape.
        shape: AreaShapeDescription,
        /// The radiance it emits.
        radiance: Colour,
        /// Whether the back face emits too.
        two_sided: bool,
        /// Samples per shading point.
        samples: u32,
        /// How a sphere's points are drawn.
        sampling: SphereSampling,
    },
}

/// The `type` of a light.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum LightKind {
    Point,
    Parallelogram,
    Triangle,
    Disc,
    Sphere,
    Mesh,
}

impl Kind for LightKind {
    const ITEM: &'static str = "light";
    const NAMES: &'static [(&'static str, Self)] = &[
        ("point", Self::Point),
        ("parallelogram", Self::Parallelogram),
        ("triangle", Self::Triangle),
        ("disc", Self::Disc),
        ("sphere", Self::Sphere),
        ("mesh", Self::Mesh),
    ];
}

/// Every key a light of any type may have.
#[derive(Debug, Deserialize)]
#[serde(
    deny_unknown_fields,
    expecting = "a light: a table with a `type` and its keys, written [[lights]]"
)]
struct LightFields {
    #[serde(rename = "type", deserialize_with = "deserialize_kind")]
    kind: LightKind,
    position: Option<Coordinates>,
    intensity: Option<Colour>,
    p0: Option<Coordinates>,
    p1: Option<Coordinates>,
    p2: Option<Coordinates>,
    centre: Option<Coordinates>,
    normal: Option<Direction>,
    radius: Option<Radius>,
    path: Option<PathBuf>,
    radiance: Option<Colour>,
    two_sided: Option<bool>,
    samples: Option<LightSamples>,
    #[serde(default, deserialize_with = "optional_by_name")]
    sampling: Option<SphereSampling>,
}

impl TryFrom<LightFields> for SceneLightDescription {
    type Error = String;

    fn try_from(f: LightFields) -> Result<Self, String> {
        let present = [
            ("position", f.position.is_some()),
            ("intensity", f.intensity.is_some()),
            ("p0", f.p0.is_some()),
            ("p1", f.p1.is_some()),
            ("p2", f.p2.is_some()),
            ("centre", f.centre.is_some()),
            ("normal", f.normal.is_some()),
            ("radius", f.radius.is_some()),
            ("path", f.path.is_some()),
            ("radiance", f.radiance.is_some()),
            ("two_sided", f.two_sided.is_some()),
            ("samples", f.samples.is_some()),
            ("sampling", f.sampling.is_some()),
        ];
        let name = f.kind.name();
        let area_keys = |shape: &[&'static str]| -> Vec<&'static str> {
            let mut keys = shape.to_vec();
            keys.extend(["radiance", "two_sided", "samples"]);
            keys
        };
        let corners = |f: &LightFields| -> Result<[Coordinates; 3], String> {
            Ok([
                required(name, "p0", f.p0)?,
                required(name, "p1", f.p1)?,
                required(name, "p2", f.p2)?,
            ])
        };
        let shape = match f.kind {
            LightKind::Point => {
                only(name, &["position", "intensity"], &present)?;
                return Ok(Self::Point(LightDescription::Point {
                    position: required(name, "position", f.position)?,
                    intensity: required(name, "intensity", f.intensity)?,
                }));
            }
            LightKind::Parallelogram => {
                only(name, &area_keys(&["p0", "p1", "p2"]), &present)?;
                AreaShapeDescription::Parallelogram(corners(&f)?)
            }
            LightKind::Triangle => {
                only(name, &area_keys(&["p0", "p1", "p2"]), &present)?;
                AreaShapeDescription::Triangle(corners(&f)?)
            }
            LightKind::Disc => {
                only(name, &area_keys(&["centre", "normal", "radius"]), &present)?;
                AreaShapeDescription::Disc(
                    required(name, "centre", f.centre)?,
                    required(name, "normal", f.normal)?,
                    required(name, "radius", f.radius)?,
                )
            }
            LightKind::Sphere => {
                only(
                    name,
                    &area_keys(&["centre", "radius", "sampling"]),
                    &present,
                )?;
                AreaShapeDescription::Sphere(
                    required(name, "centre", f.centre)?,
                    required(name, "radius", f.radius)?,
                )
            }
            LightKind::Mesh => {
                only(name, &area_keys(&["path"]), &present)?;
                AreaShapeDescription::Mesh(required(name, "path", f.path.clone())?)
            }
        };
        Ok(Self::Area {
            shape,
            radiance: required(name, "radiance", f.radiance)?,
            two_sided: f.two_sided.unwrap_or(false),
            samples: f.samples.map_or(1, |LightSamples(n)| n),
            sampling: f.sampling.unwrap_or_default(),
        })
    }
}

impl AreaShapeDescription {
    /// The same shape as a chapter 03 shape of material `material`, for the geometry: what
    /// cameras, mirrors and shadow rays meet.
    #[must_use]
    pub fn shape_description(&self, material: String) -> ShapeDescription {
        match *self {
            Self::Parallelogram([p0, p1, p2]) => ShapeDescription::Parallelogram {
                p0,
                p1,
                p2,
                material,
            },
            Self::Triangle([p0, p1, p2]) => ShapeDescription::Triangle {
                p0,
                p1,
                p2,
                material,
            },
            Self::Disc(centre, normal, radius) => ShapeDescription::Disc {
                centre,
                normal,
                radius,
                material,
            },
            Self::Sphere(centre, radius) => ShapeDescription::Sphere {
                centre,
                radius,
                material,
            },
            Self::Mesh(ref path) => ShapeDescription::Mesh {
                path: path.clone(),
                material,
            },
        }
    }

    /// Checks that the light is no smaller than the ray offsets where it lies: a sphere's or
    /// disc's radius, and each side of a parallelogram or triangle, at least
    /// [`drt_common::limits::min_radius`] of its largest coordinate. A mesh's triangles are
    /// checked as shapes.
    fn check_size(&self) -> Result<(), Refusal> {
        let size = |what, key, at, size| {
            check_size(what, at, size).map_err(|e| (e.to_string(), Some(key)))
        };
        match *self {
            Self::Disc(centre, _, radius) | Self::Sphere(centre, radius) => {
                size("radius", "radius", centre.vec3(), radius.get())
            }
            Self::Parallelogram([p0, p1, p2]) | Self::Triangle([p0, p1, p2]) => {
                let [p0, p1, p2] = [p0.vec3(), p1.vec3(), p2.vec3()];
                let at = p0.abs().max(p1.abs()).max(p2.abs());
                size("side from p0 to p1", "p1", at, p0.distance(p1))?;
                size("side from p0 to p2", "p2", at, p0.distance(p2))?;
                if matches!(self, Self::Triangle(_)) {
                    size("side from p1 to p2", "p2", at, p1.distance(p2))?;
                }
                Ok(())
            }
            Self::Mesh(_) => Ok(()),
        }
    }

    /// The shape, meshes read relative to `scene_file`; the message and the key at fault when
    /// it is refused: a size below the ray offsets, a shape its constructor refuses, or one
    /// that reaches out of the supported cube.
    fn build(&self, scene_file: &Path) -> Result<AreaShape, Refusal> {
        self.check_size()?;
        let shape = self.build_shape(scene_file)?;
        // A mesh's vertices were checked as they were read.
        let bounds = match &shape {
            AreaShape::Parallelogram(s) => s.bounds(),
            AreaShape::Triangle(s) => s.bounds(),
            AreaShape::Disc(s) => s.bounds(),
            AreaShape::Sphere(s) => s.bounds(),
            AreaShape::Mesh(_) => return Ok(shape),
        };
        for corner in [bounds.min, bounds.max] {
            check_coordinates("a point of the light at", corner)
                .map_err(|e| (e.to_string(), None))?;
        }
        Ok(shape)
    }

    /// The shape, meshes read relative to `scene_file`, as its constructor builds it.
    fn build_shape(&self, scene_file: &Path) -> Result<AreaShape, Refusal> {
        let refused = |e: drt_common::shapes::ShapeError| (e.to_string(), None);
        Ok(match *self {
            Self::Parallelogram([p0, p1, p2]) => AreaShape::Parallelogram(
                Parallelogram::new(p0.vec3(), p1.vec3(), p2.vec3()).map_err(refused)?,
            ),
            Self::Triangle([p0, p1, p2]) => AreaShape::Triangle(
                Triangle::new(p0.vec3(), p1.vec3(), p2.vec3()).map_err(refused)?,
            ),
            Self::Disc(centre, normal, radius) => AreaShape::Disc(
                Disc::new(centre.vec3(), normal.vec3(), radius.get()).map_err(refused)?,
            ),
            Self::Sphere(centre, radius) => {
                AreaShape::Sphere(Sphere::new(centre.vec3(), radius.get()).map_err(refused)?)
            }
            Self::Mesh(ref path) => {
                let mesh = TriangleMesh::load_obj(&relative_to(scene_file, path))
                    .map_err(|e| (e.to_string(), Some("path")))?;
                let triangles = mesh.shapes().map_err(refused)?;
                let set = TriangleSet::new(triangles).map_err(|e| (e.to_string(), Some("path")))?;
                AreaShape::Mesh(set)
            }
        })
    }
}

impl SceneLightDescription {
    /// The `type` as the file writes it.
    #[must_use]
    pub fn kind(&self) -> &'static str {
        match self {
            Self::Point(_) => LightKind::Point.name(),
            Self::Area { shape, .. } => match shape {
                AreaShapeDescription::Parallelogram(_) => LightKind::Parallelogram.name(),
                AreaShapeDescription::Triangle(_) => LightKind::Triangle.name(),
                AreaShapeDescription::Disc(..) => LightKind::Disc.name(),
                AreaShapeDescription::Sphere(..) => LightKind::Sphere.name(),
                AreaShapeDescription::Mesh(_) => LightKind::Mesh.name(),
            },
        }
    }
}

impl BuildLight for SceneLightDescription {
    type Light = SceneLight;

    fn kind(&self) -> &'static str {
        SceneLightDescription::kind(self)
    }

    /// The light; refused for an area light whose shape has no area, a negative radiance or a
    /// mesh without triangles.
    fn build(&self, scene_file: &Path) -> Result<SceneLight, Refusal> {
        match self {
            Self::Point(LightDescription::Point {
                position,
                intensity,
            }) => PointLight::new(position.vec3(), intensity.vec3())
                .map(SceneLight::Point)
                .map_err(|e| (e.to_string(), None)),
            Self::Area {
                shape,
                radiance,
                two_sided,
                samples,
                sampling,
            } => {
                let shape = shape.build(scene_file)?;
                AreaLight::new(shape, radiance.vec3(), *two_sided, *samples, *sampling)
                    .map(SceneLight::Area)
                    .map_err(|e| (e.to_string(), None))
            }
        }
    }
}
