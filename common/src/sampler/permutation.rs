//! Random permutations of `0..n` computed one element at a time, without a table: the strata of
//! each dimension of each pixel are shuffled by their own permutation, and a table per pixel and
//! dimension would mean an allocation per pixel.
//!
//! Kensler, "Correlated Multi-Jittered Sampling", Pixar Technical Memo 13-01 (2013), as pbrt-v4's
//! `PermutationElement`: a keyed bijection on the next power of two, walked until it lands below
//! `n` (cycle-walking), which on average takes fewer than two rounds. The final rotation by the
//! key is taken in 64 bits: the 32-bit sum of the original wraps for large keys and then maps two
//! elements to one.

/// Element `i` of the permutation of `0..n` keyed by `key`. For a fixed `key` and `n > 0`, the
/// map `i ↦ permutation_element(i, n, key)` is a bijection of `0..n`.
#[must_use]
#[inline]
pub fn permutation_element(i: u32, n: u32, key: u32) -> u32 {
    debug_assert!(i < n, "element {i} of a permutation of {n}");
    let mut w = n.wrapping_sub(1);
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    let p = key;
    let mut i = i;
    loop {
        i ^= p;
        i = i.wrapping_mul(0xe170_893d);
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i = i.wrapping_mul(0x0929_eb3f);
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i = i.wrapping_mul(1 | (p >> 27));
        i = i.wrapping_mul(0x6935_fa69);
        i ^= (i & w) >> 11;
        i = i.wrapping_mul(0x74dc_b303);
        i ^= (i & w) >> 2;
        i = i.wrapping_mul(0x9e50_1cc3);
        i ^= (i & w) >> 2;
        i = i.wrapping_mul(0xc860_a3df);
        i &= w;
        i ^= i >> 5;
        if i < n {
            break;
        }
    }
    // (i + p) mod n in 64 bits, as a sum that wrapped at 2^32 would break the bijection (2^32 is
    // no multiple of n); p is reduced first, in a 32-bit division, so that both terms are below n
    // and one subtraction reduces their sum.
    let sum = u64::from(i) + u64::from(p % n);
    (if sum >= u64::from(n) {
        sum - u64::from(n)
    } else {
        sum
    }) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_key_gives_a_bijection_of_every_size() {
        for n in [1, 2, 3, 7, 16, 17, 100, 256, 1000, 4096] {
            for key in [0, 1, 0xdead_beef, u32::MAX] {
                let mut seen = vec![false; n as usize];
                for i in 0..n {
                    let j = permutation_element(i, n, key);
                    assert!(j < n && !seen[j as usize], "n {n}, key {key:#x}: {i} → {j}");
                    seen[j as usize] = true;
                }
            }
        }
        // Past 2^31 the reduced sum exceeds 32 bits: it must still land below n.
        for n in [(1u32 << 31) + 3, u32::MAX] {
            for key in [0, 0xdead_beef, u32::MAX] {
                for i in [0, 1, n / 2, n - 1] {
                    assert!(
                        permutation_element(i, n, key) < n,
                        "n {n}, key {key:#x}, {i}"
                    );
                }
            }
        }
    }

    #[test]
    fn different_keys_give_different_permutations() {
        let order = |key| {
            (0..64)
                .map(|i| permutation_element(i, 64, key))
                .collect::<Vec<_>>()
        };
        let orders: Vec<_> = (0..8).map(order).collect();
        for a in 0..orders.len() {
            for b in a + 1..orders.len() {
                assert_ne!(orders[a], orders[b], "keys {a} and {b}");
            }
        }
        assert_ne!(order(0), (0..64).collect::<Vec<_>>(), "not the identity");
    }
}
