//! Same algorithm, same seed, same numbers: the chapter's generators against the rand-family
//! crates that implement them.

use ch01_random::generators::{Generator, Mt19937, Pcg32, Xoshiro128PlusPlus};
use rand_core::{Rng, SeedableRng};

const COUNT: usize = 10_000;

fn agree(mut ours: impl Rng, mut theirs: impl Rng, what: &str) {
    for i in 0..COUNT {
        assert_eq!(ours.next_u32(), theirs.next_u32(), "{what}: output {i}");
    }
    let (mut a, mut b) = ([0u8; 13], [0u8; 13]);
    ours.fill_bytes(&mut a);
    theirs.fill_bytes(&mut b);
    assert_eq!(a, b, "{what}: fill_bytes");
}

#[test]
fn mt19937_matches_rand_mt() {
    for seed in [0, 1, Mt19937::DEFAULT_SEED, 0xdead_beef, u32::MAX] {
        agree(
            Mt19937::new(seed),
            rand_mt::Mt::new(seed),
            &format!("seed {seed}"),
        );
    }
}

#[test]
fn pcg32_matches_rand_pcg() {
    for (state, stream) in [
        (42, 54),
        (0, 0),
        (u64::MAX, u64::MAX),
        (0xcafe_f00d_d15e_a5e5, 7),
    ] {
        agree(
            Pcg32::new(state, stream),
            rand_pcg::Pcg32::new(state, stream),
            &format!("({state}, {stream})"),
        );
    }
}

#[test]
fn xoshiro128pp_matches_rand_xoshiro() {
    for seed in [0, 1, 12_345, u64::MAX] {
        agree(
            Xoshiro128PlusPlus::seed_from_u64(seed),
            rand_xoshiro::Xoshiro128PlusPlus::seed_from_u64(seed),
            &format!("seed {seed}"),
        );
    }
    let state = [1u32, 2, 3, 4];
    let bytes: Vec<u8> = state.iter().flat_map(|w| w.to_le_bytes()).collect();
    let theirs = rand_xoshiro::Xoshiro128PlusPlus::from_seed(bytes.try_into().unwrap());
    agree(
        Xoshiro128PlusPlus::from_state(state).unwrap(),
        theirs,
        "state [1, 2, 3, 4]",
    );
}

#[test]
fn mt19937_reference_values_for_seed_5489() {
    let mut mt = Mt19937::new(5489);
    assert_eq!(mt.next_raw(), 3_499_211_612, "first output");
    let tenth_thousand = (2..=10_000).map(|_| mt.next_raw()).last();
    assert_eq!(tenth_thousand, Some(4_123_659_995), "10000th output");
}
