//! The three estimators of the light a path carries: which strategies find the light that
//! arrives at a surface straight from a light source.

/// How a path finds the light arriving at a surface from the light sources.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, clap::ValueEnum)]
pub enum Estimator {
    /// The lobe's own directions alone: a light counts when a path's ray hits it. Point lights,
    /// which no ray can hit, are still sampled.
    Bsdf,
    /// Next-event estimation: chapter 08's light samples at every smooth surface, and a ray
    /// that hits a light after a smooth bounce counts nothing (the light sample counted it).
    Nee,
    /// Both, each sample weighed by the power heuristic.
    #[default]
    Mis,
}

impl Estimator {
    /// Every estimator, in the order the book and the report list them.
    pub const ALL: [Self; 3] = [Self::Bsdf, Self::Nee, Self::Mis];

    /// The name scene files and the command line give it.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Bsdf => "bsdf",
            Self::Nee => "nee",
            Self::Mis => "mis",
        }
    }
}

impl std::fmt::Display for Estimator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}
