//! The first two dimensions of the Sobol′ sequence, Owen-scrambled, as one and two-dimensional
//! low-discrepancy samples.
//!
//! Sobol′, "On the distribution of points in a cube and the approximate evaluation of integrals"
//! (1967). Its first dimension is the van der Corput sequence (the bits of `i` reversed); its
//! second has the direction numbers of the polynomial `x + 1`, `v_k = v_{k−1} ⊕ (v_{k−1} >> 1)`.
//! Together they are a (0, 2)-sequence: every `2^m` consecutive points, aligned, put exactly one
//! point in each elementary interval of area `2^−m`. Owen scrambling (Owen 1995) keeps that
//! property and makes the points random, so estimates are unbiased and their error can be
//! measured; here in the hash-based form of Laine & Karras (2011) with the constants of Burley,
//! "Practical Hash-based Owen Scrambling", JCGT 9(4) (2020), as pbrt-v4's `FastOwenScrambler`.

/// Dimension 0 of the Sobol′ sequence as 32 bits: the van der Corput sequence.
#[must_use]
#[inline]
pub fn sobol_0(i: u32) -> u32 {
    i.reverse_bits()
}

/// The direction numbers of dimension 1, one per bit of the index: `v_0 = 2^31`,
/// `v_k = v_{k−1} ⊕ (v_{k−1} >> 1)`.
const DIRECTIONS_1: [u32; 32] = {
    let mut v = [0u32; 32];
    v[0] = 1 << 31;
    let mut k = 1;
    while k < 32 {
        v[k] = v[k - 1] ^ (v[k - 1] >> 1);
        k += 1;
    }
    v
};

/// Dimension 1 of the Sobol′ sequence as 32 bits: the XOR of the direction numbers of the set
/// bits of `i`, visited set bit by set bit (no branch on each bit of the index).
#[must_use]
#[inline]
pub fn sobol_1(i: u32) -> u32 {
    let (mut bits, mut result) = (i, 0);
    while bits != 0 {
        result ^= DIRECTIONS_1[bits.trailing_zeros() as usize];
        bits &= bits - 1;
    }
    result
}

/// `v` Owen-scrambled by `seed`: each bit flipped by a hash of the bits above it, so the points
/// keep their stratification in every elementary interval.
#[must_use]
#[inline]
pub fn owen_scramble(v: u32, seed: u32) -> u32 {
    let mut v = v.reverse_bits();
    v ^= v.wrapping_mul(0x3d20_adea);
    v = v.wrapping_add(seed);
    v = v.wrapping_mul((seed >> 16) | 1);
    v ^= v.wrapping_mul(0x0552_6c56);
    v ^= v.wrapping_mul(0x53a2_2864);
    v.reverse_bits()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether the first `2^m` points put exactly one in each elementary interval of area `2^−m`
    /// (every split of `m` bits into `a` bits of x and `m − a` of y).
    fn is_0_m_2_net(points: &[(u32, u32)], m: u32) -> bool {
        (0..=m).all(|a| {
            let mut seen = vec![false; 1 << m];
            points.iter().all(|&(x, y)| {
                let cell = ((x.checked_shr(32 - a).unwrap_or(0)) << (m - a))
                    | y.checked_shr(32 - (m - a)).unwrap_or(0);
                !std::mem::replace(&mut seen[cell as usize], true)
            })
        })
    }

    #[test]
    fn the_first_points_are_sobols() {
        let as_fraction = |v: u32| f64::from(v) / 2f64.powi(32);
        let x: Vec<f64> = (0..8).map(|i| as_fraction(sobol_0(i))).collect();
        let y: Vec<f64> = (0..8).map(|i| as_fraction(sobol_1(i))).collect();
        assert_eq!(x, [0.0, 0.5, 0.25, 0.75, 0.125, 0.625, 0.375, 0.875]);
        assert_eq!(y, [0.0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875]);
    }

    #[test]
    fn every_power_of_two_prefix_is_a_net_scrambled_or_not() {
        for m in 0..=10 {
            let n = 1u32 << m;
            let plain: Vec<_> = (0..n).map(|i| (sobol_0(i), sobol_1(i))).collect();
            assert!(is_0_m_2_net(&plain, m), "plain, 2^{m}");
            for seed in [1u32, 0x9e37_79b9, 0xdead_beef] {
                let scrambled: Vec<_> = (0..n)
                    .map(|i| {
                        let (x, y) = (sobol_0(i), sobol_1(i));
                        (owen_scramble(x, seed), owen_scramble(y, seed ^ 0x5555_5555))
                    })
                    .collect();
                assert!(is_0_m_2_net(&scrambled, m), "seed {seed:#x}, 2^{m}");
            }
        }
    }

    /// The table against the recurrence bit by bit, for indices with low, high and all bits set.
    #[test]
    fn the_direction_table_is_the_recurrence() {
        let by_recurrence = |i: u32| {
            let (mut bits, mut direction, mut result) = (i, 1u32 << 31, 0);
            while bits != 0 {
                if bits & 1 != 0 {
                    result ^= direction;
                }
                bits >>= 1;
                direction ^= direction >> 1;
            }
            result
        };
        for i in (0..4096).chain([1 << 31, u32::MAX, 0xdead_beef, 0x8000_0001]) {
            assert_eq!(sobol_1(i), by_recurrence(i), "index {i:#x}");
        }
    }

    #[test]
    fn scrambling_moves_the_points() {
        let moved = (1..64)
            .filter(|&i| owen_scramble(sobol_0(i), 7) != sobol_0(i))
            .count();
        assert!(moved > 48, "{moved} of 63 moved");
    }
}
