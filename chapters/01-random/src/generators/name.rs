//! The generators' names on the command line, and how to build one from a name and a seed.

use clap::ValueEnum;

use super::{AnyRng, Lcg64, Minstd, Mt19937, Pcg32, Randu, SeedError, Xoshiro128PlusPlus};

/// A generator of the chapter, as the command line names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, ValueEnum)]
pub enum RngName {
    /// MINSTD, Park & Miller 1988 (a = 16807); 31-bit output; seed in 1..2^31−1.
    #[value(name = "minstd")]
    Minstd,
    /// MINSTD, the 1993 revision (a = 48271); 31-bit output; seed in 1..2^31−1.
    #[value(name = "minstd1993")]
    Minstd1993,
    /// RANDU (a = 65539, m = 2^31), the cautionary tale; 31-bit output; odd seed below 2^31.
    #[value(name = "randu")]
    Randu,
    /// 64-bit LCG with Knuth's MMIX constants, high 32 bits; any 64-bit seed.
    #[value(name = "lcg64")]
    Lcg64,
    /// Mersenne Twister MT19937; 32-bit seed (the reference default is 5489).
    #[value(name = "mt19937")]
    Mt19937,
    /// PCG32 (XSH-RR 64/32) on the default stream; any 64-bit seed.
    #[value(name = "pcg32")]
    Pcg32,
    /// xoshiro128++, state from the seed by SplitMix64; any 64-bit seed.
    #[value(name = "xoshiro128pp")]
    Xoshiro128pp,
}

impl RngName {
    /// Every generator, in the order the chapter presents them.
    pub const ALL: [Self; 7] = [
        Self::Minstd,
        Self::Minstd1993,
        Self::Randu,
        Self::Lcg64,
        Self::Mt19937,
        Self::Pcg32,
        Self::Xoshiro128pp,
    ];

    /// The name as the command line spells it (`mt19937`, `xoshiro128pp`, …).
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Minstd => "minstd",
            Self::Minstd1993 => "minstd1993",
            Self::Randu => "randu",
            Self::Lcg64 => "lcg64",
            Self::Mt19937 => "mt19937",
            Self::Pcg32 => "pcg32",
            Self::Xoshiro128pp => "xoshiro128pp",
        }
    }

    /// The generator started from `seed`.
    ///
    /// # Errors
    /// When the seed breaks the generator's rule: MINSTD needs `1 ≤ seed < 2^31 − 1`, RANDU an
    /// odd seed below 2^31, MT19937 a seed that fits in 32 bits. The others take any seed.
    pub fn build(self, seed: u64) -> Result<AnyRng, SeedError> {
        Ok(match self {
            Self::Minstd => AnyRng::Minstd(Minstd::new(seed)?),
            Self::Minstd1993 => AnyRng::Minstd(Minstd::revised(seed)?),
            Self::Randu => AnyRng::Randu(Randu::new(seed)?),
            Self::Lcg64 => AnyRng::Lcg64(Lcg64::new(seed)),
            Self::Mt19937 => {
                let seed32 = u32::try_from(seed).map_err(|_| SeedError {
                    generator: "mt19937",
                    seed,
                    rule: "a seed that fits in 32 bits (0..=4294967295)",
                })?;
                AnyRng::Mt19937(Box::new(Mt19937::new(seed32)))
            }
            Self::Pcg32 => AnyRng::Pcg32(Pcg32::with_default_stream(seed)),
            Self::Xoshiro128pp => {
                AnyRng::Xoshiro128PlusPlus(Xoshiro128PlusPlus::seed_from_u64(seed))
            }
        })
    }

    /// A valid seed for this generator made from arbitrary `bits` (for example a stream's
    /// output), so that experiments can seed every generator from the same source.
    #[must_use]
    pub fn seed_from_bits(self, bits: u64) -> u64 {
        match self {
            Self::Minstd | Self::Minstd1993 => 1 + bits % (0x7fff_ffff - 1),
            Self::Randu => (bits & 0x7fff_ffff) | 1,
            Self::Mt19937 => bits & 0xffff_ffff,
            Self::Lcg64 | Self::Pcg32 | Self::Xoshiro128pp => bits,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_through_clap() {
        for name in RngName::ALL {
            assert_eq!(
                RngName::from_str(name.as_str(), false),
                Ok(name),
                "parsing {:?}",
                name.as_str()
            );
        }
    }

    #[test]
    fn seeds_from_any_bits_are_valid() {
        for name in RngName::ALL {
            for bits in [0, 1, 2, 0x7fff_fffe, 0x7fff_ffff, 1 << 31, u64::MAX] {
                let seed = name.seed_from_bits(bits);
                assert!(
                    name.build(seed).is_ok(),
                    "{} seed {seed} from bits {bits}: expected a generator, got {:?}",
                    name.as_str(),
                    name.build(seed).err()
                );
            }
        }
    }

    #[test]
    fn out_of_range_seeds_name_the_rule() {
        let err = RngName::Mt19937.build(1 << 32).unwrap_err();
        assert!(
            err.to_string()
                .starts_with("mt19937 needs a seed that fits in 32 bits"),
            "mt19937 seed 2^32: expected the error to start with \"mt19937 needs a seed that fits \
             in 32 bits\", got \"{err}\""
        );
        assert!(
            RngName::Randu.build(4).is_err(),
            "randu seed 4 (even): expected an error, got a generator"
        );
        assert!(
            RngName::Minstd1993.build(0).is_err(),
            "minstd1993 seed 0: expected an error, got a generator"
        );
    }
}
