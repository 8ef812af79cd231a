//! Which of chapter 02's disc samplers turns the lens sample `(ξ1, ξ2)` into the point `(ζ1, ζ2)`
//! of the unit disc: the concentric map by default, the polar `√ξ2` map, or the naive `ξ2` map
//! whose points cluster at the centre (its bokeh shows a bright core).

use ch02_sampling::shapes::{
    sample_disk_naive, sample_uniform_disk_concentric, sample_uniform_disk_polar,
};
use clap::ValueEnum;
use glam::Vec2;

/// A map from the unit square to the unit disc, by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, ValueEnum)]
pub enum LensSampler {
    /// Shirley & Chiu's concentric map: uniform in area, strata stay compact.
    #[default]
    Concentric,
    /// The radius `√ξ2`: uniform in area.
    Polar,
    /// The radius `ξ2`, as the lecture first writes it: not uniform, denser at the centre.
    Naive,
}

impl LensSampler {
    /// Every sampler, the default first.
    pub const ALL: [Self; 3] = [Self::Concentric, Self::Polar, Self::Naive];

    /// The name as the command line spells it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Concentric => "concentric",
            Self::Polar => "polar",
            Self::Naive => "naive",
        }
    }

    /// The point `(ζ1, ζ2)` of the unit disc for the lens sample `u ∈ [0, 1)²`.
    #[must_use]
    #[inline]
    pub fn sample(self, u: Vec2) -> Vec2 {
        match self {
            Self::Concentric => sample_uniform_disk_concentric(u),
            Self::Polar => sample_uniform_disk_polar(u),
            Self::Naive => sample_disk_naive(u),
        }
    }
}

impl std::fmt::Display for LensSampler {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
