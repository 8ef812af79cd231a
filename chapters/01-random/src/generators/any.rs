//! One type for every generator, so experiments and the command line can pick one by name.

use rand_core::{Rng, TryRng};

use super::{Generator, Lcg64, Minstd, Mt19937, Pcg32, Randu, Xoshiro128PlusPlus};

/// Any of the chapter's generators, dispatched by `match` (no allocation, no virtual call).
///
/// Hot loops should not match per number: [`dispatch!`](crate::generators::dispatch) matches
/// once and runs a generic body on the concrete generator.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AnyRng {
    /// MINSTD with either multiplier.
    Minstd(Minstd),
    /// RANDU.
    Randu(Randu),
    /// The 64-bit MMIX LCG.
    Lcg64(Lcg64),
    /// The Mersenne Twister.
    Mt19937(Box<Mt19937>),
    /// PCG32.
    Pcg32(Pcg32),
    /// xoshiro128++.
    Xoshiro128PlusPlus(Xoshiro128PlusPlus),
}

/// Runs `$body` with `$g` bound to the concrete generator inside an [`AnyRng`], so that generic
/// code is compiled once per generator instead of matching on every number.
macro_rules! dispatch {
    ($any:expr, $g:ident => $body:expr) => {
        match $any {
            $crate::generators::AnyRng::Minstd($g) => $body,
            $crate::generators::AnyRng::Randu($g) => $body,
            $crate::generators::AnyRng::Lcg64($g) => $body,
            $crate::generators::AnyRng::Mt19937($g) => {
                let $g = &mut **$g;
                $body
            }
            $crate::generators::AnyRng::Pcg32($g) => $body,
            $crate::generators::AnyRng::Xoshiro128PlusPlus($g) => $body,
        }
    };
}
pub(crate) use dispatch;

impl Generator for AnyRng {
    fn output_bits(&self) -> u32 {
        match self {
            Self::Minstd(g) => g.output_bits(),
            Self::Randu(g) => g.output_bits(),
            Self::Lcg64(g) => g.output_bits(),
            Self::Mt19937(g) => g.output_bits(),
            Self::Pcg32(g) => g.output_bits(),
            Self::Xoshiro128PlusPlus(g) => g.output_bits(),
        }
    }

    fn next_raw(&mut self) -> u32 {
        dispatch!(self, g => g.next_raw())
    }
}

impl TryRng for AnyRng {
    type Error = core::convert::Infallible;

    #[inline]
    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        Ok(dispatch!(self, g => g.next_u32()))
    }

    #[inline]
    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        Ok(dispatch!(self, g => g.next_u64()))
    }

    #[inline]
    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
        dispatch!(self, g => g.fill_bytes(dst));
        Ok(())
    }
}
