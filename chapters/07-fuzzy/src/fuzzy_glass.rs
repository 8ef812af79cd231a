//! Frosted glass: chapter 06's dielectric whose reflected and refracted rays are perturbed within
//! the blur disc.

use ch06_refraction::choice::{Branch, RayChoice, choose};
use ch06_refraction::dielectric::Dielectric;
use ch06_refraction::interface::Interface;
use drt_common::geometry::Hit;
use drt_common::sampler::SampleStream;
use glam::Vec3;

use crate::fuzz::{Fuzz, WrongSide, perturb_on_side};

/// Glass whose two rays are blurred by a disc of radius `g`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FuzzyGlass {
    /// The smooth glass it blurs.
    pub glass: Dielectric,
    /// The blur disc.
    pub fuzz: Fuzz,
    /// What a perturbed ray on the wrong side does.
    pub wrong_side: WrongSide,
}

impl FuzzyGlass {
    /// The one ray a path follows for a ray arriving along the unit `direction` at `hit`: the
    /// branch chosen as chapter 06 chooses it (from the unperturbed Fresnel reflectance), then
    /// perturbed. A reflection must stay on the side the ray came from, a refraction must cross:
    /// a perturbed refraction never leaves on the reflection side.
    pub fn follow(
        &self,
        hit: &Hit,
        direction: Vec3,
        choice: RayChoice,
        samples: &mut SampleStream<'_>,
    ) -> Option<(Vec3, Vec3)> {
        let split = self.glass.split(hit, direction);
        let (branch, weight) = choose(choice, split.reflectance, samples.next_1d());
        if weight == 0.0 {
            return None;
        }
        let ideal = match branch {
            Branch::Reflect => split.reflected,
            Branch::Refract => split.refracted?,
        };
        self.perturbed(hit, direction, ideal, branch, samples)
            .map(|d| (d, Vec3::splat(weight)))
    }

    /// Both rays for the ray tree, each perturbed with its own disc sample and weighted by `R`
    /// and `1 − R`.
    pub fn branches(
        &self,
        hit: &Hit,
        direction: Vec3,
        samples: &mut SampleStream<'_>,
    ) -> [Option<(Vec3, Vec3)>; 2] {
        let split = self.glass.split(hit, direction);
        let reflected = self
            .perturbed(hit, direction, split.reflected, Branch::Reflect, samples)
            .map(|d| (d, Vec3::splat(split.reflectance)));
        let refracted = split.refracted.and_then(|ideal| {
            self.perturbed(hit, direction, ideal, Branch::Refract, samples)
                .map(|d| (d, Vec3::splat(1.0 - split.reflectance)))
        });
        [reflected, refracted]
    }

    /// `ideal`, the branch's direction, perturbed and kept on the branch's side.
    fn perturbed(
        &self,
        hit: &Hit,
        direction: Vec3,
        ideal: Vec3,
        branch: Branch,
        samples: &mut SampleStream<'_>,
    ) -> Option<Vec3> {
        let interface = Interface::at(hit, direction, self.glass.eta());
        let toward_normal = branch == Branch::Reflect;
        perturb_on_side(
            ideal,
            interface.normal,
            toward_normal,
            self.fuzz,
            self.wrong_side,
            samples,
        )
    }
}
