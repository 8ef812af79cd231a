//! Why a scene's description could not be built, and where in its file.

use std::path::Path;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::scene::SceneFileError;
use crate::scene::file::line_and_column;

/// A described item could not be built: which item, which of its keys if one is to blame, and
/// why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{item}: {message}")]
pub struct DescriptionError {
    /// The item as the file names it: `shapes[2] (sphere)`, `materials.red`, `lights[0] (point)`.
    pub item: String,
    /// The path of the item in the file's tables: `["shapes", "2"]`, `["materials", "red"]`.
    pub path: Vec<String>,
    /// The key of the item that is at fault (`material`, `path`), if one is.
    pub key: Option<&'static str>,
    /// What is wrong.
    pub message: String,
}

impl DescriptionError {
    /// The error of the key `key` of the top-level table `table` (`[shutter] close`).
    #[must_use]
    pub fn of_table_key(table: &str, key: &'static str, message: String) -> Self {
        Self {
            item: table.into(),
            path: vec![table.into()],
            key: Some(key),
            message,
        }
    }

    /// The error for item `item`, found at `path` in the file's tables.
    pub(super) fn new(item: String, path: Vec<String>, message: String) -> Self {
        Self {
            item,
            path,
            key: None,
            message,
        }
    }

    /// The same error, blamed on the item's key `key`.
    #[must_use]
    pub(super) fn at_key(self, key: &'static str) -> Self {
        Self {
            key: Some(key),
            ..self
        }
    }

    /// The error as a [`SceneFileError`] at the line and column of the item (or its key) in
    /// `text`, the contents of the scene file `file`; at 1:1 when the text does not hold the
    /// item (it was built from another text).
    #[must_use]
    pub fn locate(&self, file: &Path, text: &str) -> SceneFileError {
        let offset = span_start(text, &self.path, self.key).unwrap_or(0);
        let (line, column) = line_and_column(text, offset);
        SceneFileError::Invalid {
            path: file.to_path_buf(),
            line,
            column,
            message: self.to_string(),
        }
    }
}

/// `error` with the item it lies in named first (`shapes[2] (sphere): …`), for the errors serde
/// finds while reading the file (a wrong type, an unknown key), which know their line but not
/// the item. Other errors, and errors outside the items, are returned as they are.
#[must_use]
pub fn name_the_item(error: SceneFileError, text: &str) -> SceneFileError {
    let SceneFileError::Invalid {
        path,
        line,
        column,
        message,
    } = error
    else {
        return error;
    };
    let message = match item_at(text, offset_of(text, line, column)) {
        Some(item) => format!("{item}: {message}"),
        None => message,
    };
    SceneFileError::Invalid {
        path,
        line,
        column,
        message,
    }
}

/// The name of the shape, light or material whose text holds byte `offset`, with its `type`, or
/// of the section (`camera`, `film`) that holds it.
fn item_at(text: &str, offset: usize) -> Option<String> {
    let root = DeTable::parse(text).ok()?;
    let named = |item: &DeValue<'_>, name: String| match item
        .get("type")
        .and_then(|t| t.get_ref().as_str())
    {
        Some(kind) => format!("{name} ({kind})"),
        None => name,
    };
    // A table's span is its header; its text reaches to the end of its last value.
    let holds = |item: &Spanned<DeValue<'_>>| {
        let values = item.get_ref().as_table().into_iter().flatten();
        let end = values
            .map(|(_, v)| v.span().end)
            .fold(item.span().end, usize::max);
        (item.span().start..end).contains(&offset)
    };
    for section in ["shapes", "lights"] {
        let items = root
            .get_ref()
            .get(section)
            .and_then(|v| v.get_ref().as_array());
        for (i, item) in items.into_iter().flatten().enumerate() {
            if holds(item) {
                return Some(named(item.get_ref(), format!("{section}[{i}]")));
            }
        }
    }
    let materials = root
        .get_ref()
        .get("materials")
        .and_then(|v| v.get_ref().as_table());
    for (name, item) in materials.into_iter().flatten() {
        if holds(item) {
            return Some(named(
                item.get_ref(),
                format!("materials.{}", name.get_ref()),
            ));
        }
    }
    // Any other section (`camera`, `film`, …) is one table, named as it is.
    let sections = root.get_ref().iter();
    sections
        .filter(|(name, _)| !["shapes", "lights", "materials"].contains(&name.get_ref().as_ref()))
        .find(|(_, item)| holds(item))
        .map(|(name, _)| name.get_ref().to_string())
}

/// The byte offset of `line` and `column` (both from 1, the column in characters) in `text`.
fn offset_of(text: &str, line: usize, column: usize) -> usize {
    let line_start: usize = text
        .split_inclusive('\n')
        .take(line.saturating_sub(1))
        .map(str::len)
        .sum();
    let rest = text.get(line_start..).unwrap_or("");
    line_start
        + rest
            .char_indices()
            .nth(column.saturating_sub(1))
            .map_or(rest.len(), |(i, _)| i)
}

/// The byte offset where the value at `path` (then `key`) starts in the TOML `text`.
fn span_start(text: &str, path: &[String], key: Option<&str>) -> Option<usize> {
    let root = DeTable::parse(text).ok()?;
    let mut span = root.span();
    let mut value: Option<&DeValue<'_>> = None;
    for segment in path.iter().map(String::as_str).chain(key) {
        let next = match value {
            None => root.get_ref().get(segment)?,
            Some(v) => match segment.parse::<usize>() {
                Ok(index) if matches!(v, DeValue::Array(_)) => v.get(index)?,
                _ => v.get(segment)?,
            },
        };
        span = next.span();
        value = Some(next.get_ref());
    }
    Some(span.start)
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "[film]\nwidth = 1\n\n[materials.red]\ntype = \"lambertian\"\n\n[[shapes]]\nradius = 1\n\n\
                        [[shapes]]\ntype = \"sphere\"\nmaterial = \"blue\"\n";

    fn error(path: &[&str], key: Option<&'static str>) -> DescriptionError {
        let e = DescriptionError::new(
            "item".into(),
            path.iter().map(|s| (*s).to_owned()).collect(),
            "broken".into(),
        );
        match key {
            Some(k) => e.at_key(k),
            None => e,
        }
    }

    #[test]
    fn serde_errors_inside_an_item_are_prefixed_with_its_name() {
        let at = |line, column| {
            let e = SceneFileError::Invalid {
                path: "s.toml".into(),
                line,
                column,
                message: "wrong".into(),
            };
            name_the_item(e, TEXT).to_string()
        };
        assert_eq!(at(12, 12), "s.toml:12:12: shapes[1] (sphere): wrong");
        assert_eq!(at(8, 1), "s.toml:8:1: shapes[0]: wrong");
        assert_eq!(at(5, 3), "s.toml:5:3: materials.red (lambertian): wrong");
        assert_eq!(at(2, 1), "s.toml:2:1: film: wrong");
        assert_eq!(at(3, 1), "s.toml:3:1: wrong");
    }

    #[test]
    fn offsets_and_lines_round_trip() {
        for offset in 0..TEXT.len() {
            let (line, column) = line_and_column(TEXT, offset);
            assert_eq!(offset_of(TEXT, line, column), offset);
        }
    }

    #[test]
    fn a_key_of_the_second_shape_is_found_at_its_line_and_column() {
        let e = error(&["shapes", "1"], Some("material")).locate(Path::new("s.toml"), TEXT);
        assert_eq!(e.to_string(), "s.toml:12:12: item: broken");
    }

    #[test]
    fn a_named_table_is_found_and_a_missing_item_falls_back_to_the_start() {
        let e = error(&["materials", "red"], None).locate(Path::new("s.toml"), TEXT);
        assert!(e.to_string().starts_with("s.toml:4:"), "{e}");
        let e = error(&["shapes", "7"], None).locate(Path::new("s.toml"), TEXT);
        assert!(e.to_string().starts_with("s.toml:1:1: "), "{e}");
    }
}
