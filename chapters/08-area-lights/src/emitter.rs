//! What a camera or a mirror sees of an area light: its radiance, from its front face only
//! unless it is two-sided.

use drt_common::geometry::Hit;
use drt_common::material::{Material, Scatter};
use drt_common::rng::StreamRng;
use glam::Vec3;

/// The surface of an area light of radiance `radiance`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Emitter {
    /// The emitted radiance.
    pub radiance: Vec3,
    /// Whether the back face emits too.
    pub two_sided: bool,
}

/// An emitter reflects nothing and light samples do not reach it.
impl Material for Emitter {
    /// `L` toward the front face's side (where the shape's own normal points), and toward the
    /// back only when two-sided.
    fn emitted(&self, hit: &Hit, wo: Vec3) -> Vec3 {
        if self.two_sided || wo.dot(hit.geometric_normal) > 0.0 {
            self.radiance
        } else {
            Vec3::ZERO
        }
    }

    fn gathers_light(&self) -> bool {
        false
    }

    fn brdf(&self, _hit: &Hit, _wo: Vec3, _wi: Vec3) -> Vec3 {
        Vec3::ZERO
    }

    fn scatter(&self, _hit: &Hit, _wo: Vec3, _rng: &mut StreamRng) -> Option<Scatter> {
        None
    }
}
