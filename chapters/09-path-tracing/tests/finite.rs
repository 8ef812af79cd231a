//! No NaN or infinity reaches a pixel: every shipped scene of chapters 03–09 — glass, frosted
//! glass, fuzzy and mirror metals, moving shapes, a lens, point, area and sphere lights — path
//! traced by each estimator, eight bounces deep, gives finite pixels, and non-negative ones under
//! a filter without negative lobes (Mitchell's and Lanczos's have them: a pixel beside a bright
//! edge may be below 0 there).

use ch03_antialiasing::filter::FilterName;
use ch03_antialiasing::scene_file::{FilmDescription, IntegratorDescription};
use ch09_path_tracing::PathTracing;
use ch09_path_tracing::estimator::Estimator;
use ch09_path_tracing::scene_file::PathDescription;
use drt_common::scene::{Scene, SceneFormat};

use crate::scenes::{earlier_scenes, render, small};

#[test]
fn every_scene_path_traced_by_every_estimator_has_finite_pixels() {
    let own = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenes"))
        .expect("the chapter's scenes")
        .map(|entry| entry.expect("a folder entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "toml"));
    let mut wrong = Vec::new();
    for path in earlier_scenes().into_iter().chain(own) {
        for estimator in Estimator::ALL {
            let mut description = PathTracing::load(&path).expect("it loads").description;
            description
                .tables
                .set(IntegratorDescription { max_depth: 8 });
            description.tables.set(PathDescription {
                estimator,
                roulette_depth: 2,
            });
            let filter = description.required::<FilmDescription>().filter;
            let signed = matches!(filter, FilterName::Mitchell | FilterName::Lanczos);
            let scene = Scene::build(description, &path).expect("it builds");
            let image = render(&scene, &small());
            let bad = image
                .pixels()
                .iter()
                .filter(|p| !(p.is_finite() && (signed || p.min_element() >= 0.0)))
                .count();
            if bad > 0 {
                wrong.push(format!("{} by {estimator}: {bad} pixels", path.display()));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "pixels not finite, or negative: {wrong:#?}"
    );
}
