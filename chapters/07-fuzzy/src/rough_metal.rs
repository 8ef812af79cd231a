//! What comes next: a rough metal of the microfacet theory (GGX), for comparison with the
//! lecture's blur disc.

use drt_common::geometry::Hit;
use drt_common::material::Mirror;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::microfacet::{Ggx, sample_reflection_about};

/// A metal of reflectance `R` (its Fresnel factor taken as constant) whose surface is a GGX
/// distribution of microfacet mirrors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoughMetal {
    /// The reflectance, as a smooth mirror's.
    pub mirror: Mirror,
    /// The distribution of its microfacets' normals.
    pub ggx: Ggx,
}

impl RoughMetal {
    /// The ray a path follows from `hit` for a ray arriving along the unit `direction`: a
    /// reflection about a visible microfacet normal, weighted by `R·G2/G1`. `None` when it points
    /// into the surface — the microfacet theory's own loss of energy, the light that would scatter
    /// again among the facets.
    pub fn follow(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> Option<(Vec3, Vec3)> {
        let hit = hit.oriented_towards(-direction);
        let xi = samples.next_2d();
        let (d, weight) = sample_reflection_about(&self.ggx, hit.shading_normal, -direction, xi)?;
        (d.dot(hit.geometric_normal) > 0.0).then(|| (d, weight * self.mirror.reflectance()))
    }
}
