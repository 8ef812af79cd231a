//! Chapter 09 adds, never breaks: every shipped scene of chapters 03–08 renders through it as
//! through chapter 08, bit for bit; and path traced with `max_depth = 0` by next-event estimation
//! or MIS — the light arriving straight from the lights, and nothing from beyond — it is chapter
//! 08's direct light, bit for bit, whatever the sampler's dimensions.

use ch03_antialiasing::scene_file::IntegratorDescription;
use ch08_area_lights::AreaLights;
use ch09_path_tracing::PathTracing;
use ch09_path_tracing::estimator::Estimator;
use ch09_path_tracing::scene_file::PathDescription;
use drt_common::scene::{Scene, SceneFormat};

use crate::scenes::{bits, earlier_scenes, render, small};

#[test]
fn every_earlier_scene_renders_through_chapter_09_as_through_chapter_08() {
    let mut wrong = Vec::new();
    for path in earlier_scenes() {
        let through_08 = render(
            &AreaLights::load(&path).expect("chapter 08 loads it"),
            &small(),
        );
        let through_09 = render(
            &PathTracing::load(&path).expect("chapter 09 loads it"),
            &small(),
        );
        if bits(&through_08) != bits(&through_09) {
            wrong.push(path.display().to_string());
        }
    }
    assert!(
        wrong.is_empty(),
        "rendered otherwise through chapter 09: {wrong:#?}"
    );
}

#[test]
fn path_tracing_at_depth_zero_is_chapter_08s_direct_light_bit_for_bit() {
    let mut wrong = Vec::new();
    for path in earlier_scenes() {
        let mut direct = AreaLights::load(&path)
            .expect("chapter 08 loads it")
            .description;
        direct.tables.set(IntegratorDescription { max_depth: 0 });
        let direct = render(&Scene::build(direct, &path).expect("it builds"), &small());
        for estimator in [Estimator::Nee, Estimator::Mis] {
            let mut traced = PathTracing::load(&path)
                .expect("chapter 09 loads it")
                .description;
            traced.tables.set(IntegratorDescription { max_depth: 0 });
            traced.tables.set(PathDescription {
                estimator,
                roulette_depth: 0,
            });
            let traced = render(&Scene::build(traced, &path).expect("it builds"), &small());
            if bits(&traced) != bits(&direct) {
                wrong.push(format!("{} by {estimator}", path.display()));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "path traced at depth 0 otherwise than chapter 08: {wrong:#?}"
    );
}
