//! Area lights in a scene file, beside chapter 03's `type = "point"`: the shapes
//! `parallelogram` (`p0`, `p1`, `p2`), `triangle` (`p0`, `p1`, `p2`), `disc` (`centre`,
//! `normal`, `radius`), `sphere` (`centre`, `radius`) and `mesh` (`path`, an OBJ file), each with
//! a `radiance` and optional `two_sided` (false: the front face alone emits), `samples` (1) and,
//! for a sphere, `sampling` (`cone` or `area`).

use std::path::Path;

use drt_common::limits::check_size;
use drt_common::scene::describe::Colour;
use drt_common::scene::{BuiltShape, Keys, Kind, ReadError, ReadKind, Refusal, ShapeDescription};
use drt_common::shapes::Primitive;
use serde::Deserialize;

use crate::area_light::{AreaLight, SphereSampling};
use crate::area_shape::{AreaShape, TriangleSet};
use crate::emitter::Emitter;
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

/// `type = "parallelogram"`, `"triangle"`, `"disc"`, `"sphere"` or `"mesh"`: an area light, its
/// shape's keys and the light's.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaLightDescription {
    /// Its shape: any of chapter 03's but the plane, which has no finite area.
    pub shape: ShapeDescription,
    /// The radiance it emits.
    pub radiance: Colour,
    /// Whether the back face emits too; false when absent.
    pub two_sided: bool,
    /// Samples per shading point; 1 when absent.
    pub samples: u32,
    /// How a sphere's points are drawn: `sampling`, a sphere's key alone.
    pub sampling: SphereSampling,
}

impl AreaLightDescription {
    /// The light's surface, which cameras and mirrors see.
    #[must_use]
    pub fn emitter(&self) -> Emitter {
        Emitter {
            radiance: self.radiance.vec3(),
            two_sided: self.two_sided,
        }
    }
}

impl Kind for AreaLightDescription {
    const NAME: &'static str = "area light";
    type Built = SceneLight;

    fn name(&self) -> &'static str {
        self.shape.kind()
    }

    /// The light; refused for a shape without area or smaller than the ray offsets where it
    /// lies, a negative radiance or a mesh without triangles.
    fn build(&self, scene_file: &Path) -> Result<SceneLight, Refusal> {
        let shape = build_area_shape(&self.shape, scene_file)?;
        let radiance = self.radiance.vec3();
        AreaLight::new(shape, radiance, self.two_sided, self.samples, self.sampling)
            .map(SceneLight::Area)
            .map_err(|e| (e.to_string(), None))
    }
}

impl ReadKind for AreaLightDescription {
    const NAMES: &'static [&'static str] = &["parallelogram", "triangle", "disc", "sphere", "mesh"];

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        let shape = ShapeDescription::read(keys)?;
        let sampling = match shape {
            ShapeDescription::Sphere { .. } => keys.optional_by_name("sampling")?,
            _ => None,
        };
        Ok(Self {
            shape,
            radiance: keys.required("radiance")?,
            two_sided: keys.optional("two_sided")?.unwrap_or(false),
            samples: keys.optional("samples")?.map_or(1, |LightSamples(n)| n),
            sampling: sampling.unwrap_or_default(),
        })
    }
}

/// Checks that each side of a light parallelogram or triangle is no smaller than the ray offsets
/// where it lies, at least [`drt_common::limits::min_radius`] of its largest coordinate, as a
/// sphere's or disc's radius is when the shape is built.
fn check_sides(shape: &ShapeDescription) -> Result<(), Refusal> {
    let (ShapeDescription::Parallelogram { p0, p1, p2 }
    | ShapeDescription::Triangle { p0, p1, p2 }) = *shape
    else {
        return Ok(());
    };
    let side =
        |what, key, at, size| check_size(what, at, size).map_err(|e| (e.to_string(), Some(key)));
    let [p0, p1, p2] = [p0.vec3(), p1.vec3(), p2.vec3()];
    let at = p0.abs().max(p1.abs()).max(p2.abs());
    side("side from p0 to p1", "p1", at, p0.distance(p1))?;
    side("side from p0 to p2", "p2", at, p0.distance(p2))?;
    if matches!(shape, ShapeDescription::Triangle { .. }) {
        side("side from p1 to p2", "p2", at, p1.distance(p2))?;
    }
    Ok(())
}

/// The light's `shape`, built as a shape of the scene is, meshes read relative to `scene_file`;
/// the message and the key at fault when it is refused: a plane, a size below the ray offsets, a
/// shape its constructor refuses, or one that reaches out of the supported cube.
fn build_area_shape(shape: &ShapeDescription, scene_file: &Path) -> Result<AreaShape, Refusal> {
    check_sides(shape)?;
    Ok(match shape.build(scene_file)? {
        BuiltShape::Primitive(Primitive::Parallelogram(s)) => AreaShape::Parallelogram(s),
        BuiltShape::Primitive(Primitive::Triangle(s)) => AreaShape::Triangle(s),
        BuiltShape::Primitive(Primitive::Disc(s)) => AreaShape::Disc(s),
        BuiltShape::Primitive(Primitive::Sphere(s)) => AreaShape::Sphere(s),
        BuiltShape::Plane(_) => {
            let message = "a plane has no finite area to emit from: it cannot be a light";
            return Err((message.to_owned(), Some("type")));
        }
        BuiltShape::Mesh(mesh) => {
            let triangles = mesh.shapes().map_err(|e| (e.to_string(), None))?;
            let set = TriangleSet::new(triangles).map_err(|e| (e.to_string(), Some("path")))?;
            AreaShape::Mesh(set)
        }
    })
}
