//! The sections of a scene file that hold many items: `[[shapes]]` and `[[lights]]` (arrays of
//! tables) and `[materials.NAME]` (a table of tables). Writing one the other way round, `[shapes]`
//! or `[[materials]]`, is a common slip; the error says how the section is written.

use std::collections::BTreeMap;
use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

use super::{LightDescription, ShapeDescription};

/// Reads an array of tables, each written `[[section]]`.
struct ArrayOfTables<T> {
    section: &'static str,
    item: PhantomData<T>,
}

impl<'de, T: Deserialize<'de>> Visitor<'de> for ArrayOfTables<T> {
    type Value = Vec<T>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "tables each written [[{}]]", self.section)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Vec<T>, A::Error> {
        let mut items = Vec::new();
        while let Some(item) = seq.next_element()? {
            items.push(item);
        }
        Ok(items)
    }

    fn visit_map<A: MapAccess<'de>>(self, _map: A) -> Result<Vec<T>, A::Error> {
        Err(de::Error::custom(format!(
            "`[{0}]` is one table, but `{0}` is a list: write each item under its own `[[{0}]]`",
            self.section
        )))
    }
}

/// The items of the section `section`, an array of tables: how a chapter reads a list section
/// of its own, with the same error for `[section]`.
///
/// # Errors
/// An item's own error, or a message saying how the section is written.
pub fn array_of_tables<'de, D: Deserializer<'de>, T: Deserialize<'de>>(
    deserializer: D,
    section: &'static str,
) -> Result<Vec<T>, D::Error> {
    deserializer.deserialize_seq(ArrayOfTables {
        section,
        item: PhantomData,
    })
}

/// Reads the `[[shapes]]` of a scene file (for `#[serde(deserialize_with = …)]`).
///
/// # Errors
/// A shape's own error, or a message saying how the section is written when it is not an array
/// of tables.
pub fn shape_list<'de, D: Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<ShapeDescription>, D::Error> {
    array_of_tables(deserializer, "shapes")
}

/// Reads the `[[lights]]` of a scene file (for `#[serde(deserialize_with = …)]`).
///
/// # Errors
/// As [`shape_list`].
pub fn light_list<'de, D: Deserializer<'de>>(
    deserializer: D,
) -> Result<Vec<LightDescription>, D::Error> {
    array_of_tables(deserializer, "lights")
}

/// Reads the `[materials.NAME]` tables of a scene file, each a material description `M`.
struct MaterialTables<M>(PhantomData<M>);

impl<'de, M: Deserialize<'de>> Visitor<'de> for MaterialTables<M> {
    type Value = BTreeMap<String, M>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("tables each written [materials.NAME]")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
        let mut materials = BTreeMap::new();
        while let Some((name, material)) = map.next_entry()? {
            materials.insert(name, material);
        }
        Ok(materials)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, _seq: A) -> Result<Self::Value, A::Error> {
        Err(de::Error::custom(
            "`[[materials]]` makes a list, but materials are named: write each one as \
             `[materials.NAME]`, the name shapes refer to it by",
        ))
    }
}

/// Reads the `[materials.NAME]` tables of a scene file (for `#[serde(deserialize_with = …)]`),
/// each a material description `M`: common's [`super::MaterialDescription`], or a chapter's own.
///
/// # Errors
/// A material's own error, or a message saying how the section is written when it is a list.
pub fn material_map<'de, D: Deserializer<'de>, M: Deserialize<'de>>(
    deserializer: D,
) -> Result<BTreeMap<String, M>, D::Error> {
    deserializer.deserialize_map(MaterialTables(PhantomData))
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use super::*;
    use crate::scene::MaterialDescription;

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Scene {
        #[serde(default, deserialize_with = "shape_list")]
        shapes: Vec<ShapeDescription>,
        #[serde(default, deserialize_with = "light_list")]
        lights: Vec<LightDescription>,
        #[serde(default, deserialize_with = "material_map")]
        materials: BTreeMap<String, MaterialDescription>,
    }

    fn error(text: &str) -> String {
        toml::from_str::<Scene>(text)
            .unwrap_err()
            .message()
            .to_owned()
    }

    #[test]
    fn sections_written_the_wrong_way_round_say_how_to_write_them() {
        let shape = "type = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n";
        let e = error(&format!("[shapes]\n{shape}"));
        assert!(
            e.contains("write each item under its own `[[shapes]]`"),
            "{e}"
        );
        let e = error("[lights]\ntype = \"point\"\n");
        assert!(e.contains("`[[lights]]`"), "{e}");
        let e = error("[[materials]]\ntype = \"mirror\"\nreflectance = [1, 1, 1]\n");
        assert!(e.contains("write each one as `[materials.NAME]`"), "{e}");
        let e = error("[materials]\nwhite = 5\n");
        assert!(
            e.contains("expected a material: a table with a `type` and its keys"),
            "{e}"
        );
        let material = "[materials.m]\ntype = \"mirror\"\nreflectance = [1, 1, 1]\n";
        let text = format!("{material}[[shapes]]\n{shape}[[shapes]]\n{shape}");
        let scene: Scene = toml::from_str(&text).expect("two shapes");
        let counts = (
            scene.shapes.len(),
            scene.lights.len(),
            scene.materials.len(),
        );
        assert_eq!(counts, (2, 0, 1));
    }
}
