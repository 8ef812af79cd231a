//! Nanoseconds per 32-bit number for every generator of the chapter and for the rand-family
//! crates that implement the same algorithms.

use std::hint::black_box;
use std::time::Duration;

use ch01_random::generators::{
    Generator, Lcg64, Minstd, Mt19937, Pcg32, Randu, RngName, Xoshiro128PlusPlus,
};
use criterion::{BenchmarkGroup, Criterion, Throughput, criterion_group, criterion_main};
use rand_core::Rng;

/// Numbers drawn per iteration: enough to hide the loop's overhead.
const BATCH: u64 = 1024;

fn bench_one<R: Rng>(
    group: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    mut rng: R,
) {
    group.bench_function(name, |b| {
        b.iter(|| {
            let mut acc = 0u32;
            for _ in 0..BATCH {
                acc ^= rng.next_u32();
            }
            black_box(acc)
        });
    });
}

fn generators(c: &mut Criterion) {
    let mut group = c.benchmark_group("next_u32");
    group
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_millis(1200))
        .throughput(Throughput::Elements(BATCH));
    bench_one(&mut group, "minstd", Minstd::new(1).expect("valid seed"));
    bench_one(
        &mut group,
        "minstd1993",
        Minstd::revised(1).expect("valid seed"),
    );
    bench_one(&mut group, "randu", Randu::new(1).expect("valid seed"));
    bench_one(&mut group, "lcg64", Lcg64::new(1));
    bench_one(&mut group, "mt19937", Mt19937::new(Mt19937::DEFAULT_SEED));
    bench_one(&mut group, "pcg32", Pcg32::with_default_stream(1));
    bench_one(
        &mut group,
        "xoshiro128pp",
        Xoshiro128PlusPlus::seed_from_u64(1),
    );
    bench_one(
        &mut group,
        "rand_mt::Mt",
        rand_mt::Mt::new(Mt19937::DEFAULT_SEED),
    );
    bench_one(
        &mut group,
        "rand_pcg::Pcg32",
        rand_pcg::Pcg32::new(1, 0x0a02_bdbf_7bb3_c0a7),
    );
    bench_one(
        &mut group,
        "rand_xoshiro::Xoshiro128PlusPlus",
        <rand_xoshiro::Xoshiro128PlusPlus as rand_core::SeedableRng>::seed_from_u64(1),
    );
    // The enum dispatch of the experiments, matched per number: what a careless loop pays.
    let mut any = RngName::Pcg32.build(1).expect("valid seed");
    group.bench_function("AnyRng(pcg32), per-number match", |b| {
        b.iter(|| {
            let mut acc = 0u32;
            for _ in 0..BATCH {
                acc ^= any.next_raw();
            }
            black_box(acc)
        });
    });
    group.finish();
}

criterion_group!(benches, generators);
criterion_main!(benches);
