//! The shipped reference of the Cornell box is the box the renderer renders today: fresh renders
//! agree with it in the mean over the image and block by block, at stated confidences. A change to the
//! renderer that moves the image's expectation (or a reference of another scene) fails here
//! until the reference is made again.

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::experiment::{away_from_light, blocks_away_from_light};
use ch08_area_lights::reference::{self, HALF_SPP, SEEDS};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::stats::{block_disagreement, block_means, mean_difference_t};

/// The box at 16 samples per pixel with `seed`, as the reference strategy renders it.
fn fresh(seed: u64) -> LinearImage {
    let scene = reference::strategy().scene().expect("the box");
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(seed),
        resolution: None,
        threads: None,
    };
    scene
        .render(&overrides, &Progress::hidden())
        .expect("a render")
}

#[test]
fn the_shipped_reference_is_the_box_rendered_today() {
    let shipped = reference::load().expect("the shipped reference");
    assert_eq!(
        shipped.info.half_spp, HALF_SPP,
        "the shipped reference's half_spp"
    );
    assert_eq!(shipped.info.seeds, SEEDS, "the shipped reference's seeds");
    assert!(
        shipped.info.own_rmse.is_finite() && shipped.info.own_rmse < 1e-3,
        "the shipped reference's own RMSE: expected finite and below 1e-3, got {}",
        shipped.info.own_rmse
    );
    let fresh = fresh(77);
    assert_eq!(
        (fresh.width(), fresh.height()),
        (shipped.image.width(), shipped.image.height()),
        "(width, height) of a fresh render (left) against the reference (right)"
    );
    // The blocks' differences are nearly independent (the filter couples only their rims) and,
    // 256 of them, nearly normal: their mean over its standard error is a t statistic, which
    // exceeds 4 by chance with probability about 1e-4.
    let (fresh, shipped) = (block_means(&fresh, 16), block_means(&shipped.image, 16));
    let t = mean_difference_t(&fresh, &shipped);
    let mean = fresh.iter().zip(&shipped).map(|(a, b)| a - b).sum::<f64>() / fresh.len() as f64;
    assert!(
        t.abs() < 4.0,
        "a fresh render against the reference: expected |t| below 4, got t = {t:.2} (a mean \
         difference of {mean:.2e} per pixel)"
    );
}

/// Where two fresh renders `a` and `b` (independent seeds) disagree with `reference`, block by
/// block away from the light (the blocks that see the light through the filter are left out:
/// their noise would swamp every other block's): the statistic and its bound at 1e-4.
fn local_disagreement(a: &LinearImage, b: &LinearImage, reference: &LinearImage) -> (f64, f64) {
    let away = blocks_away_from_light(reference, 16);
    let [a, b, reference] = [a, b, reference].map(|image| block_means(image, 16));
    block_disagreement(&a, &b, &reference, |i| away[i], 1e-4)
}

#[test]
fn no_block_away_from_the_light_moves_from_the_reference() {
    let shipped = reference::load().expect("the shipped reference").image;
    let (a, b) = (fresh(81), fresh(82));
    let (statistic, bound) = local_disagreement(&a, &b, &shipped);
    println!("fresh renders against the reference: S = {statistic:.3}, bound {bound:.3}");
    assert!(
        statistic < bound,
        "the blocks away from the light against the reference: expected S below {bound:.3} \
         (F's upper quantile at 1e-4), got S = {statistic:.3}"
    );
    // The same renders with a band of blocks (32 pixel columns, an eighth of the image) 2 %
    // darker: a change that moves the image's mean by about a quarter of a percent.
    let darken = |image: &LinearImage| {
        let mut changed = image.clone();
        for y in 0..image.height() {
            for x in 32..64 {
                changed.set(x, y, image.get(x, y) * 0.98);
            }
        }
        changed
    };
    let (statistic, bound) = local_disagreement(&darken(&a), &darken(&b), &shipped);
    println!("with a band 2 % darker: S = {statistic:.3}, bound {bound:.3}");
    assert!(
        statistic > bound,
        "a band 2 % darker: expected S above {bound:.3} (F's upper quantile at 1e-4), got \
         S = {statistic:.3}"
    );
}

#[test]
fn the_pixels_away_from_the_light_exclude_every_pixel_that_sees_it() {
    let shipped = reference::load().expect("the shipped reference");
    let away = away_from_light(&shipped.image);
    let bright = shipped
        .image
        .pixels()
        .iter()
        .filter(|p| p.max_element() > 2.0)
        .count();
    assert!(
        bright > 100,
        "pixels brighter than 2, the light's: expected more than 100, got {bright}"
    );
    for (pixel, away) in shipped.image.pixels().iter().zip(&away) {
        assert!(
            !(*away && pixel.max_element() > 2.0),
            "expected every pixel brighter than 2 left out, got {pixel} kept"
        );
    }
    // The light and a margin of the filter's radius around it: a small part of the image.
    let kept = away.iter().filter(|a| **a).count();
    assert!(
        kept > away.len() * 9 / 10,
        "pixels away from the light: expected more than {} of {}, got {kept}",
        away.len() * 9 / 10,
        away.len()
    );
}
