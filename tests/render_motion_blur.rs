//! `drt render` on what chapter 05 adds to the scene format (`chapters/05-motion-blur`, which a
//! week's hand-out before it does not hold): bad shutters and moving shapes.

use super::render::{assert_refused, scene_with};

/// Each refused at its line with a non-zero exit, leaving no file.
#[test]
fn bad_shutters_and_moving_shapes_are_refused_by_drt_render() {
    let moving = "[[moving]]\ntranslate = [1.0, 0.0, 0.0]\n[moving.shape]\ntype = \"sphere\"\n\
                  centre = [0.0, 0.0, -3.0]\nradius = 0.5\nmaterial = \"white\"\n\n";
    let nan_velocity = format!("{}[[lights]]", moving.replace("[1.0,", "[nan,"));
    let plane = moving
        .replace(
            "type = \"sphere\"\ncentre",
            "type = \"plane\"\nnormal = [0.0, 1.0, 0.0]\npoint",
        )
        .replace("radius = 0.5\n", "");
    let moving_plane = format!("{plane}[[lights]]");
    let cases: [(&str, &str, &[&str]); 5] = [
        (
            "[film]",
            "[shutter]\nopen = 1.0\nclose = 0.5\n\n[film]",
            &["scene.toml:", "closes at 0.5 before it opens at 1"],
        ),
        (
            "[film]",
            "[shutter]\nopen = nan\nclose = 0.5\n\n[film]",
            &["scene.toml:", "opening time NaN"],
        ),
        (
            "[film]",
            "[shutter]\nopen = 0.0\nclose = 1.0\nimages = 3\n\n[film]",
            &["scene.toml:", "3 strobed images cannot share"],
        ),
        ("[[lights]]", &nan_velocity, &["scene.toml:", "finite"]),
        (
            "[[lights]]",
            &moving_plane,
            &["scene.toml:", "a plane is unbounded and cannot move"],
        ),
    ];
    for (from, to, expected) in cases {
        let dir = scene_with(from, to);
        assert_refused(dir.path(), &[], expected);
    }
}
