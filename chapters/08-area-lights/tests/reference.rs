//! The shipped reference of the Cornell box is the box the renderer renders today: a fresh
//! render agrees with it in the mean, block by block, at a stated confidence. A change to the
//! renderer that moves the image's expectation (or a reference of another scene) fails here
//! until the reference is made again.

use ch03_antialiasing::scene_file::RenderOverrides;
use ch08_area_lights::experiment::away_from_light;
use ch08_area_lights::reference::{self, HALF_SPP, SEEDS};
use ch08_area_lights::scene_file::render_scene;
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

#[test]
fn the_shipped_reference_is_the_box_rendered_today() {
    let shipped = reference::load().expect("the shipped reference");
    assert_eq!(shipped.info.half_spp, HALF_SPP);
    assert_eq!(shipped.info.seeds, SEEDS);
    assert!(shipped.info.own_rmse.is_finite() && shipped.info.own_rmse < 1e-3);
    let scene = reference::strategy().scene().expect("the box");
    let overrides = RenderOverrides {
        spp: Some(16),
        seed: Some(77),
        resolution: None,
        threads: None,
    };
    let fresh = render_scene(&scene, &overrides, &Progress::hidden()).expect("a render");
    assert_eq!(
        (fresh.width(), fresh.height()),
        (shipped.image.width(), shipped.image.height())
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
        "a fresh render differs from the reference by {mean:.2e} per pixel (t = {t:.2})"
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
    assert!(bright > 100, "the light is seen by {bright} pixels");
    for (pixel, away) in shipped.image.pixels().iter().zip(&away) {
        assert!(!(*away && pixel.max_element() > 2.0));
    }
    // The light and a margin of the filter's radius around it: a small part of the image.
    let kept = away.iter().filter(|a| **a).count();
    assert!(
        kept > away.len() * 9 / 10,
        "{kept} of {} pixels kept",
        away.len()
    );
}
