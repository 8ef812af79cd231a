//! Tests the instructor keeps: hand-outs leave this module out, and the grader runs it.

use ch01_random::evenness::{serial_pair_counts, uniform_bin};
use ch01_random::generators::{Generator, Lcg64, Minstd, SeedError};
use drt_common::rng::UnitInterval;

/// MINSTD's modulus, the Mersenne prime `2^31 − 1`.
const MODULUS: u64 = 0x7fff_ffff;

/// A constructor of MINSTD from a seed, `Minstd::new` or `Minstd::revised`.
type Build = fn(u64) -> Result<Minstd, SeedError>;

/// `base^exponent mod modulus` by repeated squaring.
fn pow_mod(base: u64, mut exponent: u64, modulus: u64) -> u64 {
    let (mut result, mut b) = (1, base % modulus);
    while exponent > 0 {
        if exponent & 1 == 1 {
            result = result * b % modulus;
        }
        b = b * b % modulus;
        exponent >>= 1;
    }
    result
}

/// `Minstd::next_raw`. The plausible mistake: the division-free fold `hi + lo` of
/// `a·x = hi·2^31 + lo` kept as the new state without the final "subtract the modulus once",
/// which leaves a state in `[2^31 − 1, 2^31 − 1 + a)`: congruent, so later states and the
/// check value x_10000 are unharmed, but the output leaves `1..2^31 − 1` a few times in a
/// million steps. From the seed `a⁻¹ mod m` the next state is exactly 1, while the fold gives
/// `m + 1 = 2^31`.
#[test]
fn minstd_reduces_the_fold_below_the_modulus() {
    let builds: [(&str, Build); 2] = [
        ("Park–Miller 1988", Minstd::new),
        ("the 1993 revision", Minstd::revised),
    ];
    for (name, build) in builds {
        let a = u64::from(build(1).expect("seed 1").multiplier());
        // Fermat: a^(m − 2) is the inverse of a modulo the prime m.
        let inverse = pow_mod(a, MODULUS - 2, MODULUS);
        assert_eq!(
            a * inverse % MODULUS,
            1,
            "{name}: a · a⁻¹ mod m for a = {a}, a⁻¹ = {inverse} (the test's own arithmetic)"
        );
        let mut g = build(inverse).expect("a⁻¹ is a valid seed");
        let x = g.next_raw();
        assert_eq!(
            x, 1,
            "{name}: the successor of the seed a⁻¹ = {inverse}: expected a · a⁻¹ mod (2^31 − 1) \
             = 1 (the unreduced fold hi + lo would be 2^31), got {x}"
        );
        let next = g.next_raw();
        assert_eq!(
            u64::from(next),
            a,
            "{name}: the state after 1: expected a = {a}, got {next}"
        );
    }
}

/// The bin of ξ among `k`, written out here so that the expected counts do not depend on the
/// chapter's `uniform_bin`.
fn bin(xi: f64, k: usize) -> usize {
    ((xi * k as f64) as usize).min(k - 1)
}

/// A generator that repeats a fixed list of 32-bit words.
struct Scripted {
    words: Vec<u32>,
    next: usize,
}

impl rand_core::TryRng for Scripted {
    type Error = core::convert::Infallible;

    fn try_next_u32(&mut self) -> Result<u32, Self::Error> {
        let w = self.words[self.next % self.words.len()];
        self.next += 1;
        Ok(w)
    }

    fn try_next_u64(&mut self) -> Result<u64, Self::Error> {
        rand_core::utils::next_u64_via_u32(self)
    }

    fn try_fill_bytes(&mut self, dst: &mut [u8]) -> Result<(), Self::Error> {
        rand_core::utils::fill_bytes_via_next_word(dst, || self.try_next_u32())
    }
}

/// `serial_pair_counts`. The plausible mistake: the grid transposed, the first number of a pair
/// choosing the row (`x_bin · k + y_bin`) instead of the column. Every visible check is blind to
/// it: the counts still sum to the pairs, the diagonal is its own transpose, and χ² does not
/// depend on the order of the cells. The documented layout is row by row, row = the second
/// number's bin: the pair (1/16, 3/4) in a 2 × 2 grid is cell 1·2 + 0 = 2.
#[test]
fn serial_pairs_are_counted_row_by_row_with_the_second_number_as_the_row() {
    // unit_f64 is next_u32 · 2^−32: the words 2^28 and 3·2^30 are ξ = 1/16 and ξ = 3/4.
    let mut scripted = Scripted {
        words: vec![1 << 28, 3 << 30],
        next: 0,
    };
    let counts = serial_pair_counts(&mut scripted, 5, 2);
    assert_eq!(
        counts,
        [0, 0, 5, 0],
        "counts of 5 pairs (1/16, 3/4) in a 2 × 2 grid, row-major with row = the second number's \
         bin"
    );
    assert_eq!(
        scripted.next, 10,
        "numbers drawn for 5 pairs: expected 2 per pair, got {} in all",
        scripted.next
    );

    // And on a real stream: the counts of a clone of the generator, binned here.
    let k = 5;
    let pairs = 2000;
    let mut rng = Lcg64::new(2024);
    let mut oracle = rng.clone();
    let counts = serial_pair_counts(&mut rng, pairs, k);
    let mut expected = vec![0u64; k * k];
    for _ in 0..pairs {
        let x = bin(oracle.unit_f64(), k);
        let y = bin(oracle.unit_f64(), k);
        expected[y * k + x] += 1;
    }
    assert_eq!(
        counts, expected,
        "counts of {pairs} Lcg64 pairs (seed 2024) in a {k} × {k} grid, cell y_bin · {k} + x_bin"
    );
}

/// `uniform_bin`. The plausible mistake: ξ narrowed to f32 before it is scaled,
/// `(ξ as f32 · N as f32) as usize`, the habit of the later chapters' f32 samplers. f32 keeps 24
/// bits, `unit_f64` gives ξ with 32, so a ξ just below a bin's edge rounds onto the edge and is
/// counted a bin too high; the visible bins and χ² statistics at 101 bins do not show it. Here,
/// at every edge `k/N` of a few bin counts, the largest 32-bit ξ below it must fall in bin
/// `k − 1` and the smallest at or above it in bin `k`: both are multiples of 2^−32, so `N·ξ` is
/// exact in f64.
#[test]
fn every_bin_edge_splits_the_32_bit_uniforms_exactly() {
    for bins in [2usize, 10, 1009] {
        let n = bins as u64;
        for k in 1..n {
            // The smallest 32-bit numerator c with c / 2^32 ≥ k/N, and the one before it.
            let c = (k << 32).div_ceil(n);
            let (below, at) = ((c - 1) as f64 / 2f64.powi(32), c as f64 / 2f64.powi(32));
            let (got_below, got_at) = (uniform_bin(below, bins), uniform_bin(at, bins));
            assert_eq!(
                got_below,
                k as usize - 1,
                "bin of ξ = {}/2^32 = {below:.12}, just below the edge {k}/{bins}, among {bins} \
                 bins",
                c - 1
            );
            assert_eq!(
                got_at, k as usize,
                "bin of ξ = {c}/2^32 = {at:.12}, at or just above the edge {k}/{bins}, among \
                 {bins} bins"
            );
        }
    }
}
