//! An area light: a shape that emits a constant radiance from its front face (from both faces
//! when the scene says so), sampled by the lecture's estimator with as many points per shading
//! point as the scene asks.

use drt_common::light::{Light, LightSample};
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::area_shape::{AreaShape, SurfacePoint};
use crate::cone::sample_sphere_cone;
use crate::geometry_term::solid_angle_density;

/// How a sphere light's points are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum SphereSampling {
    /// Uniform over its whole area.
    Area,
    /// Uniform in the cone of directions it fills, when the shading point is outside it.
    #[default]
    Cone,
}

/// Why an area light cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AreaLightError {
    /// The radiance is negative, NaN or infinite.
    #[error("an area light's radiance must be finite and non-negative, not {0}")]
    Radiance(Vec3),
    /// The light has no area.
    #[error("an area light must have an area, not {0}")]
    NoArea(f32),
    /// No samples.
    #[error("an area light takes at least one sample per shading point")]
    NoSamples,
}

/// A light of radiance `L` over the area of its shape.
#[derive(Debug, Clone, PartialEq)]
pub struct AreaLight {
    shape: AreaShape,
    radiance: Vec3,
    two_sided: bool,
    samples: u32,
    sphere_sampling: SphereSampling,
    area: f32,
}

impl AreaLight {
    /// `shape` emitting `radiance` from its front face (from both when `two_sided`), drawn
    /// `samples` times per shading point; a sphere's points as `sphere_sampling` says.
    ///
    /// # Errors
    /// [`AreaLightError`] for a radiance that is not finite and non-negative, a shape of no area,
    /// or no samples.
    pub fn new(
        shape: AreaShape,
        radiance: Vec3,
        two_sided: bool,
        samples: u32,
        sphere_sampling: SphereSampling,
    ) -> Result<Self, AreaLightError> {
        if !(radiance.is_finite() && radiance.cmpge(Vec3::ZERO).all()) {
            return Err(AreaLightError::Radiance(radiance));
        }
        let area = shape.area();
        if !(area > 0.0 && area.is_finite()) {
            return Err(AreaLightError::NoArea(area));
        }
        if samples == 0 {
            return Err(AreaLightError::NoSamples);
        }
        Ok(Self {
            shape,
            radiance,
            two_sided,
            samples,
            sphere_sampling,
            area,
        })
    }

    /// The shape.
    #[must_use]
    pub fn shape(&self) -> &AreaShape {
        &self.shape
    }

    /// The emitted radiance.
    #[must_use]
    pub fn radiance(&self) -> Vec3 {
        self.radiance
    }

    /// Whether both faces emit.
    #[must_use]
    pub fn two_sided(&self) -> bool {
        self.two_sided
    }

    /// How a sphere's points are drawn (the shape of any other light ignores it).
    #[must_use]
    pub fn sphere_sampling(&self) -> SphereSampling {
        self.sphere_sampling
    }

    /// The area of the shape, whose reciprocal is the density of a point drawn uniformly on it.
    #[must_use]
    pub fn area(&self) -> f32 {
        self.area
    }

    // ANCHOR: light_sample
    /// The light sample toward `x` of the surface point `y` drawn with density `area_density`
    /// per unit area; `None` where it sends nothing to `x`.
    fn toward(&self, x: Vec3, y: SurfacePoint, area_density: f32) -> Option<LightSample> {
        // SOLUTION: one light point seen from x: where it lies, its cosine, whether it emits
        // ω from x to y, cos θ_y = −ω·n_y (its magnitude if two-sided), p_ω by the geometry term.
        // The tests: no sample behind a one-sided light or edge-on, nothing non-finite on it.
        // DETAIL: the direction ω from x to y and the cosine at the light, cos θ_y = −ω·n_y.
        // The front face alone emits (cos θ_y > 0) unless the light is two-sided (|cos θ_y|);
        // the density per unit solid angle comes from the geometry term.
        let to_light = y.point - x;
        let distance_squared = to_light.length_squared();
        let direction = to_light / distance_squared.sqrt();
        let cos_light = -direction.dot(y.normal);
        let cos_light = if self.two_sided {
            cos_light.abs()
        } else {
            cos_light
        };
        if !(cos_light > 0.0 && direction.is_finite()) {
            return None;
        }
        let pdf = solid_angle_density(area_density, distance_squared, cos_light)?;
        Some(LightSample {
            point: y.point,
            direction,
            radiance: self.radiance,
            pdf,
            normal: Some(y.normal),
        })
        // END SOLUTION
    }
    // ANCHOR_END: light_sample
}

impl Light for AreaLight {
    fn sample_count(&self) -> u32 {
        self.samples
    }

    /// A point of the light drawn with the sample's next 2-D dimension: uniform by area, or for a
    /// sphere seen from outside uniform in its cone of directions.
    fn sample_incident(&self, x: Vec3, samples: &mut SampleStream<'_>) -> Option<LightSample> {
        let u = samples.next_2d();
        if let (AreaShape::Sphere(sphere), SphereSampling::Cone) =
            (&self.shape, self.sphere_sampling)
            && let Some(cone) = sample_sphere_cone(sphere.centre(), sphere.radius(), x, u)
        {
            let direction = (cone.point - x).normalize_or_zero();
            return (direction != Vec3::ZERO).then_some(LightSample {
                point: cone.point,
                direction,
                radiance: self.radiance,
                pdf: cone.density,
                normal: Some(cone.normal),
            });
        }
        self.toward(x, self.shape.sample(u), 1.0 / self.area)
    }
}
