//! The shipped reference of the path-traced box is the box the renderer renders today: fresh
//! renders agree with it in the mean over the image (a t test) and block by block away from the
//! visible light (an F test, as chapter 08's), both at 10⁻⁴. A change that moves the image's expectation — a light counted twice, a bounce
//! lost, a roulette that biases — fails here until the reference is made again.

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::experiment::blocks_away_from_light;
use ch09_path_tracing::reference::{self, HALF_SPP, SEEDS};
use ch09_path_tracing::strategy::Strategy;
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::stats::{block_disagreement, block_means, mean_difference_t};

/// The box at 4 samples per pixel with `seed`, as the reference's strategy renders it.
fn fresh(seed: u64) -> LinearImage {
    let scene = Strategy::shipped().scene().expect("the box");
    let overrides = RenderOverrides {
        spp: Some(4),
        seed: Some(seed),
        resolution: None,
        threads: None,
    };
    scene
        .render(&overrides, &Progress::hidden())
        .expect("a render")
}

#[test]
fn the_shipped_reference_is_the_box_path_traced_today() {
    let shipped = reference::load().expect("the shipped reference");
    assert_eq!(
        (shipped.info.half_spp, shipped.info.seeds),
        (HALF_SPP, SEEDS),
        "the shipped reference's samples and seeds"
    );
    let (a, b) = (fresh(91), fresh(92));
    assert_eq!(
        (a.width(), a.height()),
        (shipped.image.width(), shipped.image.height()),
        "(width, height) of a fresh render (left) against the reference (right)"
    );
    let [a, b, reference] = [&a, &b, &shipped.image].map(|image| block_means(image, 16));
    // 256 blocks, nearly independent and normal: |t| exceeds 4 with probability about 1e-4.
    let t = mean_difference_t(&a, &reference);
    println!("a fresh render against the reference: t = {t:.2}");
    assert!(
        t.abs() < 4.0,
        "a fresh render against the reference: expected |t| below 4, got t = {t:.2}"
    );
    // The blocks that see the light through the filter are left out, as chapter 08 leaves them:
    // their noise would swamp every other block's.
    let away = blocks_away_from_light(&shipped.image, 16);
    let (statistic, bound) = block_disagreement(&a, &b, &reference, |i| away[i], 1e-4);
    println!("fresh renders against the reference: S = {statistic:.3}, bound {bound:.3}");
    assert!(
        statistic < bound,
        "the blocks against the reference: expected S below {bound:.3} (F's upper quantile at \
         1e-4), got S = {statistic:.3}"
    );
    // The same renders without the light that bounces more than once — the box at depth 1 —
    // must fail: the test can tell the paths it counts.
    let capped =
        ch09_path_tracing::gallery::capped_at(&Strategy::shipped().scene().expect("the box"), 1)
            .expect("the box capped");
    let overrides = |seed| RenderOverrides {
        spp: Some(4),
        seed: Some(seed),
        resolution: None,
        threads: None,
    };
    let [c, d] = [93, 94].map(|seed| {
        block_means(
            &capped
                .render(&overrides(seed), &Progress::hidden())
                .expect("a render"),
            16,
        )
    });
    let (statistic, bound) = block_disagreement(&c, &d, &reference, |i| away[i], 1e-4);
    println!("the box at depth 1: S = {statistic:.3}, bound {bound:.3}");
    assert!(
        statistic > bound,
        "the box at depth 1 against the reference: expected S above {bound:.3}, got \
         S = {statistic:.3}"
    );
}
