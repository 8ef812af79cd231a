//! The pinhole camera as the lecture defines it: the centre ray is f, the corner rays span the
//! field of view, `h = o + d` lies on the focal plane, and degenerate input is refused.

use ch03_antialiasing::pinhole::{CameraError, Pinhole};
use drt_common::camera::{Camera, CameraSample};
use glam::{UVec2, Vec2, Vec3};

fn camera(resolution: UVec2) -> Pinhole {
    Pinhole::new(
        Vec3::new(1.0, 2.0, 3.0),
        Vec3::new(0.0, 0.0, -2.0),
        Vec3::Y,
        60.0,
        resolution,
    )
    .unwrap()
}

fn angle(a: Vec3, b: Vec3) -> f32 {
    a.angle_between(b).to_degrees()
}

#[test]
fn the_centre_of_the_image_looks_along_f() {
    let c = camera(UVec2::new(64, 48));
    let ray = c.generate_ray(&CameraSample::at_film(Vec2::new(32.0, 24.0)));
    assert_eq!(
        ray.origin,
        Vec3::new(1.0, 2.0, 3.0),
        "ray origin: the camera's position"
    );
    assert!(
        (ray.direction - Vec3::new(0.0, 0.0, -2.0)).length() < 1e-6,
        "direction through the image centre: expected f = [0, 0, -2] ± 1e-6, got {}",
        ray.direction
    );
    // The lecture's pixel-centre formula: pixel (x, y) at x + 0.5, y + 0.5.
    let odd = camera(UVec2::new(3, 3));
    let d = odd.direction(Vec2::new(1.5, 1.5));
    assert!(
        (d - odd.focal()).length() < 1e-6,
        "direction through the centre of pixel (1, 1) of 3 × 3: expected f = {} ± 1e-6, got {d}",
        odd.focal()
    );
}

#[test]
fn the_edges_of_the_image_span_the_field_of_view() {
    let c = camera(UVec2::new(64, 32));
    let left = c.direction(Vec2::new(0.0, 16.0));
    let right = c.direction(Vec2::new(64.0, 16.0));
    assert!(
        (angle(left, right) - 60.0).abs() < 1e-3,
        "angle between the left and right edges: expected the field of view, 60° ± 1e-3, got {}°",
        angle(left, right)
    );
    // Square pixels: the vertical field of view is 2·atan(tan(30°)·32/64).
    let top = c.direction(Vec2::new(32.0, 0.0));
    let bottom = c.direction(Vec2::new(32.0, 32.0));
    let vertical = 2.0 * (30f32.to_radians().tan() / 2.0).atan().to_degrees();
    assert!(
        (angle(top, bottom) - vertical).abs() < 1e-3,
        "angle between the top and bottom edges: expected {vertical}° ± 1e-3, got {}°",
        angle(top, bottom)
    );
    // The film's y runs down: the top row looks up, the left column looks left (−x here).
    assert!(
        top.y > 0.0 && bottom.y < 0.0,
        "expected the top row to look up and the bottom row down, got top {top}, bottom {bottom}"
    );
    assert!(
        left.x < 0.0 && right.x > 0.0,
        "expected the left column to look towards −x and the right one towards +x, got left \
         {left}, right {right}"
    );
    // Corner to corner, the diagonal field of view.
    let corner = c.direction(Vec2::ZERO);
    let half_diagonal = (30f32.to_radians().tan() * (1.0f32 + 0.25).sqrt()).atan();
    assert!(
        (angle(corner, c.focal()) - half_diagonal.to_degrees()).abs() < 1e-3,
        "angle between the corner ray and f: expected half the diagonal field of view, {}° ± \
         1e-3, got {}°",
        half_diagonal.to_degrees(),
        angle(corner, c.focal())
    );
}

#[test]
fn h_lies_on_the_focal_plane() {
    let c = camera(UVec2::new(20, 10));
    let f = c.focal();
    for film in [Vec2::ZERO, Vec2::new(20.0, 10.0), Vec2::new(3.3, 7.1)] {
        let h = c.origin() + c.direction(film);
        let depth = (h - c.origin()).dot(f.normalize());
        assert!(
            (depth - f.length()).abs() < 1e-5,
            "h at film point {film}: expected the depth |f| = {} ± 1e-5 along f, got {depth}",
            f.length()
        );
    }
    assert!(
        c.s_x().dot(f).abs() < 1e-6 && c.s_y().dot(f).abs() < 1e-6,
        "expected s_x and s_y orthogonal to f (± 1e-6), got s_x · f = {}, s_y · f = {}",
        c.s_x().dot(f),
        c.s_y().dot(f)
    );
    assert!(
        c.s_x().dot(c.s_y()).abs() < 1e-6,
        "expected s_x orthogonal to s_y (± 1e-6), got s_x · s_y = {}",
        c.s_x().dot(c.s_y())
    );
}

#[test]
fn degenerate_cameras_are_refused_with_a_reason() {
    let size = UVec2::new(4, 4);
    let build = |focal: Vec3, up: Vec3, fov: f32, size: UVec2| {
        Pinhole::new(Vec3::ZERO, focal, up, fov, size).unwrap_err()
    };
    assert_eq!(
        build(Vec3::Z, Vec3::Z * 3.0, 45.0, size),
        CameraError::UpParallel,
        "up along the focal vector"
    );
    assert_eq!(
        build(Vec3::Z, -Vec3::Z, 45.0, size),
        CameraError::UpParallel,
        "up against the focal vector"
    );
    assert_eq!(
        build(Vec3::Z, Vec3::ZERO, 45.0, size),
        CameraError::UpParallel,
        "up of length 0"
    );
    assert_eq!(
        build(Vec3::ZERO, Vec3::Y, 45.0, size),
        CameraError::ZeroFocal,
        "focal vector of length 0"
    );
    for fov in [0.0, -10.0, 180.0, 200.0, f32::NAN] {
        let err = build(Vec3::Z, Vec3::Y, fov, size);
        assert!(
            matches!(err, CameraError::FieldOfView { .. }),
            "field of view {fov}: expected a field-of-view error, got \"{err}\""
        );
    }
    for size in [UVec2::new(0, 4), UVec2::new(4, 0)] {
        let err = build(Vec3::Z, Vec3::Y, 45.0, size);
        assert!(
            matches!(err, CameraError::EmptyImage { .. }),
            "image of {size}: expected an empty-image error, got \"{err}\""
        );
        assert!(
            err.to_string().contains("at least 1 × 1"),
            "image of {size}: expected the error to say \"at least 1 × 1\", got \"{err}\""
        );
    }
    let err = build(Vec3::new(f32::NAN, 0.0, 1.0), Vec3::Y, 45.0, size);
    assert!(
        matches!(err, CameraError::NotFinite { .. }),
        "NaN in the focal vector: expected a not-finite error, got \"{err}\""
    );
}
