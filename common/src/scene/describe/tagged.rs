//! The keys of a shape, read as one flat table and then checked against its `type`.
//!
//! Serde's internally tagged enums buffer the table before they look at it, and the buffer has
//! lost the positions: a wrong type or a misspelt key would be reported at the start of the
//! item. Reading every key a shape of any type may have into one flat struct of `Option`s keeps
//! each key's position; the checks here then say which keys the shape's type needs and allows,
//! and [`deserialize_kind`] reads the `type` itself with a message that names the key and every
//! type there is. (Materials and lights, whose kinds chapters add, are read by
//! [`crate::scene::Keys`] instead.)

use std::fmt;
use std::marker::PhantomData;

use serde::Deserializer;
use serde::de::{self, Visitor};

/// The `type` of a tagged item: a closed list of names.
pub trait Tag: Copy + PartialEq + 'static {
    /// What the item is, for messages: `shape`, `material`, `light`.
    const ITEM: &'static str;
    /// Every type, with its name as the file writes it.
    const NAMES: &'static [(&'static str, Self)];

    /// The name as the file writes it.
    fn name(self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, kind)| *kind == self)
            .map_or("", |(name, _)| name)
    }
}

/// The names of `K`'s types, quoted and separated by commas.
fn names<K: Tag>() -> String {
    let quoted: Vec<String> = K::NAMES.iter().map(|(n, _)| format!("`{n}`")).collect();
    quoted.join(", ")
}

/// Reads the `type` of an item; anything but one of its names is an error that names the key
/// and lists the names.
///
/// # Errors
/// A value that is not one of `K`'s names.
pub fn deserialize_kind<'de, D: Deserializer<'de>, K: Tag>(deserializer: D) -> Result<K, D::Error> {
    struct Names<K>(PhantomData<K>);

    impl<K: Tag> Visitor<'_> for Names<K> {
        type Value = K;

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(
                f,
                "the {} `type` as a string, one of {}",
                K::ITEM,
                names::<K>()
            )
        }

        fn visit_str<E: de::Error>(self, name: &str) -> Result<K, E> {
            K::NAMES
                .iter()
                .find(|(n, _)| *n == name)
                .map(|(_, kind)| *kind)
                .ok_or_else(|| {
                    E::custom(format!(
                        "unknown {} type `{name}`, expected one of {}",
                        K::ITEM,
                        names::<K>()
                    ))
                })
        }
    }

    deserializer.deserialize_str(Names(PhantomData))
}

/// The value of the key `key` that an item of type `kind` needs.
///
/// # Errors
/// A message naming the missing key.
pub fn required<T>(kind: &str, key: &str, value: Option<T>) -> Result<T, String> {
    value.ok_or_else(|| format!("a {kind} needs the key `{key}`"))
}

/// `Ok` when every present key of `present` (key, whether given) is one of `allowed`.
///
/// # Errors
/// A message naming the first key that an item of type `kind` does not have, with its keys.
pub fn only(kind: &str, allowed: &[&str], present: &[(&str, bool)]) -> Result<(), String> {
    match present
        .iter()
        .find(|(key, given)| *given && !allowed.contains(key))
    {
        Some((key, _)) => Err(format!(
            "a {kind} has no key `{key}` (its keys: type, {})",
            allowed.join(", ")
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use super::*;

    #[derive(Debug, Clone, Copy, PartialEq)]
    enum Fruit {
        Apple,
        Pear,
    }

    impl Tag for Fruit {
        const ITEM: &'static str = "fruit";
        const NAMES: &'static [(&'static str, Self)] =
            &[("apple", Self::Apple), ("pear", Self::Pear)];
    }

    #[derive(Debug, Deserialize)]
    struct Basket {
        #[serde(rename = "type", deserialize_with = "deserialize_kind")]
        kind: Fruit,
    }

    #[test]
    fn a_type_is_read_by_name_and_anything_else_names_the_key_and_the_types() {
        let kind = |text: &str| {
            toml::from_str::<Basket>(text)
                .map(|b| b.kind)
                .map_err(|e| e.message().to_owned())
        };
        assert_eq!(kind("type = \"pear\""), Ok(Fruit::Pear));
        assert_eq!(Fruit::Pear.name(), "pear");
        assert_eq!(
            kind("type = \"plum\""),
            Err("unknown fruit type `plum`, expected one of `apple`, `pear`".into())
        );
        assert_eq!(
            kind("type = true"),
            Err("invalid type: boolean `true`, expected the fruit `type` as a string, one of `apple`, `pear`".into())
        );
    }

    #[test]
    fn a_missing_or_foreign_key_is_named() {
        assert_eq!(required("sphere", "radius", Some(1.0)), Ok(1.0));
        let e = required::<f32>("sphere", "radius", None).unwrap_err();
        assert_eq!(e, "a sphere needs the key `radius`");
        let present = [("radius", true), ("normal", true), ("point", false)];
        let e = only("sphere", &["centre", "radius"], &present).unwrap_err();
        assert!(e.starts_with("a sphere has no key `normal`"), "{e}");
        assert!(only("disc", &["normal", "radius"], &present).is_ok());
    }
}
