//! A scene file as written, for any chapter's format: the chapter's tables, and the sections
//! every format shares (materials, shapes, lights, background), read in one pass that keeps
//! every key's position.

use std::collections::BTreeMap;
use std::fmt;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::SceneFormat;
use super::table::{Table, TableList, Tables};
use crate::scene::describe::{
    Described, KindList, ReadError, read_item, read_list, read_table, type_of,
};
use crate::scene::{BackgroundDescription, SceneShape};

/// A scene file of format `F`, as written.
///
/// Made by parsing a file ([`SceneFormat::parse`]), and changed as a value to make a variant
/// (`description.tables.set(LensDescription { aperture: 0.2, ..lens })`), never as TOML text.
pub struct SceneDescription<F: SceneFormat> {
    /// The chapters' tables (`[camera]`, `[film]`, `[lens]`, …), found by their type.
    pub tables: Tables,
    /// The materials, by name.
    pub materials: BTreeMap<String, Described<F::Material>>,
    /// The shapes.
    pub shapes: Vec<SceneShape>,
    /// The lights.
    pub lights: Vec<Described<F::Light>>,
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

    /// The same scene in the format `G` (an earlier chapter's, say): every table, material and
    /// light as it is, each one that `G` reads.
    ///
    /// # Errors
    /// Naming the first table, material or light that `G` does not read.
    pub fn reformat<G: SceneFormat>(&self) -> Result<SceneDescription<G>, String> {
        if let Some((name, _)) = self
            .tables
            .iter()
            .find(|(name, table)| !G::Tables::accepts(name, *table))
        {
            return Err(format!("the format reads no [{name}] of this kind"));
        }
        let materials = self.materials.iter().map(|(name, material)| {
            let adopted = G::Materials::adopt(material.as_any());
            let refused = || format!("materials.{name}: the format has no `{}`", material.name());
            Ok((name.clone(), adopted.ok_or_else(refused)?))
        });
        let lights = self.lights.iter().enumerate().map(|(i, light)| {
            G::Lights::adopt(light.as_any())
                .ok_or_else(|| format!("lights[{i}]: the format has no `{}` light", light.name()))
        });
        Ok(SceneDescription {
            tables: self.tables.clone(),
            materials: materials.collect::<Result<_, String>>()?,
            shapes: self.shapes.clone(),
            lights: lights.collect::<Result<_, String>>()?,
            background: self.background.clone(),
        })
    }
}

/// The sections every format has, written once here.
const SHARED: [&str; 4] = ["materials", "shapes", "lights", "background"];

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

/// Reads `text`, a scene file of format `F`.
///
/// # Errors
/// The first error, at the position of the text at fault: a syntax error, an unknown table or
/// key, a wrong type, a value out of range, a missing table or key.
pub(super) fn read_description<F: SceneFormat>(
    text: &str,
) -> Result<SceneDescription<F>, ReadError> {
    let root = DeTable::parse(text)?;
    let mut names = Vec::new();
    F::Tables::names(&mut names);
    let mut description = SceneDescription::<F> {
        tables: Tables::default(),
        materials: BTreeMap::new(),
        shapes: Vec::new(),
        lights: Vec::new(),
        background: None,
    };
    for (key, value) in root.into_inner() {
        match key.get_ref().as_ref() {
            "materials" => description.materials = read_materials::<F>(value)?,
            "shapes" => description.shapes = read_shapes(value)?,
            "lights" => description.lights = read_lights::<F>(value)?,
            "background" => {
                let background = read_table("background", value, BackgroundDescription::read)?;
                description.background = Some(background);
            }
            name => {
                if !F::Tables::read(name, &value, &mut description.tables)? {
                    let message = format!(
                        "unknown table `{name}`, expected one of {}",
                        every_name(&names)
                    );
                    return Err(ReadError::at(key.span(), message));
                }
            }
        }
    }
    if let Some((name, _)) = names
        .iter()
        .find(|(name, required)| *required && !description.tables.has(name))
    {
        return Err(ReadError {
            span: None,
            message: format!("a scene needs the table [{name}]"),
        });
    }
    Ok(description)
}

/// The `[[shapes]]`.
fn read_shapes(value: Spanned<DeValue<'_>>) -> Result<Vec<SceneShape>, ReadError> {
    read_list("shapes", value, |item| {
        SceneShape::read_item(item, "[[shapes]]")
    })
}

/// The `[materials.NAME]` tables, each a material of one of `F`'s kinds.
fn read_materials<F: SceneFormat>(
    value: Spanned<DeValue<'_>>,
) -> Result<BTreeMap<String, Described<F::Material>>, ReadError> {
    let span = value.span();
    let table = match value.into_inner() {
        DeValue::Table(table) => table,
        DeValue::Array(_) => {
            return Err(ReadError::at(
                span,
                "`[[materials]]` makes a list, but materials are named: write each one as \
                 `[materials.NAME]`, the name shapes refer to it by"
                    .to_owned(),
            ));
        }
        other => {
            let message = format!(
                "invalid type: {}, expected tables each written [materials.NAME]",
                type_of(&other)
            );
            return Err(ReadError::at(span, message));
        }
    };
    table
        .into_iter()
        .map(|(name, item)| {
            let material = read_item::<F::Materials, _>("material", "[materials.NAME]", item)?;
            Ok((name.into_inner().into_owned(), material))
        })
        .collect()
}

/// The `[[lights]]`, each a light of one of `F`'s kinds.
fn read_lights<F: SceneFormat>(
    value: Spanned<DeValue<'_>>,
) -> Result<Vec<Described<F::Light>>, ReadError> {
    read_list("lights", value, |item| {
        read_item::<F::Lights, _>("light", "[[lights]]", item)
    })
}
