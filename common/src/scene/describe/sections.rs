//! The sections of a scene file that are lists of tables: `[[shapes]]`, and a chapter's own
//! (`[[moving]]`). Writing one as a single table, `[shapes]`, is a common slip; the error says
//! how the section is written.

use std::fmt;
use std::marker::PhantomData;

use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};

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
        Err(de::Error::custom(list_written_as_one_table(self.section)))
    }
}

/// What is wrong with the list section `section` written as one table, `[section]`.
pub(crate) fn list_written_as_one_table(section: &str) -> String {
    format!(
        "`[{section}]` is one table, but `{section}` is a list: write each item under its own `[[{section}]]`"
    )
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

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use super::*;
    use crate::scene::ShapeDescription;

    fn shapes<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<ShapeDescription>, D::Error> {
        array_of_tables(d, "shapes")
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    struct Scene {
        #[serde(default, deserialize_with = "shapes")]
        shapes: Vec<ShapeDescription>,
    }

    #[test]
    fn a_list_written_as_one_table_says_how_to_write_it() {
        let shape = "type = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 1, 0]\nmaterial = \"m\"\n";
        let e = toml::from_str::<Scene>(&format!("[shapes]\n{shape}")).unwrap_err();
        assert!(
            e.message()
                .contains("write each item under its own `[[shapes]]`"),
            "{e}"
        );
        let text = format!("[[shapes]]\n{shape}[[shapes]]\n{shape}");
        let scene: Scene = toml::from_str(&text).expect("two shapes");
        assert_eq!(scene.shapes.len(), 2);
    }
}
