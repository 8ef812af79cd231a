//! The pseudo-random generators of the lecture, one file each, all behind rand's traits.
//!
//! - [`Minstd`]: Park & Miller's "minimal standard" LCG (1988), and its 1993 multiplier.
//! - [`Randu`]: IBM's RANDU, the cautionary tale (Marsaglia 1968: its triples lie on planes).
//! - [`Lcg64`]: a full-period 64-bit LCG with Knuth's MMIX constants (TAOCP vol. 2).
//! - [`Mt19937`]: the Mersenne Twister (Matsumoto & Nishimura 1998).
//! - [`Pcg32`]: PCG XSH-RR 64/32 (O'Neill 2014).
//! - [`Xoshiro128PlusPlus`]: xoshiro128++ (Blackman & Vigna 2021).
//!
//! Each implements [`rand_core::TryRng`] with an infallible error, so [`rand_core::Rng`]'s
//! `next_u32` / `next_u64` / `fill_bytes` come by blanket impl, and [`Generator`], which adds the
//! output as the literature defines it. [`RngName`] names them on the command line and builds an
//! enum-dispatched [`AnyRng`] from a name and a seed.

mod any;
mod lcg64;
mod minstd;
mod mt19937;
mod name;
mod pcg32;
mod randu;
mod seed_error;
mod xoshiro128pp;

pub use any::AnyRng;
pub(crate) use any::dispatch;
pub use lcg64::Lcg64;
pub use minstd::Minstd;
pub use mt19937::{Mt19937, temper};
pub use name::RngName;
pub use pcg32::{Pcg32, xsh_rr};
pub use randu::Randu;
pub use seed_error::SeedError;
pub use xoshiro128pp::Xoshiro128PlusPlus;

/// A generator whose raw output, as its definition states it, may have fewer than 32 bits.
///
/// [`rand_core::Rng::next_u32`] always returns 32 bits that are meant to be uniform; for the
/// 31-bit generators (MINSTD, RANDU) it returns the raw value shifted left by one, so that the
/// usual bits-to-float conversion covers all of `[0, 1)`.
pub trait Generator: rand_core::Rng {
    /// How many low bits of [`Generator::next_raw`] carry the output: 32 unless the generator
    /// says otherwise (MINSTD and RANDU say 31).
    fn output_bits(&self) -> u32 {
        32
    }

    /// The next output exactly as the generator's definition states it: MINSTD's and RANDU's
    /// state `x_n` (31 bits), the 32-bit output word of the others.
    fn next_raw(&mut self) -> u32;
}

/// Implements rand's [`rand_core::TryRng`] (and so [`rand_core::Rng`]) for a [`Generator`]:
/// `next_u32` is the raw output scaled to 32 bits, `next_u64` two of them (first in the low half).
macro_rules! impl_try_rng {
    ($ty:ty) => {
        impl rand_core::TryRng for $ty {
            type Error = core::convert::Infallible;

            #[inline]
            fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
                let shift = 32 - self.output_bits();
                Ok(self.next_raw() << shift)
            }

            #[inline]
            fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
                rand_core::utils::next_u64_via_u32(self)
            }

            #[inline]
            fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
                rand_core::utils::fill_bytes_via_next_word(dst, || self.try_next_u32())
            }
        }
    };
}
pub(crate) use impl_try_rng;
