//! A scene file as written, for any chapter's format: the chapter's tables, and the sections
//! every format shares (materials, shapes, lights, background), read in one pass that keeps
//! every key's position.

use std::collections::BTreeMap;
use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, Deserialize, DeserializeSeed, Deserializer, MapAccess, Visitor};

use super::SceneFormat;
use super::table::{Table, TableList, Tables};
use crate::scene::describe::{array_of_tables, material_map};
use crate::scene::{BackgroundDescription, ShapeDescription};

/// A scene file of format `F`, as written.
///
/// Made by parsing a file ([`SceneFormat::parse`]), and changed as a value to make a variant
/// (`description.tables.set(LensDescription { aperture: 0.2, ..lens })`), never as TOML text.
pub struct SceneDescription<F: SceneFormat> {
    /// The chapters' tables (`[camera]`, `[film]`, `[lens]`, …), found by their type.
    pub tables: Tables,
    /// The materials, by name.
    pub materials: BTreeMap<String, F::Material>,
    /// The shapes.
    pub shapes: Vec<ShapeDescription>,
    /// The lights.
    pub lights: Vec<F::Light>,
    /// The background; black when absent.
    pub background: Option<BackgroundDescription>,
}

impl<F: SceneFormat> Clone for SceneDescription<F> {
    fn clone(&self) -> Self {
        Self {
            tables: self.tables.clone(),
            materials: self.materials.clone(),
            shapes: self.shapes.clone(),
            lights: self.lights.clone(),
            background: self.background.clone(),
        }
    }
}

impl<F: SceneFormat> fmt::Debug for SceneDescription<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("SceneDescription")
            .field("tables", &self.tables)
            .field("materials", &self.materials)
            .field("shapes", &self.shapes)
            .field("lights", &self.lights)
            .field("background", &self.background)
            .finish()
    }
}

impl<F: SceneFormat> PartialEq for SceneDescription<F> {
    fn eq(&self, other: &Self) -> bool {
        self.tables == other.tables
            && self.materials == other.materials
            && self.shapes == other.shapes
            && self.lights == other.lights
            && self.background == other.background
    }
}

impl<F: SceneFormat> SceneDescription<F> {
    /// The table `T`, if the file gave it.
    #[must_use]
    pub fn table<T: Table>(&self) -> Option<&T> {
        self.tables.get()
    }

    /// The required table `T` (see [`Tables::required`]).
    #[must_use]
    pub fn required<T: Table>(&self) -> &T {
        self.tables.required()
    }
}

/// The sections every format has, written once here.
const SHARED: [&str; 4] = ["materials", "shapes", "lights", "background"];

/// A top-level key: read as a key so that an unknown one is reported where it is written.
struct SectionName<'a> {
    names: &'a [(&'static str, bool)],
}

impl<'de> DeserializeSeed<'de> for SectionName<'_> {
    type Value = String;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<String, D::Error> {
        let name = String::deserialize(deserializer)?;
        if SHARED.contains(&name.as_str()) || self.names.iter().any(|(n, _)| *n == name) {
            return Ok(name);
        }
        Err(de::Error::custom(format!(
            "unknown table `{name}`, expected one of {}",
            every_name(self.names)
        )))
    }
}

/// The tables of a format and the shared sections, quoted, for messages.
fn every_name(names: &[(&'static str, bool)]) -> String {
    let all: Vec<String> = names
        .iter()
        .map(|(n, _)| *n)
        .chain(SHARED)
        .map(|n| format!("`{n}`"))
        .collect();
    all.join(", ")
}

struct SceneVisitor<F>(PhantomData<F>);

impl<'de, F: SceneFormat> Visitor<'de> for SceneVisitor<F> {
    type Value = SceneDescription<F>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut names = Vec::new();
        F::Tables::names(&mut names);
        write!(f, "a scene: its tables {}", every_name(&names))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let mut names = Vec::new();
        F::Tables::names(&mut names);
        let mut description = SceneDescription::<F> {
            tables: Tables::default(),
            materials: BTreeMap::new(),
            shapes: Vec::new(),
            lights: Vec::new(),
            background: None,
        };
        while let Some(key) = map.next_key_seed(SectionName { names: &names })? {
            match key.as_str() {
                "materials" => {
                    description.materials = map.next_value_seed(Materials::<F>(PhantomData))?
                }
                "shapes" => {
                    description.shapes =
                        map.next_value_seed(List::<ShapeDescription>::new("shapes"))?
                }
                "lights" => {
                    description.lights = map.next_value_seed(List::<F::Light>::new("lights"))?
                }
                "background" => description.background = Some(map.next_value()?),
                _ => {
                    F::Tables::read(&key, &mut map, &mut description.tables)?;
                }
            }
        }
        if let Some((name, _)) = names
            .iter()
            .find(|(name, required)| *required && !description.tables.has(name))
        {
            return Err(de::Error::custom(format!(
                "a scene needs the table [{name}]"
            )));
        }
        Ok(description)
    }
}

impl<'de, F: SceneFormat> Deserialize<'de> for SceneDescription<F> {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_map(SceneVisitor(PhantomData))
    }
}

/// The `[materials.NAME]` tables, each a material of the format.
struct Materials<F>(PhantomData<F>);

impl<'de, F: SceneFormat> DeserializeSeed<'de> for Materials<F> {
    type Value = BTreeMap<String, F::Material>;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Self::Value, D::Error> {
        material_map(deserializer)
    }
}

/// A section that is a list of tables, each written `[[section]]`.
struct List<T> {
    section: &'static str,
    item: PhantomData<T>,
}

impl<T> List<T> {
    fn new(section: &'static str) -> Self {
        Self {
            section,
            item: PhantomData,
        }
    }
}

impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for List<T> {
    type Value = Vec<T>;

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<Vec<T>, D::Error> {
        array_of_tables(deserializer, self.section)
    }
}
