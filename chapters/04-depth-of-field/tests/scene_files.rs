//! Chapter 04's scene files: every shipped scene of chapter 03 loads unchanged and renders
//! bit-identically through this chapter's renderer; this chapter's scenes render to finite
//! pixels (negative ones are the Mitchell filter's lobes); a bad lens or sampler is refused at its line and column.

use ch04_depth_of_field::DepthOfField;
use ch04_depth_of_field::scene_file::{dimensions, lens};
use drt_common::scene::SceneFormat;
use std::path::{Path, PathBuf};

use ch03_antialiasing::scene_file::RenderOverrides;
use ch04_depth_of_field::lens::LensSampler;

use drt_common::cli::Progress;
use drt_common::output::LinearImage;
use drt_common::sampler::Dimensions;
use glam::UVec2;

/// The `.toml` files of chapter `folder`'s scenes, sorted.
fn scenes_of(folder: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(folder)
        .join("scenes");
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("a scenes folder")
        .map(|e| e.expect("an entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    scenes.sort();
    scenes
}

/// Where two images' pixels first differ bit for bit, for a failure message.
fn first_difference(expected: &[glam::Vec3], got: &[glam::Vec3], width: u32) -> String {
    let bits = |p: &glam::Vec3| p.to_array().map(f32::to_bits);
    let width = width as usize;
    match expected
        .iter()
        .zip(got)
        .position(|(a, b)| bits(a) != bits(b))
    {
        Some(i) => format!(
            "first at pixel ({}, {}): expected {}, got {}",
            i % width,
            i / width,
            expected[i],
            got[i]
        ),
        None => format!("{} pixels against {}", expected.len(), got.len()),
    }
}

/// The pixels of `image` that are not finite, for a failure message: how many, and the first.
fn non_finite(image: &LinearImage) -> String {
    let width = image.width() as usize;
    let bad: Vec<usize> = (0..image.pixels().len())
        .filter(|&i| !image.pixels()[i].is_finite())
        .collect();
    match bad.first() {
        Some(&i) => format!(
            "{} non-finite pixels, the first at ({}, {}): {}",
            bad.len(),
            i % width,
            i / width,
            image.pixels()[i]
        ),
        None => "no non-finite pixel".to_owned(),
    }
}

fn tiny() -> RenderOverrides {
    RenderOverrides {
        spp: Some(4),
        seed: Some(9),
        resolution: Some(UVec2::new(24, 16)),
        threads: Some(2),
    }
}

#[test]
fn every_chapter_03_scene_renders_bit_identically_through_chapter_04() {
    let scenes = scenes_of("03-antialiasing");
    assert_eq!(scenes.len(), 3, "chapter 03's scenes: {scenes:?}");
    for path in scenes {
        let old = ch03_antialiasing::AntiAliasing::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        let new = DepthOfField::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        assert_eq!(
            lens(&new.description.tables).0,
            0.0,
            "{}: no [lens], a closed lens",
            path.display()
        );
        let old = old.render(&tiny(), &Progress::hidden()).expect("renders");
        let new = new.render(&tiny(), &Progress::hidden()).expect("renders");
        let bits = |p: &[glam::Vec3]| {
            p.iter()
                .map(|v| v.to_array().map(f32::to_bits))
                .collect::<Vec<_>>()
        };
        assert_eq!(
            bits(old.pixels()),
            bits(new.pixels()),
            "{}: pixel bits through chapter 03 (left) and chapter 04 (right), {}",
            path.display(),
            first_difference(old.pixels(), new.pixels(), old.width())
        );
    }
}

#[test]
fn the_chapter_scenes_render_to_finite_pixels_with_an_open_lens() {
    let scenes = scenes_of("04-depth-of-field");
    assert!(!scenes.is_empty(), "expected chapter 04 scenes, found none");
    for path in scenes {
        let scene = DepthOfField::load(&path).unwrap_or_else(|e| panic!("{e:#}"));
        assert!(
            lens(&scene.description.tables).0 > 0.0,
            "{}: expected an open lens (an aperture above 0), got aperture {}",
            path.display(),
            lens(&scene.description.tables).0
        );
        let image = scene.render(&tiny(), &Progress::hidden()).expect("renders");
        assert!(
            image.pixels().iter().all(|p| p.is_finite()),
            "{}: expected finite pixels, got {}",
            path.display(),
            non_finite(&image)
        );
    }
}

/// A chapter 03 scene with `lens` and `sampler` tables spliced in before `[film]`.
fn with_tables(tables: &str) -> String {
    let base = "[camera]\norigin = [0.0, 0.0, 0.0]\nfocal = [0.0, 0.0, -1.0]\nup = [0.0, 1.0, 0.0]\n\
                fov = 40.0\n\n";
    let rest =
        "[film]\nwidth = 8\nheight = 6\nspp = 4\npattern = \"stratified\"\nfilter = \"box\"\n";
    format!("{base}{tables}{rest}")
}

#[test]
fn the_lens_and_sampler_tables_are_read_with_their_defaults() {
    let scene = DepthOfField::parse(
        Path::new("s.toml"),
        &with_tables("[lens]\naperture = 0.3\n\n"),
    )
    .expect("a valid scene");
    let tables = &scene.description.tables;
    assert_eq!(
        lens(tables),
        (0.3, LensSampler::Concentric),
        "(aperture, lens sampler) with the sampler left out"
    );
    assert_eq!(
        dimensions(tables),
        Dimensions::Stratified,
        "sampler dimensions left out: the stratified pattern's"
    );
    let text = with_tables(
        "[lens]\naperture = 0.3\nsampler = \"naive\"\n\n[sampler]\ndimensions = \"sobol\"\n\n",
    );
    let scene = DepthOfField::parse(Path::new("s.toml"), &text).expect("a valid scene");
    assert_eq!(
        (
            lens(&scene.description.tables).1,
            dimensions(&scene.description.tables)
        ),
        (LensSampler::Naive, Dimensions::Sobol),
        "(lens sampler, sampler dimensions) as the file names them"
    );
}

/// An open lens focuses at the focal length from the camera: far from the origin, a focal
/// length inside the ray offsets there is refused at `camera.focal`; a pinhole there may have it.
#[test]
fn an_open_lens_needs_a_focal_length_beyond_the_ray_offsets_where_it_stands() {
    let far = |lens: &str| {
        with_tables(lens).replacen("origin = [0.0, 0.0, 0.0]", "origin = [9e5, 0.0, 0.0]", 1)
    };
    let e = DepthOfField::parse(Path::new("s.toml"), &far("[lens]\naperture = 0.1\n\n"))
        .unwrap_err()
        .to_string();
    let expected = "s.toml:3:9: camera.focal: the focal length 1 is too small for where it lies, \
                    900000 from the origin";
    assert!(
        e.starts_with(expected),
        "expected an error starting with {expected:?}, got {e:?}"
    );
    assert!(
        e.contains("at least 90 ("),
        "expected the error to contain \"at least 90 (\", got {e:?}"
    );
    for pinhole in ["", "[lens]\naperture = 0.0\n\n"] {
        let scene = DepthOfField::parse(Path::new("s.toml"), &far(pinhole));
        assert!(
            scene.is_ok(),
            "{pinhole:?}: expected the scene to load, got {:?}",
            scene.err()
        );
    }
}

#[test]
fn a_bad_lens_or_sampler_is_refused_at_its_line() {
    let cases = [
        (
            "[lens]\naperture = -0.1\n\n",
            "s.toml:8:12: lens.aperture: the aperture radius must be finite and at least 0",
        ),
        (
            "[lens]\naperture = nan\n\n",
            "s.toml:8:12: lens.aperture: the aperture radius must be finite",
        ),
        (
            "[lens]\naperture = 2e6\n\n",
            "s.toml:8:12: lens.aperture: the aperture radius 2e6 lies outside",
        ),
        (
            "[lens]\naperture = 0.1\nsampler = \"square\"\n\n",
            "s.toml:9:11: lens.sampler: unknown name `square`",
        ),
        (
            "[lens]\naperture = 0.1\nradius = 2\n\n",
            "s.toml:9:1: lens: the table has no key `radius` (its keys: aperture, sampler)",
        ),
        (
            "[sampler]\ndimensions = \"random\"\n\n",
            "s.toml:8:14: sampler.dimensions: unknown name `random`",
        ),
    ];
    for (tables, expected) in cases {
        let e = DepthOfField::parse(Path::new("s.toml"), &with_tables(tables))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with(expected),
            "{tables:?}: expected an error starting with {expected:?}, got {e:?}"
        );
    }
    let halton = with_tables("[sampler]\ndimensions = \"stratified\"\n\n").replace(
        "spp = 4\npattern = \"stratified\"",
        "spp = 8\npattern = \"halton\"",
    );
    let e = DepthOfField::parse(Path::new("s.toml"), &halton)
        .unwrap_err()
        .to_string();
    assert!(
        e.starts_with("s.toml:8:14: sampler.dimensions: stratified samples need a square number"),
        "8 halton samples with stratified dimensions: expected the refusal at 8:14 that \
         stratified samples need a square number, got {e:?}"
    );
}
