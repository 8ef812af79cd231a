//! The density with which a light's sample would have drawn a direction that a path found by
//! other means: what multiple importance sampling weighs a lobe's ray that hits a light against.
//!
//! Chapter 08 draws a point `y` of an area light from a shading point `x` uniformly by area,
//! density `1/A`, or a sphere's over the cone it fills, density `1/(2π(1 − cos α))`; per unit
//! solid angle at `x` the first is `|x − y|² / (A·cos θ_y)` (chapter 08's geometry term). A
//! point light is a delta: no lobe's ray can find it, and it is never weighed.

use ch08_area_lights::area_light::{AreaLight, SphereSampling};
use ch08_area_lights::area_shape::AreaShape;
use ch08_area_lights::cone::cone_direction;
use ch08_area_lights::geometry_term::solid_angle_density;
use ch08_area_lights::scene_light::SceneLight;
use drt_common::light::Light;
use glam::{Vec2, Vec3};

/// A light whose samples a path tracer can weigh.
pub trait LightDensity: Light {
    /// Whether the light is a delta distribution (a point light), which only its own samples
    /// find.
    fn is_delta(&self) -> bool;

    /// The density per unit solid angle at `x` with which one of the light's samples would draw
    /// the unit `direction`, along which a ray from `x` meets the light at `y`, where its
    /// shape's own unit normal is `normal`; 0 where no sample draws it (its back face, for a
    /// one-sided light) and for a delta light.
    ///
    /// The cosine at the light is taken with `direction` and the distance along it, not with
    /// `y − x`: a ray that grazes the surface it leaves meets it again close by, where the part
    /// of `y − x` across the ray (the offset of its origin) is no longer small.
    fn density_toward(&self, x: Vec3, direction: Vec3, y: Vec3, normal: Vec3) -> f32;
}

impl LightDensity for AreaLight {
    fn is_delta(&self) -> bool {
        false
    }

    fn density_toward(&self, x: Vec3, direction: Vec3, y: Vec3, normal: Vec3) -> f32 {
        if let (AreaShape::Sphere(sphere), SphereSampling::Cone) =
            (self.shape(), self.sphere_sampling())
        {
            let distance = (sphere.centre() - x).length();
            // From outside, chapter 08 draws over the cone; from on or inside it, by area.
            if distance > sphere.radius() {
                let (_, _, density) = cone_direction(distance, sphere.radius(), Vec2::ZERO);
                return if density.is_finite() { density } else { 0.0 };
            }
        }
        // The distance along the ray: the part of y − x across it is the origin's offset.
        let distance = (y - x).dot(direction);
        let cos_light = -direction.dot(normal);
        let cos_light = if self.two_sided() {
            cos_light.abs()
        } else {
            cos_light
        };
        if !(cos_light > 0.0 && distance > 0.0) {
            return 0.0;
        }
        solid_angle_density(1.0 / self.area(), distance * distance, cos_light).unwrap_or(0.0)
    }
}

impl LightDensity for SceneLight {
    fn is_delta(&self) -> bool {
        matches!(self, Self::Point(_))
    }

    fn density_toward(&self, x: Vec3, direction: Vec3, y: Vec3, normal: Vec3) -> f32 {
        match self {
            Self::Point(_) => 0.0,
            Self::Area(light) => light.density_toward(x, direction, y, normal),
        }
    }
}
