//! The corners of the supported range render right: scenes at the largest and smallest sizes and
//! the farthest positions that `drt_common::limits` allows give the images that geometry alone
//! predicts, and normals of any length give the image of the unit normal, bit for bit.

use ch03_antialiasing::AntiAliasing;
use drt_common::scene::SceneFormat;
use std::path::Path;

use ch03_antialiasing::scene_file::RenderOverrides;
use drt_common::cli::Progress;
use drt_common::limits::{MAX_COORDINATE, min_radius};
use drt_common::output::LinearImage;
use glam::Vec3;

/// The scene with the camera at `origin` looking down −z, `shapes` (TOML) and a lamp material.
fn scene_text(origin: Vec3, shapes: &str) -> String {
    format!(
        "[camera]\norigin = [{}, {}, {}]\nfocal = [0.0, 0.0, -1.0]\nup = [0.0, 1.0, 0.0]\n\
         fov = 60.0\n\n[film]\nwidth = 8\nheight = 6\nspp = 4\npattern = \"stratified\"\n\
         filter = \"box\"\n\n[materials.lamp]\ntype = \"emissive\"\nradiance = [2.0, 2.0, 2.0]\n\n\
         [materials.grey]\ntype = \"lambertian\"\nalbedo = [0.5, 0.5, 0.5]\n\n{shapes}",
        origin.x, origin.y, origin.z
    )
}

fn render(text: &str) -> LinearImage {
    let scene =
        AntiAliasing::parse(Path::new("range.toml"), text).unwrap_or_else(|e| panic!("{e}"));
    let overrides = RenderOverrides {
        threads: Some(1),
        ..RenderOverrides::default()
    };
    scene
        .render(&overrides, &Progress::hidden())
        .expect("the scene renders")
}

fn sphere(centre: Vec3, radius: f32, material: &str) -> String {
    format!(
        "[[shapes]]\ntype = \"sphere\"\ncentre = [{}, {}, {}]\nradius = {radius:e}\n\
         material = \"{material}\"\n",
        centre.x, centre.y, centre.z
    )
}

/// Every pixel of a camera inside an emissive sphere sees the sphere: exactly its radiance, for
/// the smallest sphere the range allows where the camera stands up to the largest the cube holds.
#[test]
fn a_camera_inside_an_emissive_sphere_sees_its_radiance_everywhere_at_every_scale() {
    let origins = [Vec3::ZERO, Vec3::new(9e5, -3e5, 5e5)];
    for origin in origins {
        let room = MAX_COORDINATE - origin.abs().max_element();
        let mut radius = 8.0 * min_radius(origin);
        while radius <= room {
            let image = render(&scene_text(origin, &sphere(origin, radius, "lamp")));
            for (i, p) in image.pixels().iter().enumerate() {
                assert_eq!(
                    *p,
                    Vec3::splat(2.0),
                    "pixel {i} seen from inside a lamp of radius {radius:e} about {origin}"
                );
            }
            radius *= 10.0;
        }
    }
}

/// The same scene scaled by `s` about the camera renders the same image: a sphere of radius 1 at
/// distance 4 against the background, from one hundredth of a unit to the cube's edge.
#[test]
fn a_scene_scaled_about_the_camera_renders_the_same_silhouette() {
    let at_scale = |s: f32| {
        let shape = sphere(Vec3::new(0.3, 0.1, -4.0) * s, s, "lamp");
        let image = render(&scene_text(Vec3::ZERO, &shape));
        image.pixels().iter().map(|p| p.x).collect::<Vec<f32>>()
    };
    let unit = at_scale(1.0);
    assert!(
        unit.contains(&2.0) && unit.contains(&0.0),
        "scale 1: expected both lamp (2) and background (0) pixels, got {unit:?}"
    );
    for s in [1e-2, 1e2, 1e4, 2e5] {
        assert_eq!(at_scale(s), unit, "image at scale {s:e} against scale 1");
    }
}

/// A plane written with a normal of length 1e20 or 1e-30, and a tilted disc likewise, are the
/// plane and disc of the unit normal: the same image, bit for bit.
#[test]
fn normals_of_any_length_render_as_the_unit_normal() {
    let floor = |k: &str| {
        format!(
            "[[shapes]]\ntype = \"plane\"\npoint = [0.0, -1.0, 0.0]\nnormal = [0.0, {k}, 0.0]\n\
             material = \"lamp\"\n\n[[shapes]]\ntype = \"disc\"\ncentre = [0.0, -0.5, -3.0]\n\
             normal = [0.0, {k}, {k}]\nradius = 0.8\nmaterial = \"grey\"\n"
        )
    };
    let unit = render(&scene_text(Vec3::ZERO, &floor("1.0")));
    let lit = unit
        .pixels()
        .iter()
        .filter(|p| **p == Vec3::splat(2.0))
        .count();
    let black = unit.pixels().iter().filter(|p| **p == Vec3::ZERO).count();
    assert!(
        lit > 0 && black > 0,
        "unit normals: expected lit pixels (the floor) and black ones, got {lit} lit and {black} \
         black"
    );
    for k in ["1e20", "1e-30", "3.4e38"] {
        let image = render(&scene_text(Vec3::ZERO, &floor(k)));
        assert_eq!(
            image.pixels(),
            unit.pixels(),
            "image with the normals scaled by {k} against the unit normals"
        );
    }
}
