//! The blur disc's radius `g` of a fuzzy surface, and what is done with a perturbed ray that
//! leaves on the wrong side of it.

use drt_common::rng::UnitInterval;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::perturbation::{on_its_side, perturb};

/// The largest blur radius: its disc reaches 89.94° from the ideal direction, so a larger one
/// blurs no more, and `r + g·ζ` stays far from overflowing.
pub const MAX_FUZZ: f32 = 1000.0;

/// Why a fuzzy surface cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("the fuzz g must be finite, non-negative and at most {MAX_FUZZ}, not {g}")]
pub struct FuzzError {
    /// The radius given.
    pub g: f32,
}

/// The radius `g ≥ 0` of a surface's blur disc.
#[derive(Debug, Clone, Copy, PartialEq, PartialOrd)]
pub struct Fuzz(f32);

impl Fuzz {
    /// The blur disc of radius `g`.
    ///
    /// # Errors
    /// [`FuzzError`] for a radius that is negative, NaN or above [`MAX_FUZZ`].
    pub fn new(g: f32) -> Result<Self, FuzzError> {
        if (0.0..=MAX_FUZZ).contains(&g) {
            Ok(Self(g))
        } else {
            Err(FuzzError { g })
        }
    }

    /// The radius `g`.
    #[must_use]
    pub fn g(self) -> f32 {
        self.0
    }
}

/// What a fuzzy surface does with a perturbed ray on the wrong side of it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum WrongSide {
    /// The lecture's rule: the ray is ignored, and the path ends there with nothing.
    #[default]
    Ignore,
    /// Draw again until the side is right (at most [`RESAMPLE_ATTEMPTS`] draws).
    Resample,
}

/// How many perturbations [`WrongSide::Resample`] draws before it gives up. At least half of
/// the disc lies on the right side (its centre, the ideal direction, does), so all of them fail
/// with probability at most `2^-32`.
pub const RESAMPLE_ATTEMPTS: u32 = 32;

// ANCHOR: perturb_on_side
/// The unit `ideal` direction perturbed within `fuzz`'s disc, if it leaves on its side of the
/// surface of unit `normal` (toward the normal when `toward_normal`), handled as `wrong_side`
/// says when it does not.
///
/// The first disc sample is the sample's next dimension, so the sampler stratifies it; a
/// resampled one comes from the pixel's stream. With `g = 0` nothing is drawn and `ideal` is
/// returned as it is, unchecked, so a surface of no fuzz traces as chapter 06's smooth one, bit
/// for bit.
pub fn perturb_on_side(
    ideal: Vec3,
    normal: Vec3,
    toward_normal: bool,
    fuzz: Fuzz,
    wrong_side: WrongSide,
    samples: &mut SampleStream<'_>,
) -> Option<Vec3> {
    if fuzz.g() == 0.0 {
        return Some(ideal);
    }
    let first = perturb(ideal, fuzz.g(), samples.next_2d());
    if on_its_side(first, normal, toward_normal) {
        return Some(first);
    }
    if wrong_side == WrongSide::Ignore {
        return None;
    }
    (1..RESAMPLE_ATTEMPTS)
        .map(|_| {
            let xi = samples.rng().unit_pair();
            perturb(ideal, fuzz.g(), xi)
        })
        .find(|&d| on_its_side(d, normal, toward_normal))
}
// ANCHOR_END: perturb_on_side
