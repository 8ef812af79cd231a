//! Why a seed was refused.

use std::fmt;

/// A seed outside the range a generator's definition allows.
///
/// MINSTD's state must be a non-zero residue modulo 2^31 − 1 (zero is a fixed point), RANDU's
/// must be odd and below 2^31 (an even seed loses its period and can fall to zero), and MT19937
/// takes a 32-bit seed. Refusing such seeds is better than a silent stuck-at-zero generator.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SeedError {
    /// The generator's command-line name.
    pub generator: &'static str,
    /// The refused seed.
    pub seed: u64,
    /// The rule the seed breaks, as a phrase ("an odd seed below 2^31").
    pub rule: &'static str,
}

impl fmt::Display for SeedError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} needs {}; got {}",
            self.generator, self.rule, self.seed
        )
    }
}

impl std::error::Error for SeedError {}
