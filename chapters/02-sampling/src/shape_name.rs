//! The samplers as the command line, the figures and the experiment name them.

use clap::ValueEnum;

/// One sampler of the chapter, by its command-line name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum ShapeName {
    /// The parallelogram at `p(ξ1, ξ2)`.
    Parallelogram,
    /// The triangle, folded when `ξ1 + ξ2 > 1`.
    Triangle,
    /// The disc with radius `R·ξ2`: clustered at the centre.
    DiscNaive,
    /// The disc with radius `R·√ξ2`: uniform.
    DiscUniform,
    /// The disc by Shirley and Chiu's concentric map: uniform.
    DiscConcentric,
    /// Uniform directions on the unit sphere.
    Sphere,
    /// Uniform directions on the upper hemisphere.
    Hemisphere,
    /// Cosine-weighted directions on the upper hemisphere (Malley's method).
    HemisphereCosine,
}

impl ShapeName {
    /// Every sampler, in the order of the lecture.
    pub const ALL: [Self; 8] = [
        Self::Parallelogram,
        Self::Triangle,
        Self::DiscNaive,
        Self::DiscUniform,
        Self::DiscConcentric,
        Self::Sphere,
        Self::Hemisphere,
        Self::HemisphereCosine,
    ];

    /// The name as the command line spells it (`disc-naive`, …).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Parallelogram => "parallelogram",
            Self::Triangle => "triangle",
            Self::DiscNaive => "disc-naive",
            Self::DiscUniform => "disc-uniform",
            Self::DiscConcentric => "disc-concentric",
            Self::Sphere => "sphere",
            Self::Hemisphere => "hemisphere",
            Self::HemisphereCosine => "hemisphere-cosine",
        }
    }

    /// Whether the sampler gives points of the plane (`x,y`) rather than directions (`x,y,z`).
    #[must_use]
    pub fn is_planar(self) -> bool {
        !matches!(
            self,
            Self::Sphere | Self::Hemisphere | Self::HemisphereCosine
        )
    }
}

impl std::fmt::Display for ShapeName {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_command_line_names() {
        assert_eq!(
            ShapeName::value_variants(),
            &ShapeName::ALL,
            "clap's variants against ShapeName::ALL"
        );
        for shape in ShapeName::ALL {
            let value = shape.to_possible_value().expect("no variant is skipped");
            assert_eq!(
                value.get_name(),
                shape.name(),
                "command-line name of {shape:?}"
            );
            assert_eq!(
                ShapeName::from_str(shape.name(), false),
                Ok(shape),
                "parsing {:?}",
                shape.name()
            );
        }
    }
}
