//! The white furnace of a single fuzzy reflection: a surface of reflectance 1 under light of
//! radiance 1 from every direction reflects radiance 1 if it loses nothing. What the lecture's
//! rule loses, against the blur radius `g` and the angle of incidence, in closed form and as the
//! chapter's own materials measure it.
//!
//! The perturbed reflection `r + g·(ζ1·s + ζ2·t)` of a ray at incidence `θ` leaves the surface
//! when `cos θ + g·sin θ·ζ_u > 0`, `ζ_u` the disc point's coordinate along the plane of
//! incidence. `ζ_u` is the first coordinate of a uniform point of the unit disc, so the lost
//! fraction is the disc's segment beyond `d = cot θ / g`: `(acos d − d·√(1 − d²))/π` for `d < 1`,
//! nothing for `d ≥ 1`. Nothing is lost at normal incidence, or while `g < cot θ`; at grazing
//! incidence `d → 0` and half of the rays are lost.

use drt_common::geometry::Hit;
use drt_common::material::Mirror;
use drt_common::rng::stream_rng;
use drt_common::sampler::SampleStream;
use glam::{Vec2, Vec3};

use crate::fuzz::{Fuzz, WrongSide};
use crate::fuzzy_mirror::FuzzyMirror;
use crate::microfacet::Ggx;
use crate::rough_metal::RoughMetal;

// ANCHOR: kept
/// The fraction of the lecture's perturbed reflections kept at incidence `theta` (radians) with
/// blur radius `g`: one minus the disc's segment beyond `cot θ / g`.
#[must_use]
pub fn kept_by_ignoring(g: f64, theta: f64) -> f64 {
    if g == 0.0 {
        return 1.0;
    }
    let d = theta.cos() / (theta.sin() * g);
    if d >= 1.0 {
        return 1.0;
    }
    1.0 - (d.acos() - d * (1.0 - d * d).sqrt()) / std::f64::consts::PI
}
// ANCHOR_END: kept

/// A surface model whose furnace is measured.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// The lecture's disc, a ray on the wrong side ignored.
    Ignore,
    /// The lecture's disc, drawn again until the side is right.
    Resample,
    /// GGX of the roughness matched to the disc.
    Ggx,
}

impl Model {
    /// Every model, in the order the book lists them.
    pub const ALL: [Self; 3] = [Self::Ignore, Self::Resample, Self::Ggx];

    /// The name in tables and plots.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Ignore => "ignore",
            Self::Resample => "resample",
            Self::Ggx => "GGX",
        }
    }
}

/// A plane hit at the origin, normal `+z`.
fn plane_hit() -> Hit {
    Hit {
        t: 1.0,
        point: Vec3::ZERO,
        geometric_normal: Vec3::Z,
        shading_normal: Vec3::Z,
        uv: Vec2::ZERO,
        primitive: 0,
        material: 0,
    }
}

/// The mean energy that `model` with blur radius `g > 0` reflects at incidence `theta`
/// (radians) with reflectance 1, over `n` draws of the seed `seed`, and its standard error.
#[must_use]
pub fn measured_energy(model: Model, g: f32, theta: f32, n: u32, seed: u64) -> (f64, f64) {
    let mirror = Mirror::new(Vec3::ONE).expect("reflectance 1 is valid");
    let fuzz = Fuzz::new(g).expect("a finite, non-negative g");
    let hit = plane_hit();
    let direction = Vec3::new(theta.sin(), 0.0, -theta.cos());
    let mut rng = stream_rng(seed, &[u64::from(theta.to_bits()), u64::from(g.to_bits())]);
    let mut samples = SampleStream::independent(&mut rng);
    let follow = |samples: &mut SampleStream<'_>| match model {
        Model::Ignore | Model::Resample => {
            let wrong_side = if model == Model::Ignore {
                WrongSide::Ignore
            } else {
                WrongSide::Resample
            };
            let fuzzy = FuzzyMirror {
                mirror,
                fuzz,
                wrong_side,
            };
            fuzzy.follow(&hit, direction, samples)
        }
        Model::Ggx => {
            let ggx = Ggx::matched_to_disc(g).expect("g > 0 has a roughness");
            RoughMetal { mirror, ggx }.follow(&hit, direction, samples)
        }
    };
    let (mut sum, mut squares) = (0.0, 0.0);
    for _ in 0..n {
        let energy = follow(&mut samples).map_or(0.0, |(_, weight)| f64::from(weight.x));
        sum += energy;
        squares += energy * energy;
    }
    let mean = sum / f64::from(n);
    let variance = (squares / f64::from(n) - mean * mean).max(0.0);
    (mean, (variance / f64::from(n)).sqrt())
}
