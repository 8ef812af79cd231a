//! `[path]` read and checked as every table is: a wrong value at its key, line and column, and
//! the settings a path cannot follow refused with what to write instead.

use std::path::Path;

use ch09_path_tracing::PathTracing;
use ch09_path_tracing::scenes::{CORNELL_SCENE, CORNELL_SCENE_PATH};
use drt_common::scene::SceneFormat;

/// The path-traced box's text with `from` replaced by `to`, loaded; its error's message.
fn refusal(from: &str, to: &str) -> String {
    let text = CORNELL_SCENE.replacen(from, to, 1);
    assert_ne!(text, CORNELL_SCENE, "the box holds {from:?}");
    match PathTracing::parse(Path::new(CORNELL_SCENE_PATH), &text) {
        Ok(_) => panic!("{to:?} was accepted"),
        Err(e) => format!("{e:#}"),
    }
}

#[test]
fn an_unknown_estimator_is_refused_at_its_line_with_the_known_names() {
    let message = refusal("estimator = \"mis\"", "estimator = \"bdpt\"");
    assert!(
        message.contains("path.estimator")
            && message.contains(":30:13:")
            && message.contains("nee"),
        "expected the key path.estimator at line 30, column 13 and the known names, got: {message}"
    );
}

#[test]
fn a_path_cannot_follow_the_ray_tree_nor_split_rays() {
    for (table, message) in [
        ("[tracing]\nrays = \"both\"\n\n[path]", "tracing.rays"),
        (
            "[tracing]\nperturbations = 4\n\n[path]",
            "tracing.perturbations",
        ),
    ] {
        let got = refusal("[path]", table);
        assert!(got.contains(message), "expected {message}, got: {got}");
    }
}

#[test]
fn roulette_beyond_the_depth_cap_is_refused() {
    let got = refusal("roulette_depth = 4", "roulette_depth = 9");
    assert!(
        got.contains("path.roulette_depth") && got.contains("max_depth = 6"),
        "expected path.roulette_depth beyond max_depth = 6, got: {got}"
    );
    // With roulette off, no depth is beyond reach.
    let text = CORNELL_SCENE.replacen(
        "roulette_depth = 4",
        "roulette_depth = 9\n\n[tracing]\ntermination = \"depth\"",
        1,
    );
    PathTracing::parse(Path::new(CORNELL_SCENE_PATH), &text).expect("no roulette, no bound");
}
