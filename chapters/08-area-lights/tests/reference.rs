//! The shipped reference of the Cornell box is the box the renderer renders today: fresh renders
//! agree with it in the mean over the image and block by block, at stated confidences. A change to the
//! renderer that moves the image's expectation (or a reference of another scene) fails here
//! until the reference is made again.

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::experiment::away_from_light;
use ch08_area_lights::reference::{self, HALF_SPP, SEEDS};
use drt_common::cli::Progress;
use drt_common::output::LinearImage;

/// The mean of each 16 × 16 block of pixels, all three channels together.
fn block_means(image: &LinearImage) -> Vec<f64> {
    let mut means = Vec::new();
    for by in (0..image.height()).step_by(16) {
        for bx in (0..image.width()).step_by(16) {
            let mut sum = 0.0;
            for y in by..by + 16 {
                for x in bx..bx + 16 {
                    sum += f64::from(image.get(x, y).element_sum());
                }
            }
            means.push(sum / (16.0 * 16.0 * 3.0));
        }
    }
    means
}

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
    let differences: Vec<f64> = block_means(&fresh)
        .iter()
        .zip(block_means(&shipped.image))
        .map(|(a, b)| a - b)
        .collect();
    let n = differences.len() as f64;
    let mean = differences.iter().sum::<f64>() / n;
    let variance = differences.iter().map(|d| (d - mean).powi(2)).sum::<f64>() / (n - 1.0);
    let t = mean / (variance / n).sqrt();
    assert!(
        t.abs() < 4.0,
        "a fresh render against the reference: expected |t| below 4, got t = {t:.2} (a mean \
         difference of {mean:.2e} per pixel)"
    );
}

/// Where two fresh renders `a` and `b` (independent seeds) disagree with `reference`, block by
/// block away from the light: the statistic and the bound it must stay under.
///
/// Per block, `D = (a + b)/2 − reference` and `N = (a − b)/2`. When the renderer renders the
/// reference's image, both are zero-mean with the same variance (the reference's own error is
/// neglected: it has a thousand times the samples of a 16-spp render) and independent,
/// so `S = ΣD² / ΣN²` is close to F-distributed with ν degrees of freedom each side, ν the
/// Satterthwaite count of the blocks' variances. A change of the image's expectation in some
/// blocks adds to ΣD² alone. The bound is F's upper quantile at 1e-4. The blocks that see the
/// light through the filter are left out: their noise would swamp every other block's.
fn local_disagreement(a: &LinearImage, b: &LinearImage, reference: &LinearImage) -> (f64, f64) {
    use statrs::distribution::{ContinuousCDF, FisherSnedecor};
    let away = away_from_light(reference);
    let width = reference.width() as usize;
    let block_away = |index: usize| {
        let blocks_per_row = width / 16;
        let (bx, by) = (index % blocks_per_row, index / blocks_per_row);
        (by * 16..by * 16 + 16).all(|y| (bx * 16..bx * 16 + 16).all(|x| away[y * width + x]))
    };
    let (ma, mb, mr) = (block_means(a), block_means(b), block_means(reference));
    let (mut signal, mut noise, mut variances) = (0.0, 0.0, Vec::new());
    for index in (0..mr.len()).filter(|&i| block_away(i)) {
        let d = (ma[index] + mb[index]) / 2.0 - mr[index];
        let n = (ma[index] - mb[index]) / 2.0;
        signal += d * d;
        noise += n * n;
        variances.push((d * d + n * n) / 2.0);
    }
    // Each block's variance estimate has 2 degrees of freedom: E[v²] = 2σ⁴.
    let total: f64 = variances.iter().sum();
    let squares: f64 = variances.iter().map(|v| v * v).sum();
    let nu = 2.0 * total * total / squares;
    let f = FisherSnedecor::new(nu, nu).expect("positive degrees of freedom");
    (signal / noise, f.inverse_cdf(1.0 - 1e-4))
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
