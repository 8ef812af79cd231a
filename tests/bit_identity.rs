//! Every shipped scene renders bit for bit the same through its own chapter and through every
//! later one: the record of each image's hash, at a small size and sample count, that a change
//! to how chapters extend the scene format must keep.
//!
//! A hash here changes only when an image does. When one changes on purpose (a lecture method
//! corrected, say), the change is made in a commit of its own that says which images and why.

use std::path::{Path, PathBuf};

use drt_common::cli::Progress;
use drt_common::glam::UVec2;
use drt_common::output::LinearImage;
use drt_common::render::RenderOverrides;
use drt_common::scene::SceneFormat;

/// The size and samples per pixel of every render here: small, and a square (the stratified
/// pattern's need) that divides into the strobed variant's four images.
const SIZE: UVec2 = UVec2::new(24, 16);
const SPP: u32 = 4;

fn overrides() -> RenderOverrides {
    RenderOverrides {
        spp: Some(SPP),
        seed: None,
        resolution: Some(SIZE),
        threads: None,
    }
}

/// FNV-1a over the pixels' bit patterns, row by row.
fn hash(image: &LinearImage) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for pixel in image.bits() {
        for bits in pixel {
            for byte in bits.to_le_bytes() {
                h ^= u64::from(byte);
                h = h.wrapping_mul(0x0100_0000_01b3);
            }
        }
    }
    h
}

fn scene(chapter: &str, name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("chapters")
        .join(chapter)
        .join("scenes")
        .join(name)
}

/// The image of the scene file `path` rendered through chapter `chapter`'s format.
fn render_through(chapter: u32, path: &Path) -> LinearImage {
    fn with<F: SceneFormat>(path: &Path) -> LinearImage {
        let scene = F::load(path).unwrap_or_else(|e| panic!("{}: {e:#}", path.display()));
        scene
            .render(&overrides(), &Progress::hidden())
            .unwrap_or_else(|e| panic!("{}: {e:#}", path.display()))
    }
    match chapter {
        3 => with::<ch03_antialiasing::AntiAliasing>(path),
        4 => with::<ch04_depth_of_field::DepthOfField>(path),
        5 => with::<ch05_motion_blur::MotionBlur>(path),
        6 => with::<ch06_refraction::Refraction>(path),
        7 => with::<ch07_fuzzy::Fuzzy>(path),
        8 => with::<ch08_area_lights::AreaLights>(path),
        _ => unreachable!("no chapter {chapter} reads scene files"),
    }
}

/// Each shipped scene (chapter folder, file) and the hash of its image; the folder's number is
/// the first chapter that reads it.
const SHIPPED: [(&str, &str, u64); 11] = [
    ("03-antialiasing", "edge.toml", 0xece1_70b9_0796_3b92),
    ("03-antialiasing", "mesh.toml", 0xc06c_6c75_ea91_5c21),
    ("03-antialiasing", "spheres.toml", 0x6f79_581c_f0b1_feac),
    ("04-depth-of-field", "bokeh.toml", 0xb54e_c33c_111e_8b25),
    ("04-depth-of-field", "focus.toml", 0x0e9a_40a6_07f5_6f2f),
    (
        "05-motion-blur",
        "moving-spheres.toml",
        0xd274_20d6_0e56_3f86,
    ),
    ("06-refraction", "glass.toml", 0xb2f0_6444_61c7_0dde),
    ("07-fuzzy", "frosted.toml", 0x0dff_2fe8_8ef8_2045),
    ("07-fuzzy", "metals.toml", 0xedba_101e_c047_7148),
    ("08-area-lights", "capstone.toml", 0xf994_0d89_9d4d_b789),
    ("08-area-lights", "cornell-box.toml", 0xec7a_2e02_6930_2aeb),
];

/// The chapter number of a chapter folder's name (`05-motion-blur` is 5).
fn number(folder: &str) -> u32 {
    folder[..2].parse().expect("a numbered chapter folder")
}

#[test]
fn every_shipped_scene_renders_bit_for_bit_through_its_chapter_and_every_later_one() {
    let mut wrong = Vec::new();
    for (folder, name, expected) in SHIPPED {
        let path = scene(folder, name);
        for chapter in number(folder)..=8 {
            let got = hash(&render_through(chapter, &path));
            if got != expected {
                wrong.push(format!(
                    "{folder}/{name} through chapter {chapter:02}: {got:#018x}, expected {expected:#018x}"
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Chapter 05's moving spheres as four strobed images: `[shutter] images = 4`.
const STROBED: u64 = 0xe6ee_5616_447c_d858;

#[test]
fn the_strobed_moving_spheres_render_bit_for_bit_through_chapters_05_to_08() {
    let text = std::fs::read_to_string(scene("05-motion-blur", "moving-spheres.toml"))
        .expect("the shipped scene");
    let strobed = text.replacen("close = 1.0", "close = 1.0\nimages = 4", 1);
    assert_ne!(strobed, text, "the scene's shutter closes at 1.0");
    // The mesh named by its absolute path, so that the file can live elsewhere.
    let mesh = scene("05-motion-blur", "meshes/octahedron.obj");
    let strobed = strobed.replacen(
        "\"meshes/octahedron.obj\"",
        &format!("{:?}", mesh.display().to_string()),
        1,
    );
    let dir = tempfile::tempdir().expect("a temporary folder");
    let file = dir.path().join("strobed.toml");
    std::fs::write(&file, strobed).expect("the strobed scene is written");
    let wrong: Vec<String> = (5..=8)
        .map(|chapter| (chapter, hash(&render_through(chapter, &file))))
        .filter(|(_, got)| *got != STROBED)
        .map(|(chapter, got)| {
            format!("through chapter {chapter:02}: {got:#018x}, expected {STROBED:#018x}")
        })
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Chapter 03's two built-in pictures, the edge and the zone plate, as its `render` command makes
/// them by default (stratified samples, the box filter, seed 1).
const PICTURES: [u64; 2] = [0x2803_c26c_4f78_9598, 0xa579_2db8_025f_597a];

#[test]
fn chapter_03s_built_in_pictures_render_bit_for_bit() {
    use ch03_antialiasing::filter::FilterName;
    use ch03_antialiasing::pattern::PatternName;
    use ch03_antialiasing::scene::SceneName;
    let pattern = PatternName::Stratified
        .build(SPP, 1)
        .expect("a square count");
    let got = SceneName::ALL.map(|picture| {
        let image = picture.render(
            SIZE,
            &pattern,
            FilterName::Box.build(),
            1,
            &Progress::hidden(),
        );
        hash(&image.expect("a render"))
    });
    assert_eq!(got, PICTURES, "{got:#018x?}");
}
