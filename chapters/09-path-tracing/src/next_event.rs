//! Next-event estimation: at a smooth surface, the light arriving straight from the light
//! sources, by chapter 08's light samples, each weighed against the lobe's own chance of drawing
//! the same direction.

use drt_common::accel::RayQueries;
use drt_common::geometry::{Hit, Ray};
use drt_common::light::LightSample;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::light_density::LightDensity;
use crate::mis::power_heuristic;
use crate::scattering::Scattering;

/// Which light samples a vertex draws, and how they are weighed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LightSampling {
    /// Only the delta lights', which nothing else finds: the lobe alone finds the others.
    DeltaOnly,
    /// Every light's, each weighing 1: nothing else counts the light they find.
    Whole,
    /// Every light's, each weighed by the power heuristic against one draw of the lobe.
    Weighed,
}

// ANCHOR: next_event
/// The light reaching `hit` (oriented toward the viewer) straight from `lights`, reflected by
/// `material` toward `wo`, each light's `sample_count()` samples averaged, the shadow rays at
/// `time` through `geometry`: the sum over lights of `w·f·L·cos θ / p` for the unblocked
/// samples, with `w` as `sampling` says.
///
/// Drawn and summed exactly as chapter 08's direct light is (the same dimensions, the same
/// order), so that with every weight 1 it is chapter 08's, bit for bit.
#[allow(clippy::too_many_arguments)]
pub fn next_event<M: Scattering, L: LightDensity, G: RayQueries>(
    geometry: &G,
    lights: &[L],
    material: &M,
    hit: &Hit,
    wo: Vec3,
    time: f32,
    sampling: LightSampling,
    samples: &mut SampleStream<'_>,
) -> Vec3 {
    let mut sum = Vec3::ZERO;
    for light in lights {
        if sampling == LightSampling::DeltaOnly && !light.is_delta() {
            continue;
        }
        let count = light.sample_count();
        let weighed = sampling == LightSampling::Weighed && !light.is_delta();
        let mut light_sum = Vec3::ZERO;
        for _ in 0..count {
            if let Some(sample) = light.sample_incident(hit.point, samples) {
                let shadow = |ray: &Ray| geometry.occluded(&ray.with_time(time));
                let weighing = weighed.then_some(count);
                light_sum += contribution(material, hit, wo, &sample, weighing, shadow);
            }
        }
        // Exact for one sample: x / 1 is x.
        sum += light_sum / count as f32;
    }
    sum
}
// ANCHOR_END: next_event

// ANCHOR: contribution
/// What one light `sample` brings to `hit` (oriented toward the viewer), reflected by `material`
/// toward `wo`: `w·f·L·cos θ / p` when `occluded` finds its shadow ray unblocked, `w` the power
/// heuristic against one draw of the lobe when `weighing` gives the light's sample count, else 1.
pub fn contribution<M: Scattering>(
    material: &M,
    hit: &Hit,
    wo: Vec3,
    sample: &LightSample,
    weighing: Option<u32>,
    occluded: impl Fn(&Ray) -> bool,
) -> Vec3 {
    // SOLUTION: one light sample's contribution w·f·L·cos θ / p, w the power heuristic
    // A light behind the surface (by either normal) sends nothing; an unblocked sample brings
    // f·L·cos θ/p, weighed against the lobe's density of its direction unless w is 1.
    // DETAIL: zero when cos θ = ω·n_s ≤ 0 or ω·n_g ≤ 0, when f is zero, or when the sample's
    // shadow ray is occluded. The weight is power_heuristic(count, p, 1, the lobe's density of ω)
    // when `weighing` is Some(count), else 1. Return f·L·(cos θ/p)·w, in that order.
    let cos_theta = sample.direction.dot(hit.shading_normal);
    if cos_theta <= 0.0 || sample.direction.dot(hit.geometric_normal) <= 0.0 {
        return Vec3::ZERO;
    }
    let f = material.reflectance(hit, wo, sample.direction);
    if f == Vec3::ZERO || occluded(&sample.shadow_ray(hit)) {
        return Vec3::ZERO;
    }
    let weight = match weighing {
        Some(count) => {
            let lobe = material.lobe_density(hit, wo, sample.direction);
            power_heuristic(count, sample.pdf, 1, lobe)
        }
        None => 1.0,
    };
    f * sample.radiance * (cos_theta / sample.pdf) * weight
    // END SOLUTION
}
// ANCHOR_END: contribution
