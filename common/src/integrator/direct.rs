//! Direct light from the light sources, with hard shadows: the part of Whitted's model that every
//! integrator of the workspace shares.

use glam::Vec3;

use crate::accel::RayQueries;
use crate::geometry::Hit;
use crate::light::Light;
use crate::material::Material;
use crate::sampler::SampleStream;

/// The light reaching `hit` (oriented toward the viewer) directly from every one of `lights`,
/// reflected by `material` toward `wo`: the sum over lights of `f_r · L_i · cos θ / pdf` for the
/// samples a shadow ray at `time` finds unblocked in `geometry`, each light's samples averaged.
/// A material that light samples cannot reach ([`Material::gathers_light`] false: an emitter, a
/// mirror) draws no sample and traces no shadow ray.
pub fn direct_light<M: Material, L: Light, G: RayQueries>(
    geometry: &G,
    lights: &[L],
    material: &M,
    hit: &Hit,
    wo: Vec3,
    time: f32,
    samples: &mut SampleStream<'_>,
) -> Vec3 {
    let mut sum = Vec3::ZERO;
    if !material.gathers_light() {
        return sum;
    }
    for light in lights {
        let count = light.sample_count();
        let mut light_sum = Vec3::ZERO;
        for _ in 0..count {
            let Some(sample) = light.sample_incident(hit.point, samples) else {
                continue;
            };
            let cos_theta = sample.direction.dot(hit.shading_normal);
            // A light behind the surface (by either normal) sends nothing to this side.
            if cos_theta <= 0.0 || sample.direction.dot(hit.geometric_normal) <= 0.0 {
                continue;
            }
            let brdf = material.brdf(hit, wo, sample.direction);
            if brdf == Vec3::ZERO {
                continue;
            }
            let shadow = sample.shadow_ray(hit).with_time(time);
            if !geometry.occluded(&shadow) {
                light_sum += brdf * sample.radiance * (cos_theta / sample.pdf);
            }
        }
        // Exact for one sample: x / 1 is x.
        sum += light_sum / count as f32;
    }
    sum
}
