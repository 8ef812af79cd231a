//! The one reader of scene files, through two small formats: a first with chapter 03's materials
//! and point lights, and a later one that adds a kind of material and replaces the mirror by one
//! that reads the mirror's keys and one of its own, as a later chapter does.

use std::path::Path;

use drt_common::cli::Progress;
use drt_common::light::PointLight;
use drt_common::material::{Mirror, WhittedMaterial};
use drt_common::output::LinearImage;
use drt_common::render::RenderOverrides;
use drt_common::scene::describe::Colour;
use drt_common::scene::{
    DescriptionError, Keys, Kind, MirrorDescription, PointLightDescription, ReadError, ReadKind,
    Refusal, Scene, SceneDescription, SceneFormat, Table, WhittedMaterials,
};
/// The one table both formats need.
#[derive(Debug, Clone, PartialEq)]
struct Size {
    width: u32,
}

impl Table for Size {
    const NAME: &'static str = "size";
    const REQUIRED: bool = true;

    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            width: keys.required("width")?,
        })
    }
}

/// The first format: chapter 03's materials and lights.
struct First;

/// The later format: the first's, a `glow` and a mirror with a `tint`.
struct Later;

/// `type = "glow"`: a kind only the later format reads.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Glow {
    radiance: Colour,
}

/// `type = "mirror"` in the later format: the first format's mirror, and a `tint`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct TintedMirror {
    mirror: MirrorDescription,
    tint: f32,
}

impl Kind for Glow {
    const NAME: &'static str = "glow";
    type Built = WhittedMaterial;

    fn build(&self, _scene_file: &Path) -> Result<WhittedMaterial, Refusal> {
        drt_common::material::Emissive::new(self.radiance.vec3())
            .map(Into::into)
            .map_err(|e| (e.to_string(), Some("radiance")))
    }
}

impl ReadKind for Glow {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            radiance: keys.required("radiance")?,
        })
    }
}

impl Kind for TintedMirror {
    const NAME: &'static str = "mirror";
    type Built = WhittedMaterial;

    fn build(&self, _scene_file: &Path) -> Result<WhittedMaterial, Refusal> {
        Mirror::new(self.tint * self.mirror.reflectance.vec3())
            .map(Into::into)
            .map_err(|e| (e.to_string(), Some("tint")))
    }
}

impl ReadKind for TintedMirror {
    fn read(keys: &mut Keys<'_>) -> Result<Self, ReadError> {
        Ok(Self {
            mirror: MirrorDescription::read(keys)?,
            tint: keys.optional("tint")?.unwrap_or(1.0),
        })
    }
}

/// What neither test format renders: their scenes are only read and built.
fn no_render() -> anyhow::Result<LinearImage> {
    anyhow::bail!("a test format renders nothing")
}

impl SceneFormat for First {
    type Tables = Size;
    type Material = WhittedMaterial;
    type Materials = WhittedMaterials;
    type Light = PointLight;
    type Lights = PointLightDescription;
    type World = Vec<WhittedMaterial>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        built_materials(description, file)
    }

    fn render(_: &Scene<Self>, _: &RenderOverrides, _: &Progress) -> anyhow::Result<LinearImage> {
        no_render()
    }
}

impl SceneFormat for Later {
    type Tables = Size;
    type Material = WhittedMaterial;
    type Materials = (WhittedMaterials, Glow, TintedMirror);
    type Light = PointLight;
    type Lights = PointLightDescription;
    type World = Vec<WhittedMaterial>;

    fn build(
        description: &SceneDescription<Self>,
        file: &Path,
    ) -> Result<Self::World, DescriptionError> {
        built_materials(description, file)
    }

    fn render(_: &Scene<Self>, _: &RenderOverrides, _: &Progress) -> anyhow::Result<LinearImage> {
        no_render()
    }
}

/// The materials of `description`, by name.
fn built_materials<F: SceneFormat<Material = WhittedMaterial>>(
    description: &SceneDescription<F>,
    file: &Path,
) -> Result<Vec<WhittedMaterial>, DescriptionError> {
    Ok(drt_common::scene::MaterialTable::build(&description.materials, file)?.into_materials())
}

const SIZE: &str = "[size]\nwidth = 4\n";

/// The error reading `text` as a file of format `F` gives, with its place.
fn error<F: SceneFormat>(text: &str) -> String {
    match F::parse(Path::new("s.toml"), text) {
        Ok(_) => panic!("accepted: {text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_kind_reads_its_keys_and_refuses_others_where_they_are_written() {
    let text =
        format!("{SIZE}[materials.chrome]\ntype = \"mirror\"\nreflectance = [0.5, 0.5, 0.5]\n");
    let scene = First::parse(Path::new("s.toml"), &text).expect("a mirror");
    let chrome = scene.description.materials["chrome"].get::<MirrorDescription>();
    assert_eq!(chrome.map(|m| m.reflectance.vec3().x), Some(0.5));
    let with_tint = text.replace("reflectance", "tint = 2.0\nreflectance");
    assert_eq!(
        error::<First>(&with_tint),
        "s.toml:5:1: materials.chrome (mirror): a mirror material has no key `tint` (its keys: type, \
         reflectance)"
    );
    let missing = format!("{SIZE}[materials.chrome]\ntype = \"mirror\"\n");
    assert_eq!(
        error::<First>(&missing),
        "s.toml:3:1: materials.chrome (mirror): a mirror material needs the key `reflectance`"
    );
    let wrong_value = text.replace("[0.5, 0.5, 0.5]", "\"silver\"");
    assert!(
        error::<First>(&wrong_value)
            .starts_with("s.toml:5:15: materials.chrome.reflectance (mirror): invalid type"),
        "{}",
        error::<First>(&wrong_value)
    );
}

#[test]
fn a_type_that_is_missing_unknown_or_not_a_name_is_refused_with_the_types_there_are() {
    let untyped = format!("{SIZE}[materials.m]\nalbedo = [0.5, 0.5, 0.5]\n");
    assert_eq!(
        error::<First>(&untyped),
        "s.toml:3:1: materials.m: a material needs the key `type`, one of `lambertian`, `mirror`, \
         `emissive`"
    );
    let glow = format!("{SIZE}[materials.m]\ntype = \"glow\"\nradiance = [1, 1, 1]\n");
    assert_eq!(
        error::<First>(&glow),
        "s.toml:4:8: materials.m.type (glow): unknown material type `glow`, expected one of \
         `lambertian`, `mirror`, `emissive`"
    );
    assert!(Later::parse(Path::new("s.toml"), &glow).is_ok());
    let number = format!("{SIZE}[materials.m]\ntype = 3\n");
    assert!(
        error::<First>(&number).contains("expected the material `type` as a string"),
        "{}",
        error::<First>(&number)
    );
    let light = format!("{SIZE}[[lights]]\ntype = \"spot\"\n");
    assert!(
        error::<First>(&light).contains("unknown light type `spot`, expected one of `point`"),
        "{}",
        error::<First>(&light)
    );
}

#[test]
fn a_later_kind_of_the_same_name_takes_the_earlier_ones_place_and_builds_the_same() {
    let text =
        format!("{SIZE}[materials.chrome]\ntype = \"mirror\"\nreflectance = [0.5, 0.5, 0.5]\n");
    let first = First::parse(Path::new("s.toml"), &text).expect("a mirror");
    let later = Later::parse(Path::new("s.toml"), &text).expect("a mirror");
    let chrome = &later.description.materials["chrome"];
    assert!(chrome.get::<MirrorDescription>().is_none());
    assert_eq!(chrome.get::<TintedMirror>().map(|m| m.tint), Some(1.0));
    assert_eq!(first.world, later.world);
    let tinted = Later::parse(
        Path::new("s.toml"),
        &text.replace("reflectance", "tint = 0.5\nreflectance"),
    )
    .expect("a tinted mirror");
    assert_ne!(tinted.world, first.world);
}

#[test]
fn a_description_moves_to_a_format_that_reads_all_of_it_and_no_other() {
    let text = format!(
        "{SIZE}[materials.white]\ntype = \"lambertian\"\nalbedo = [0.5, 0.5, 0.5]\n\
         [[lights]]\ntype = \"point\"\nposition = [0, 1, 0]\nintensity = [1, 1, 1]\n"
    );
    let later = Later::parse_description(Path::new("s.toml"), &text).expect("a scene");
    let first = later.reformat::<First>().expect("chapter 03's kinds only");
    assert_eq!(first.materials.len(), 1);
    assert_eq!(first.lights.len(), 1);
    let glow = text.replace("type = \"lambertian\"\nalbedo", "type = \"glow\"\nradiance");
    let later = Later::parse_description(Path::new("s.toml"), &glow).expect("a scene");
    assert_eq!(
        later.reformat::<First>().map(|_| ()),
        Err("materials.white: the format has no `glow`".to_owned())
    );
}

#[test]
fn sections_written_the_wrong_way_round_say_how_to_write_them() {
    let e = error::<First>(&format!("{SIZE}[lights]\ntype = \"point\"\n"));
    assert!(
        e.contains("write each item under its own `[[lights]]`"),
        "{e}"
    );
    let e = error::<First>(&format!("{SIZE}[[materials]]\ntype = \"mirror\"\n"));
    assert!(e.contains("write each one as `[materials.NAME]`"), "{e}");
    let e = error::<First>(&format!("{SIZE}[materials]\nwhite = 5\n"));
    assert!(
        e.contains("expected a material: a table with a `type` and its keys"),
        "{e}"
    );
    let e = error::<First>("[sise]\nwidth = 4\n");
    assert!(e.starts_with("s.toml:1:2: unknown table `sise`"), "{e}");
    let e = error::<First>("[background]\nradiance = [0, 0, 0]\n");
    assert_eq!(e, "s.toml:1:1: a scene needs the table [size]");
}
