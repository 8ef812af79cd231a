//! Chapter 07's scene files: the chapter's two scenes load and render finite pixels whatever the
//! thread count; every shipped scene of chapters 03 to 06 loads unchanged and renders
//! bit-identically through this chapter's renderer; `fuzz = 0` is the same as no `fuzz`; and bad
//! fuzz, microfacet metals and tracing are refused at their line and column, by the library and
//! by the program, which then writes nothing.

use ch06_refraction::scene_file::{glass_tracer, needs_paths};
use ch07_fuzzy::Fuzzy;
use ch07_fuzzy::scene_file::build_tracer;
use drt_common::scene::{Scene, SceneFormat};
use std::path::{Path, PathBuf};
use std::process::Command;

use ch03_antialiasing::scene_file::RenderOverrides;
use ch06_refraction::choice::RayChoice;
use ch06_refraction::dielectric::Dielectric;
use ch06_refraction::integrator::{Termination, Tracing};
use ch06_refraction::material::GlassMaterial;
use ch07_fuzzy::fuzz::WrongSide;
use ch07_fuzzy::material::FuzzyMaterial;

use drt_common::cli::Progress;
use drt_common::material::WhittedMaterial;
use drt_common::output::LinearImage;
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

fn shipped_path(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
}

fn shipped(name: &str) -> String {
    std::fs::read_to_string(shipped_path(name)).expect("the shipped scene")
}

fn earlier(folder: &str, name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(folder)
        .join("scenes")
        .join(name)
}

fn tiny(threads: Option<usize>) -> RenderOverrides {
    RenderOverrides {
        spp: Some(4),
        seed: None,
        resolution: Some(UVec2::new(24, 12)),
        threads,
    }
}

fn render(scene: &Scene<Fuzzy>) -> LinearImage {
    scene
        .render(&tiny(Some(2)), &Progress::hidden())
        .expect("renders")
}

fn materials(scene: &Scene<Fuzzy>) -> &[FuzzyMaterial] {
    scene.world.materials()
}

// ---------------------------------------------------------------------------------------------
// The chapter's scenes.

#[test]
fn the_chapters_scenes_render_finite_pixels_alike_on_one_thread_and_two() {
    for name in ["metals.toml", "frosted.toml"] {
        let scene = Fuzzy::load(&shipped_path(name)).unwrap_or_else(|e| panic!("{name}: {e:#}"));
        assert!(
            needs_paths(scene.world.materials()),
            "{name}: expected materials that need the path tracer, got none"
        );
        assert_eq!(
            build_tracer(&scene.description.tables)
                .expect("a tracer")
                .perturbations,
            1,
            "{name}: perturbations"
        );
        assert_eq!(
            build_tracer(&scene.description.tables)
                .expect("a tracer")
                .glass
                .tracing,
            Tracing::Choose(RayChoice::Fresnel),
            "{name}: the tracing"
        );
        assert_eq!(
            build_tracer(&scene.description.tables)
                .expect("a tracer")
                .glass
                .termination,
            Termination::Roulette,
            "{name}: the termination"
        );
        let fuzzy = materials(&scene).iter().filter(|m| m.is_fuzzy()).count();
        assert_eq!(fuzzy, 3, "{name}: three of the four balls blur");
        for material in materials(&scene) {
            match material {
                FuzzyMaterial::FuzzyMirror(m) => assert_eq!(
                    m.wrong_side,
                    WrongSide::Ignore,
                    "{name}: a fuzzy mirror's wrong-side rule"
                ),
                FuzzyMaterial::FuzzyGlass(m) => assert_eq!(
                    m.wrong_side,
                    WrongSide::Ignore,
                    "{name}: a frosted glass's wrong-side rule"
                ),
                _ => {}
            }
        }
        let hidden = Progress::hidden();
        let one = scene.render(&tiny(Some(1)), &hidden).expect("renders");
        let two = scene.render(&tiny(Some(2)), &hidden).expect("renders");
        assert_eq!(
            (one.width(), one.pixels().len()),
            (24, 24 * 12),
            "{name}: (width, pixel count)"
        );
        assert!(
            one.pixels().iter().all(|p| p.is_finite()),
            "{name}: expected finite pixels, got {} that are not",
            one.pixels().iter().filter(|p| !p.is_finite()).count()
        );
        assert!(
            one.pixels().iter().any(|p| p.max_element() > 0.0),
            "{name}: expected some light, got a black image"
        );
        assert_eq!(
            one.bits(),
            two.bits(),
            "{name}: one thread (left) against two (right)"
        );
    }
}

#[test]
fn the_chapters_scenes_render_finite_pixels_with_every_way_of_tracing_them() {
    // The keys of [tracing] the shipped scenes leave at their defaults.
    let frosted = shipped("frosted.toml");
    let variants = [
        ("wrong_side = \"ignore\"", "wrong_side = \"resample\""),
        ("perturbations = 1 ", "perturbations = 4 "),
        ("rays = \"fresnel\"", "rays = \"half\""),
        ("rays = \"fresnel\"", "rays = \"both\""),
        ("rays = \"fresnel\"", "termination = \"depth\""),
    ];
    for (from, to) in variants {
        assert!(
            frosted.contains(from),
            "frosted.toml: expected the text {from:?}, not found"
        );
        let text = frosted.replacen(from, to, 1);
        let scene = Fuzzy::parse(&shipped_path("frosted.toml"), &text).expect("a scene");
        let image = render(&scene);
        assert!(
            image.pixels().iter().all(|p| p.is_finite()),
            "{to}: expected finite pixels, got {} that are not",
            image.pixels().iter().filter(|p| !p.is_finite()).count()
        );
    }
    let resample = frosted.replacen("wrong_side = \"ignore\"", "wrong_side = \"resample\"", 1);
    let scene = Fuzzy::parse(&shipped_path("frosted.toml"), &resample).expect("a scene");
    for material in materials(&scene) {
        if let FuzzyMaterial::FuzzyGlass(m) = material {
            assert_eq!(
                m.wrong_side,
                WrongSide::Resample,
                "a frosted glass's wrong-side rule after the edit"
            );
        }
    }
    let split = frosted.replacen("perturbations = 1 ", "perturbations = 4 ", 1);
    let scene = Fuzzy::parse(&shipped_path("frosted.toml"), &split).expect("a scene");
    assert_eq!(
        build_tracer(&scene.description.tables)
            .expect("a tracer")
            .perturbations,
        4,
        "perturbations after the edit"
    );
    // Without [tracing] at all: the Fresnel choice, roulette, the lecture's rule, no splitting.
    let metals = shipped("metals.toml");
    let start = metals.find("[tracing]").expect("a tracing table");
    let end = start + metals[start..].find("\n\n").expect("its end");
    let text = format!("{}{}", &metals[..start], &metals[end + 2..]);
    let without = Fuzzy::parse(&shipped_path("metals.toml"), &text).expect("a scene");
    let with = Fuzzy::load(&shipped_path("metals.toml")).expect("a scene");
    assert_eq!(
        build_tracer(&without.description.tables).expect("a tracer"),
        build_tracer(&with.description.tables).expect("a tracer"),
        "the tracer without [tracing] (left) against metals.toml's (right)"
    );
    assert_eq!(
        render(&without).bits(),
        render(&with).bits(),
        "the image without [tracing] (left) against metals.toml's (right)"
    );
}

// ---------------------------------------------------------------------------------------------
// Earlier chapters.

#[test]
fn every_earlier_scene_renders_bit_identically_through_chapter_07() {
    let hidden = Progress::hidden();
    let overrides = tiny(Some(2));
    let ours = |path: &Path| {
        let scene = Fuzzy::load(path).unwrap_or_else(|e| panic!("{}: {e:#}", path.display()));
        assert!(
            !materials(&scene).iter().any(FuzzyMaterial::is_fuzzy),
            "{}: expected no fuzzy material, got {}",
            path.display(),
            materials(&scene)
                .iter()
                .filter(|m| FuzzyMaterial::is_fuzzy(m))
                .count()
        );
        let image = scene.render(&overrides, &hidden).expect("renders");
        (scene, image)
    };
    let mut walked = 0;
    for path in scenes_of("03-antialiasing") {
        let old = ch03_antialiasing::AntiAliasing::load(&path).expect("a chapter 03 scene");
        let old = old.render(&overrides, &hidden).expect("renders");
        let (scene, new) = ours(&path);
        assert!(
            !needs_paths(scene.world.materials()),
            "{}: expected no material that needs the path tracer, got one",
            path.display()
        );
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: chapter 03's image (left) against chapter 07's (right)",
            path.display()
        );
        walked += 1;
    }
    for path in scenes_of("04-depth-of-field") {
        let old = ch04_depth_of_field::DepthOfField::load(&path).expect("a chapter 04 scene");
        let old = old.render(&overrides, &hidden).expect("renders");
        let (_, new) = ours(&path);
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: chapter 04's image (left) against chapter 07's (right)",
            path.display()
        );
        walked += 1;
    }
    for path in scenes_of("05-motion-blur") {
        let old = ch05_motion_blur::MotionBlur::load(&path).expect("a chapter 05 scene");
        let old = old.render(&overrides, &hidden).expect("renders");
        let (_, new) = ours(&path);
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: chapter 05's image (left) against chapter 07's (right)",
            path.display()
        );
        walked += 1;
    }
    for path in scenes_of("06-refraction") {
        let old = ch06_refraction::Refraction::load(&path).expect("a chapter 06 scene");
        let (scene, new) = ours(&path);
        assert_eq!(
            needs_paths(scene.world.materials()),
            needs_paths(old.world.materials()),
            "{}: needs the path tracer, chapter 07 (left) against chapter 06 (right)",
            path.display()
        );
        assert_eq!(
            build_tracer(&scene.description.tables)
                .expect("a tracer")
                .glass,
            glass_tracer(&old.description.tables),
            "{}: the glass tracer, chapter 07 (left) against chapter 06 (right)",
            path.display()
        );
        let old = old.render(&overrides, &hidden).expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{}: chapter 06's image (left) against chapter 07's (right)",
            path.display()
        );
        walked += 1;
    }
    assert_eq!(
        walked, 7,
        "scenes walked: three of chapter 03, two of 04, one each of 05 and 06"
    );
}

// ---------------------------------------------------------------------------------------------
// No fuzz.

#[test]
fn a_fuzz_of_zero_renders_bit_identically_to_no_fuzz() {
    let hidden = Progress::hidden();
    let overrides = tiny(Some(2));
    // Chapter 03's mirror sphere: still a scene of chapter 05's integrator, the same image.
    let spheres = earlier("03-antialiasing", "spheres.toml");
    let text = std::fs::read_to_string(&spheres).expect("the scene");
    let chrome = "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]";
    assert!(
        text.contains(chrome),
        "spheres.toml: expected the text {chrome:?}, not found"
    );
    let old = ch03_antialiasing::AntiAliasing::load(&spheres).expect("a chapter 03 scene");
    let old = old.render(&overrides, &hidden).expect("renders");
    for written in [
        format!("{chrome}\nfuzz = 0"),
        format!("{chrome}\nfuzz = 0.0"),
        format!("{chrome}\nfuzz = -0.0"),
        "type = \"microfacet\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.0".to_owned(),
    ] {
        let scene = Fuzzy::parse(&spheres, &text.replacen(chrome, &written, 1))
            .unwrap_or_else(|e| panic!("{written}: {e:#}"));
        assert!(
            !needs_paths(scene.world.materials()),
            "{written:?}: expected no material that needs the path tracer, got one"
        );
        let mirrors = materials(&scene)
            .iter()
            .filter(|m| {
                matches!(
                    m,
                    FuzzyMaterial::Smooth(GlassMaterial::Whitted(WhittedMaterial::Mirror(_)))
                )
            })
            .count();
        assert_eq!(mirrors, 1, "{written}: chapter 03's mirror");
        let new = scene.render(&overrides, &hidden).expect("renders");
        assert_eq!(
            old.bits(),
            new.bits(),
            "{written:?}: chapter 03's image (left) against chapter 07's (right)"
        );
    }
    // Chapter 06's glass balls: traced as chapter 06 traces them, the same image.
    let glass = earlier("06-refraction", "glass.toml");
    let text = std::fs::read_to_string(&glass).expect("the scene");
    let old = ch06_refraction::Refraction::load(&glass).expect("a chapter 06 scene");
    let old = old.render(&overrides, &hidden).expect("renders");
    assert_eq!(
        text.matches("type = \"dielectric\"").count(),
        2,
        "dielectrics in glass.toml"
    );
    let text = text.replace("type = \"dielectric\"", "type = \"dielectric\"\nfuzz = 0");
    let scene = Fuzzy::parse(&glass, &text).unwrap_or_else(|e| panic!("{e:#}"));
    let smooth = materials(&scene)
        .iter()
        .filter(|m| matches!(m, FuzzyMaterial::Smooth(GlassMaterial::Dielectric(_))))
        .count();
    assert_eq!(smooth, 2, "chapter 06's glass");
    assert_eq!(
        old.bits(),
        render(&scene).bits(),
        "glass.toml with fuzz = 0: chapter 06's image (left) against chapter 07's (right)"
    );
    // The chapter's own scenes: the polished ball and the clear one, written with fuzz = 0.
    for (name, from) in [
        (
            "metals.toml",
            "reflectance = [0.9, 0.9, 0.9]  # fuzz absent",
        ),
        (
            "frosted.toml",
            "eta = 1.5                      # fuzz absent",
        ),
    ] {
        let text = shipped(name);
        assert!(
            text.contains(from),
            "{name}: expected the text {from:?}, not found"
        );
        let zero = text.replacen(from, &format!("fuzz = 0\n{from}"), 1);
        let scene = Fuzzy::parse(&shipped_path(name), &zero).unwrap_or_else(|e| panic!("{e:#}"));
        let original = Fuzzy::load(&shipped_path(name)).expect("a scene");
        assert_eq!(
            materials(&scene),
            materials(&original),
            "{name}: the same materials"
        );
        assert_eq!(
            render(&scene).bits(),
            render(&original).bits(),
            "{name}: the image with fuzz = 0 (left) against without (right)"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Bad input.

/// The line of the first line of `text` that starts with `needle`.
fn line_of(text: &str, needle: &str) -> usize {
    1 + text
        .lines()
        .position(|l| l.starts_with(needle))
        .unwrap_or_else(|| panic!("{needle:?} is not in the text"))
}

/// Asserts that `error` is `path:line:column: …` with a column of at least 1, and holds every
/// one of `expected`.
fn assert_located(error: &str, path: &Path, line: usize, expected: &[&str], what: &str) {
    let at = format!("{}:{line}:", path.display());
    let rest = error
        .strip_prefix(&at)
        .unwrap_or_else(|| panic!("{what}: expected the error to start with {at}, got {error}"));
    let (column, _) = rest
        .split_once(':')
        .unwrap_or_else(|| panic!("{what}: expected a column after {at}, got {error}"));
    let column: usize = column
        .parse()
        .unwrap_or_else(|_| panic!("{what}: expected a column number after {at}, got {error}"));
    assert!(
        column >= 1,
        "{what}: expected a column of at least 1, got {column} in {error}"
    );
    for part in expected {
        assert!(
            error.contains(part),
            "{what}: expected {part:?} in the error, got {error}"
        );
    }
}

/// One bad edit of a shipped scene: the text replaced, its replacement, the line the error is
/// expected at (the first line starting with the needle, after the edit) and what it says.
struct Bad {
    scene: &'static str,
    from: &'static str,
    to: &'static str,
    at: &'static str,
    says: &'static [&'static str],
}

const BAD: &[Bad] = &[
    Bad {
        scene: "metals.toml",
        from: "fuzz = 0.1 ",
        to: "fuzz = -0.1",
        at: "fuzz = -0.1",
        says: &[
            "materials.satin",
            "the fuzz g must be finite, non-negative and at most 1000, not -0.1",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "fuzz = 0.1 ",
        to: "fuzz = nan ",
        at: "fuzz = nan ",
        says: &[
            "materials.satin",
            "the fuzz g must be finite, non-negative and at most 1000, not NaN",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "fuzz = 0.1 ",
        to: "fuzz = inf ",
        at: "fuzz = inf ",
        says: &[
            "materials.satin",
            "the fuzz g must be finite, non-negative and at most 1000, not inf",
        ],
    },
    Bad {
        scene: "frosted.toml",
        from: "fuzz = 0.05 ",
        to: "fuzz = -0.1 ",
        at: "fuzz = -0.1 ",
        says: &[
            "materials.misted",
            "the fuzz g must be finite, non-negative and at most 1000, not -0.1",
        ],
    },
    Bad {
        scene: "frosted.toml",
        from: "fuzz = 0.05 ",
        to: "fuzz = nan  ",
        at: "fuzz = nan  ",
        says: &["materials.misted", "not NaN"],
    },
    Bad {
        scene: "metals.toml",
        from: "fuzz = 0.1 ",
        to: "fuzz = \"a little\"",
        at: "fuzz = \"a little\"",
        says: &["materials.satin"],
    },
    Bad {
        scene: "metals.toml",
        from: "albedo = [0.7, 0.7, 0.7]",
        to: "albedo = [0.7, 0.7, 0.7]\nfuzz = 0.2",
        at: "fuzz = 0.2",
        says: &[
            "materials.floor",
            "a lambertian material has no key `fuzz` (its keys: type, albedo)",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "albedo = [0.7, 0.7, 0.7]",
        to: "albedo = [0.7, 0.7, 0.7]\nfuzz = 0",
        at: "fuzz = 0",
        says: &["a lambertian material has no key `fuzz`"],
    },
    Bad {
        scene: "metals.toml",
        from: "reflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6",
        to: "reflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6\neta = 1.5",
        at: "eta = 1.5",
        says: &[
            "materials.rough",
            "a mirror material has no key `eta` (its keys: type, reflectance, fuzz)",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6",
        to: "type = \"microfacet\"\nreflectance = [0.9, 0.9, 0.9]",
        at: "[materials.rough]",
        says: &[
            "materials.rough",
            "a microfacet material needs the key `fuzz`",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6",
        to: "type = \"microfacet\"\nreflectance = [1.2, 0.5, 0.5]\nfuzz = 0.6",
        at: "reflectance = [1.2, 0.5, 0.5]",
        says: &[
            "materials.rough",
            "microfacet: reflectance",
            "must not exceed 1",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6",
        to: "type = \"microfacet\"\nfuzz = 0.6",
        at: "[materials.rough]",
        says: &[
            "materials.rough",
            "a microfacet material needs the key `reflectance`",
        ],
    },
    Bad {
        scene: "metals.toml",
        from: "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6",
        to: "type = \"microfacet\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = -0.6",
        at: "fuzz = -0.6",
        says: &["materials.rough", "not -0.6"],
    },
    Bad {
        scene: "metals.toml",
        from: "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6",
        to: "type = \"microfacet\"\nreflectance = [0.9, 0.9, 0.9]\nfuzz = 0.6\neta = 1.5",
        at: "eta = 1.5",
        says: &["materials.rough", "a microfacet material has no key `eta`"],
    },
    Bad {
        scene: "metals.toml",
        from: "reflectance = [0.9, 0.9, 0.9]\nfuzz = 0.1",
        to: "reflectance = [1.2, 0.9, 0.9]\nfuzz = 0.1",
        at: "reflectance = [1.2, 0.9, 0.9]",
        says: &["materials.satin", "reflectance", "must not exceed 1"],
    },
    Bad {
        scene: "metals.toml",
        from: "perturbations = 1 ",
        to: "perturbations = 0 ",
        at: "perturbations = 0",
        says: &["tracing", "0 perturbed rays: between 1 and 64"],
    },
    Bad {
        scene: "metals.toml",
        from: "perturbations = 1 ",
        to: "perturbations = 65",
        at: "perturbations = 65",
        says: &["tracing", "65 perturbed rays: between 1 and 64"],
    },
    Bad {
        scene: "metals.toml",
        from: "perturbations = 1 ",
        to: "perturbations = -1",
        at: "perturbations = -1",
        says: &["tracing"],
    },
    Bad {
        scene: "metals.toml",
        from: "wrong_side = \"ignore\"",
        to: "wrong_side = \"bounce\"",
        at: "wrong_side = \"bounce\"",
        says: &["tracing", "unknown name `bounce`"],
    },
    Bad {
        scene: "frosted.toml",
        from: "eta = 1.5\nfuzz = 0.05",
        to: "eta = 0.0\nfuzz = 0.1",
        at: "eta = 0.0",
        says: &[
            "materials.misted",
            "the index of refraction must be finite and within [0.1, 10], not 0",
        ],
    },
    Bad {
        scene: "frosted.toml",
        from: "eta = 1.5\nfuzz = 0.05",
        to: "fuzz = 0.05",
        at: "[materials.misted]",
        says: &[
            "materials.misted",
            "a dielectric material needs the key `eta`",
        ],
    },
    Bad {
        scene: "frosted.toml",
        from: "eta = 1.5\nfuzz = 0.05",
        to: "eta = 1.5\nfuzz = 0.05\nalbedo = [0.5, 0.5, 0.5]",
        at: "albedo = [0.5, 0.5, 0.5]",
        says: &[
            "materials.misted",
            "a dielectric material has no key `albedo`",
        ],
    },
];

#[test]
fn bad_fuzz_microfacets_and_tracing_are_refused_at_their_line() {
    for bad in BAD {
        let original = shipped(bad.scene);
        assert!(
            original.contains(bad.from),
            "{}: expected the text {:?}, not found",
            bad.scene,
            bad.from
        );
        let text = original.replacen(bad.from, bad.to, 1);
        let path = shipped_path(bad.scene);
        let error = Fuzzy::parse(&path, &text).expect_err(bad.to).to_string();
        let line = line_of(&text, bad.at);
        assert_located(&error, &path, line, bad.says, bad.to);
    }
}

#[test]
fn splitting_the_ray_tree_is_refused_with_the_reason() {
    let text = shipped("frosted.toml")
        .replacen("rays = \"fresnel\"", "rays = \"both\"", 1)
        .replacen("perturbations = 1 ", "perturbations = 4 ", 1);
    let path = shipped_path("frosted.toml");
    let error = Fuzzy::parse(&path, &text).expect_err("refused").to_string();
    let expected = [
        "tracing",
        "the ray tree already traces every branch",
        "rays = \"half\" or \"fresnel\"",
    ];
    assert_located(
        &error,
        &path,
        line_of(&text, "perturbations = 4"),
        &expected,
        "both",
    );
    // One perturbation is no splitting, and the tree may have it.
    let text = shipped("frosted.toml").replacen("rays = \"fresnel\"", "rays = \"both\"", 1);
    let scene = Fuzzy::parse(&path, &text).expect("a scene");
    assert_eq!(
        build_tracer(&scene.description.tables)
            .expect("a tracer")
            .glass
            .tracing,
        Tracing::Both,
        "the tracing with rays = \"both\" and one perturbation"
    );
}

#[test]
fn a_dielectric_index_of_zero_is_refused_whether_fuzzy_or_not() {
    let path = shipped_path("frosted.toml");
    let text = shipped("frosted.toml");
    for (from, to) in [
        ("eta = 1.5\nfuzz = 0.05", "eta = 0.0\nfuzz = 0.1"),
        ("eta = 1.5\nfuzz = 0.05", "eta = 0.0\nfuzz = 0"),
        ("eta = 1.5\nfuzz = 0.05", "eta = 0.0"),
    ] {
        let bad = text.replacen(from, to, 1);
        let error = Fuzzy::parse(&path, &bad).expect_err(to).to_string();
        let expected = [
            "materials.misted.eta",
            "the index of refraction must be finite and within [0.1, 10], not 0",
        ];
        let line = line_of(&bad, "eta = 0.0");
        assert_located(&error, &path, line, &expected, to);
    }
    // The chapter's own dielectrics are chapter 06's: the same refusal.
    assert_eq!(
        Dielectric::new(0.0, ch06_refraction::dielectric::FresnelModel::Exact)
            .expect_err("refused")
            .to_string(),
        "the index of refraction must be finite and within [0.1, 10], not 0"
    );
}

// ---------------------------------------------------------------------------------------------
// The program.

/// A folder of this test process's own under the system's temporary folder, empty.
struct Scratch(PathBuf);

impl Scratch {
    fn new(name: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("ch07-fuzzy-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a scratch folder");
        Self(dir)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn run(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_ch07-fuzzy"))
        .args(args)
        .output()
        .expect("the program runs")
}

#[test]
fn the_program_refuses_bad_fuzz_with_the_line_and_writes_nothing() {
    let scratch = Scratch::new("cli");
    // Chapter 03's spheres, which need no meshes, with a fuzzy chrome ball.
    let spheres =
        std::fs::read_to_string(earlier("03-antialiasing", "spheres.toml")).expect("the scene");
    let chrome = "type = \"mirror\"\nreflectance = [0.9, 0.9, 0.9]";
    assert!(
        spheres.contains(chrome),
        "spheres.toml: expected the text {chrome:?}, not found"
    );
    let good = spheres.replacen(chrome, &format!("{chrome}\nfuzz = 0.2"), 1);
    let cases = [
        ("good", good.clone(), None),
        (
            "negative",
            good.replacen("fuzz = 0.2", "fuzz = -0.1", 1),
            Some("the fuzz g must be finite, non-negative and at most 1000, not -0.1"),
        ),
        (
            "lambertian",
            good.replacen(
                "albedo = [0.7, 0.7, 0.7]",
                "albedo = [0.7, 0.7, 0.7]\nfuzz = 0.2",
                1,
            ),
            Some("a lambertian material has no key `fuzz`"),
        ),
        (
            "perturbations",
            format!("[tracing]\nperturbations = 0\n\n{good}"),
            Some("0 perturbed rays: between 1 and 64"),
        ),
    ];
    for (name, text, refusal) in cases {
        let scene = scratch.0.join(format!("{name}.toml"));
        std::fs::write(&scene, &text).expect("written");
        let image = scratch.0.join(format!("{name}.png"));
        let (scene_arg, image_arg) = (
            scene.to_str().expect("UTF-8"),
            image.to_str().expect("UTF-8"),
        );
        let args = [
            "render", scene_arg, "--width", "12", "--height", "8", "--spp", "4", "--out",
            image_arg, "--quiet",
        ];
        let out = run(&args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            !stderr.contains("panicked"),
            "{name}: expected no panic, got {stderr}"
        );
        match refusal {
            None => {
                assert!(
                    out.status.success(),
                    "{name}: expected success, got {} with {stderr}",
                    out.status
                );
                assert!(
                    image.exists(),
                    "{name}: expected the image written at {}, got none",
                    image.display()
                );
            }
            Some(message) => {
                assert!(
                    !out.status.success(),
                    "{name}: expected a refusal, got success with {stderr}"
                );
                assert!(
                    stderr.contains(message),
                    "{name}: expected {message:?} in the error, got {stderr}"
                );
                let at = format!("{}:", scene.display());
                assert!(
                    stderr.contains(&at),
                    "{name}: expected the file and line {at:?} in the error, got {stderr}"
                );
                assert!(
                    !image.exists(),
                    "{name}: expected nothing written, got {}",
                    image.display()
                );
            }
        }
    }
}
