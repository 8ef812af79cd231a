//! A dielectric surface: glass of index `η`, which reflects the Fresnel fraction of the light and
//! refracts the rest.

use drt_common::geometry::Hit;
use drt_common::limits::number;
use drt_common::material::reflect;
use glam::Vec3;

use crate::choice::{Branch, RayChoice, choose};
use crate::fresnel::{fresnel_exact, fresnel_schlick};
use crate::interface::Interface;
use crate::refraction::refract;

/// Which Fresnel reflectance a dielectric uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum FresnelModel {
    /// The exact unpolarised equations.
    #[default]
    Exact,
    /// Schlick's approximation, with the larger angle.
    Schlick,
}

/// The largest index of refraction, and the inverse of the smallest: every transparent medium
/// has an index between 1 and about 4 (germanium, in the infrared), so the ratio of two lies
/// within [1/4, 4]; [1/10, 10] holds them all, and keeps `η²`, `1/η²` and the Fresnel terms far
/// from f32's denormals and overflow.
pub const MAX_ETA: f32 = 10.0;

/// Why a dielectric cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the index of refraction must be finite and within [{}, {MAX_ETA}], not {}",
    1.0 / MAX_ETA,
    number(*eta)
)]
pub struct IndexError {
    /// The index given.
    pub eta: f32,
}

/// A lossless dielectric of index of refraction `η` in vacuum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dielectric {
    eta: f32,
    fresnel: FresnelModel,
}

/// The two rays a dielectric splits a ray into, with the fraction of the light each carries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Split {
    /// The unit reflected direction.
    pub reflected: Vec3,
    /// The unit refracted direction, or `None` under total internal reflection.
    pub refracted: Option<Vec3>,
    /// The reflectance `R`: the fraction of the light that the reflected ray carries (1 under
    /// total internal reflection); the refracted one carries `1 − R`.
    pub reflectance: f32,
}

impl Dielectric {
    /// Glass of index `eta` whose reflectance follows `fresnel`.
    ///
    /// # Errors
    /// [`IndexError`] for an index outside `[1/MAX_ETA, MAX_ETA]` (NaN among them).
    pub fn new(eta: f32, fresnel: FresnelModel) -> Result<Self, IndexError> {
        if !(1.0 / MAX_ETA..=MAX_ETA).contains(&eta) {
            return Err(IndexError { eta });
        }
        Ok(Self { eta, fresnel })
    }

    /// The index of refraction.
    #[must_use]
    pub fn eta(&self) -> f32 {
        self.eta
    }

    /// The reflected and refracted rays of a ray arriving along the unit `direction` at `hit`.
    #[must_use]
    pub fn split(&self, hit: &Hit, direction: Vec3) -> Split {
        let interface = Interface::at(hit, direction, self.eta);
        let cos_i = interface.cos_incident(direction);
        let reflected = reflect(direction, interface.normal);
        let refracted = refract(direction, interface.normal, interface.eta_ratio());
        let reflectance = match (refracted, self.fresnel) {
            (None, _) => 1.0,
            (Some(_), FresnelModel::Exact) => {
                fresnel_exact(cos_i, interface.eta_i, interface.eta_t)
            }
            (Some(_), FresnelModel::Schlick) => {
                fresnel_schlick(cos_i, interface.eta_i, interface.eta_t)
            }
        };
        Split {
            reflected,
            refracted,
            reflectance,
        }
    }

    /// The one ray a path follows for the uniform `xi` under `choice`, with the weight of its
    /// radiance; `None` when the chosen branch carries nothing (the lecture's choice picking the
    /// refraction under total internal reflection).
    #[must_use]
    pub fn sample(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        xi: f32,
    ) -> Option<(Vec3, f32)> {
        let split = self.split(hit, direction);
        match choose(choice, split.reflectance, xi) {
            (_, 0.0) => None,
            (Branch::Reflect, weight) => Some((split.reflected, weight)),
            (Branch::Refract, weight) => split.refracted.map(|d| (d, weight)),
        }
    }
}
