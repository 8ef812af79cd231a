//! Why a scene's description could not be built, and where in its file: every error names the
//! key at fault by its path through the file's tables (`lights[2].radius`), with the type of the
//! item it lies in (`(disc)`), so that reading and building report in one format:
//!
//! `scene.toml:12:3: lights[2].radius (disc): …`, `scene.toml:9:7: film.width: …`.

use std::fmt;
use std::ops::Range;
use std::path::Path;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use super::keys::ReadError;
use crate::scene::SceneFileError;
use crate::scene::file::{invalid_at, line_and_column};

/// One step of a path through a scene file's tables: a key, or an index into a list of tables.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Step {
    /// A key of a table: `film`, `radius`, the name of a material.
    Key(String),
    /// An item of a list of tables (`[[shapes]]`), from 0.
    Index(usize),
}

/// Where a value lies in a scene file's tables, as messages name it: `film.width`,
/// `lights[2].radius`, `materials.glass.eta`, `moving[1].shape.radius`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct KeyPath(Vec<Step>);

impl KeyPath {
    /// The top-level table or list `name`: `film`, `shapes`.
    #[must_use]
    pub fn table(name: &str) -> Self {
        Self(vec![Step::Key(name.to_owned())])
    }

    /// Item `index` of the top-level list `section`: `shapes[2]`.
    #[must_use]
    pub fn item(section: &str, index: usize) -> Self {
        Self::table(section).index(index)
    }

    /// The same path, then the key `key`.
    #[must_use]
    pub fn key(mut self, key: &str) -> Self {
        self.0.push(Step::Key(key.to_owned()));
        self
    }

    /// The same path, then item `index` of the list it names.
    #[must_use]
    pub fn index(mut self, index: usize) -> Self {
        self.0.push(Step::Index(index));
        self
    }

    /// The steps, from the top-level table.
    #[must_use]
    pub fn steps(&self) -> &[Step] {
        &self.0
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, step) in self.0.iter().enumerate() {
            match step {
                Step::Index(index) => write!(f, "[{index}]")?,
                Step::Key(key) => {
                    if i > 0 {
                        f.write_str(".")?;
                    }
                    // A key that TOML could not write bare is quoted, as the file quotes it.
                    let bare = !key.is_empty()
                        && key
                            .chars()
                            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
                    if bare {
                        f.write_str(key)?;
                    } else {
                        write!(f, "{key:?}")?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// What an error names before its message: the path, then the item's type in parentheses
/// (`lights[2].radius (disc)`, `film.width`).
fn heading(path: &KeyPath, kind: Option<&str>) -> String {
    match kind {
        Some(kind) => format!("{path} ({kind})"),
        None => path.to_string(),
    }
}

/// Why a constructor refused a described item, and the item's key at fault if one is: what
/// [`Kind::build`](crate::scene::Kind::build) returns, and
/// [`DescriptionError::refused`] places.
pub type Refusal = (String, Option<&'static str>);

/// A described item could not be built: which item or table, which of its keys if one is to
/// blame, and why. Shown as `lights[2].radius (disc): …` (the item's path, the key, the item's
/// type) or `film.width: …`.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}: {message}", heading(&self.place(), *kind))]
pub struct DescriptionError {
    /// The item or table in the file's tables: `shapes[2]`, `materials.red`, `film`.
    pub path: KeyPath,
    /// The item's type, if it has one: `sphere`, `lambertian`.
    pub kind: Option<&'static str>,
    /// The key of the item that is at fault (`material`, `radius`), if one is.
    pub key: Option<&'static str>,
    /// What is wrong.
    pub message: String,
}

impl DescriptionError {
    /// The error of the item at `path`, of type `kind` if it has one.
    #[must_use]
    pub fn new(path: KeyPath, kind: Option<&'static str>, message: String) -> Self {
        Self {
            path,
            kind,
            key: None,
            message,
        }
    }

    /// The `refusal` of the item at `path`, of type `kind` if it has one: blamed on the key
    /// the refusal names, if it names one.
    #[must_use]
    pub fn refused(path: KeyPath, kind: Option<&'static str>, refusal: Refusal) -> Self {
        let (message, key) = refusal;
        Self {
            path,
            kind,
            key,
            message,
        }
    }

    /// The error of the top-level table `table` as a whole (`camera`).
    #[must_use]
    pub fn of_table(table: &str, message: String) -> Self {
        Self::new(KeyPath::table(table), None, message)
    }

    /// The error of the key `key` of the top-level table `table` (`[shutter] close`).
    #[must_use]
    pub fn of_table_key(table: &str, key: &'static str, message: String) -> Self {
        Self::new(KeyPath::table(table), None, message).at_key(key)
    }

    /// The same error, blamed on the item's key `key`.
    #[must_use]
    pub fn at_key(self, key: &'static str) -> Self {
        Self {
            key: Some(key),
            ..self
        }
    }

    /// The path of what is at fault: the item's, then the key's if one is to blame.
    #[must_use]
    pub fn place(&self) -> KeyPath {
        match self.key {
            Some(key) => self.path.clone().key(key),
            None => self.path.clone(),
        }
    }

    /// The error as a [`SceneFileError`] at the line and column of the item (or its key) in
    /// `text`, the contents of the scene file `file`; at 1:1 when the text does not hold the
    /// item (it was built from another text).
    #[must_use]
    pub fn locate(&self, file: &Path, text: &str) -> SceneFileError {
        let offset = span_start(text, &self.place()).unwrap_or(0);
        let (line, column) = line_and_column(text, offset);
        SceneFileError::Invalid {
            path: file.to_path_buf(),
            line,
            column,
            message: self.to_string(),
        }
    }
}

/// `error`, met while reading `text` (the contents of the scene file `file`), at its line and
/// column. An error inside a table (a wrong type, a number out of range, an unknown key) is
/// prefixed with the path of the key whose value holds it and the type of its item, as a
/// [`DescriptionError`] is: `lights[0].p0 (parallelogram): …`, `camera.fov: …`; for a key the
/// table does not know, with the table's path (`film: unknown field `heigth`…`). Syntax errors
/// and errors of the whole file are left as they are.
#[must_use]
pub fn place_read_error(file: &Path, text: &str, error: &ReadError) -> SceneFileError {
    let named = error.span.clone().and_then(|span| key_at(text, span));
    let heading = named.map(|(path, kind)| heading(&path, kind.as_deref()));
    invalid_at(file, text, error.span.clone(), &error.message, heading)
}

/// The path of the innermost key of `text` whose value holds the start of `span`, with the type
/// of the innermost table on the path that has one. A list of tables is entered item by item
/// (`moving[1].shape.radius`); a list of numbers is not (`p0`, for any of its numbers). A span in
/// a key itself gives the table that holds it. `None` for the whole file, outside every table,
/// or for a text that does not parse.
fn key_at(text: &str, span: Range<usize>) -> Option<(KeyPath, Option<String>)> {
    let root = DeTable::parse(text).ok()?;
    if span == root.span() {
        return None;
    }
    let (path, kind) = find_in_table(root.get_ref(), &KeyPath::default(), None, span.start)?;
    (!path.steps().is_empty()).then(|| (path, kind.map(str::to_owned)))
}

/// A path found, and the type of its innermost table that has one.
type Found<'a> = (KeyPath, Option<&'a str>);

/// The type `table` names (its `type` key), or else `outer`, the type of the item it lies in.
fn kind_of<'a>(table: &'a DeTable<'_>, outer: Option<&'a str>) -> Option<&'a str> {
    table
        .get("type")
        .and_then(|t| t.get_ref().as_str())
        .or(outer)
}

/// The innermost key of `table` (at `path`, in an item of type `outer`) whose value holds byte
/// `offset`.
fn find_in_table<'a>(
    table: &'a DeTable<'_>,
    path: &KeyPath,
    outer: Option<&'a str>,
    offset: usize,
) -> Option<Found<'a>> {
    let kind = kind_of(table, outer);
    for (key, value) in table {
        if key.span().contains(&offset) {
            return Some((path.clone(), kind));
        }
        let here = path.clone().key(key.get_ref());
        if let Some(found) = find_in_value(value, &here, kind, offset) {
            return Some(found);
        }
    }
    None
}

/// The innermost key at or inside `value` (at `path`, in an item of type `outer`) that holds
/// byte `offset`.
fn find_in_value<'a>(
    value: &'a Spanned<DeValue<'_>>,
    path: &KeyPath,
    outer: Option<&'a str>,
    offset: usize,
) -> Option<Found<'a>> {
    let kind = match value.get_ref() {
        DeValue::Table(table) => {
            let found = find_in_table(table, path, outer, offset);
            if found.is_some() {
                return found;
            }
            kind_of(table, outer)
        }
        DeValue::Array(items) if items.iter().any(|item| item.get_ref().is_table()) => {
            let mut items = items.iter().enumerate();
            let found = items
                .find_map(|(i, item)| find_in_value(item, &path.clone().index(i), outer, offset));
            if found.is_some() {
                return found;
            }
            outer
        }
        _ => outer,
    };
    // A table's span is its header, a list of tables' its first header, a value's its text.
    value.span().contains(&offset).then(|| (path.clone(), kind))
}

/// The byte offset where the value at `path` starts in the TOML `text`.
fn span_start(text: &str, path: &KeyPath) -> Option<usize> {
    let root = DeTable::parse(text).ok()?;
    let mut span = root.span();
    let mut value: Option<&DeValue<'_>> = None;
    for step in path.steps() {
        let next = match (value, step) {
            (None, Step::Key(key)) => root.get_ref().get(key.as_str())?,
            (Some(v), Step::Key(key)) => v.get(key.as_str())?,
            (Some(v), Step::Index(index)) => v.get(*index)?,
            (None, Step::Index(_)) => return None,
        };
        span = next.span();
        value = Some(next.get_ref());
    }
    Some(span.start)
}

#[cfg(test)]
mod tests {
    use serde::Deserialize;

    use super::*;

    const TEXT: &str = "[film]\nwidth = 1\n\n[materials.red]\ntype = \"lambertian\"\n\n[[shapes]]\nradius = 1\n\n\
                        [[shapes]]\ntype = \"sphere\"\nmaterial = \"blue\"\n";

    fn error(path: KeyPath, key: Option<&'static str>) -> DescriptionError {
        let e = DescriptionError::new(path, Some("sphere"), "broken".into());
        match key {
            Some(k) => e.at_key(k),
            None => e,
        }
    }

    /// The heading of the key whose value holds the text at `line` and `column` of `text`.
    fn named_at(text: &str, line: usize, column: usize) -> Option<String> {
        let start: usize = text
            .split_inclusive('\n')
            .take(line - 1)
            .map(str::len)
            .sum::<usize>()
            + column
            - 1;
        key_at(text, start..start + 1).map(|(path, kind)| heading(&path, kind.as_deref()))
    }

    #[test]
    fn a_value_is_named_by_its_key_path_and_its_item_type() {
        let at = |line, column| named_at(TEXT, line, column);
        assert_eq!(at(12, 12).as_deref(), Some("shapes[1].material (sphere)"));
        assert_eq!(at(11, 8).as_deref(), Some("shapes[1].type (sphere)"));
        assert_eq!(at(8, 10).as_deref(), Some("shapes[0].radius"));
        assert_eq!(at(7, 1).as_deref(), Some("shapes[0]"));
        assert_eq!(at(10, 1).as_deref(), Some("shapes[1] (sphere)"));
        assert_eq!(at(5, 8).as_deref(), Some("materials.red.type (lambertian)"));
        assert_eq!(at(4, 1).as_deref(), Some("materials.red (lambertian)"));
        assert_eq!(at(2, 9).as_deref(), Some("film.width"));
        assert_eq!(at(1, 1).as_deref(), Some("film"));
        assert_eq!(at(3, 1), None, "between the tables");
    }

    #[test]
    fn a_key_itself_names_the_table_that_holds_it() {
        assert_eq!(named_at(TEXT, 2, 1).as_deref(), Some("film"));
        assert_eq!(named_at(TEXT, 8, 1).as_deref(), Some("shapes[0]"));
    }

    #[test]
    fn nested_tables_and_inline_lists_are_entered_and_lists_of_numbers_are_not() {
        let text = "[[moving]]\ntranslate = [1, 0, 0]\n[moving.shape]\ntype = \"sphere\"\nradius = 1\n\n\
                    [[moving]]\ntranslate = [0, 1e999, 0]\n[moving.shape]\ntype = \"disc\"\nradius = 2\n\n\
                    [lists]\nitems = [{ type = \"a\", n = 1 }, { n = 2 }]\n\"two words\" = 1\n";
        let at = |line, column| named_at(text, line, column);
        assert_eq!(
            at(5, 10).as_deref(),
            Some("moving[0].shape.radius (sphere)")
        );
        assert_eq!(at(11, 10).as_deref(), Some("moving[1].shape.radius (disc)"));
        assert_eq!(at(9, 1).as_deref(), Some("moving[1].shape (disc)"));
        assert_eq!(at(8, 18).as_deref(), Some("moving[1].translate"));
        assert_eq!(at(14, 28).as_deref(), Some("lists.items[0].n (a)"));
        assert_eq!(at(14, 23).as_deref(), Some("lists.items[0] (a)"));
        assert_eq!(at(14, 39).as_deref(), Some("lists.items[1].n"));
        assert_eq!(at(15, 15).as_deref(), Some("lists.\"two words\""));
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[expect(dead_code, reason = "read only to be refused")]
    struct Film {
        width: u32,
        height: u32,
    }

    #[derive(Debug, Deserialize)]
    #[serde(deny_unknown_fields)]
    #[expect(dead_code, reason = "read only to be refused")]
    struct Scene {
        film: Film,
    }

    #[test]
    fn errors_of_the_whole_file_and_syntax_errors_name_no_key() {
        let parse = |text: &str| {
            let e = toml::from_str::<Scene>(text).unwrap_err();
            place_read_error(Path::new("s.toml"), text, &e.into()).to_string()
        };
        assert_eq!(
            parse("[film]\nwidth = 1\nheight = 2\n[lens]\n"),
            "s.toml:4:2: unknown field `lens`, expected `film`"
        );
        assert_eq!(
            parse("[film]\nwidth = 1\n"),
            "s.toml:1:1: film: missing field `height`"
        );
        assert_eq!(
            parse("[camera]\n"),
            "s.toml:1:2: unknown field `camera`, expected `film`"
        );
        assert_eq!(parse("# no film\n"), "s.toml:1:1: missing field `film`");
        assert_eq!(
            parse("[film]\nwidth = 1\nheigth = 2\n"),
            "s.toml:3:1: film: unknown field `heigth`, expected `width` or `height`"
        );
        assert_eq!(
            parse("[film]\nwidth = -1\nheight = 2\n"),
            "s.toml:2:9: film.width: invalid value: integer `-1`, expected u32"
        );
        assert!(parse("[film\n").starts_with("s.toml:1:6: "));
    }

    #[test]
    fn a_description_error_names_its_item_key_and_type() {
        let e = error(KeyPath::item("shapes", 1), Some("material"));
        assert_eq!(e.to_string(), "shapes[1].material (sphere): broken");
        let e = DescriptionError::of_table_key("film", "width", "too wide".into());
        assert_eq!(e.to_string(), "film.width: too wide");
        let e = DescriptionError::new(
            KeyPath::table("materials").key("my glass"),
            None,
            "x".into(),
        );
        assert_eq!(e.to_string(), "materials.\"my glass\": x");
    }

    #[test]
    fn a_key_of_the_second_shape_is_found_at_its_line_and_column() {
        let e =
            error(KeyPath::item("shapes", 1), Some("material")).locate(Path::new("s.toml"), TEXT);
        assert_eq!(
            e.to_string(),
            "s.toml:12:12: shapes[1].material (sphere): broken"
        );
    }

    #[test]
    fn a_named_table_is_found_and_a_missing_item_falls_back_to_the_start() {
        let red = KeyPath::table("materials").key("red");
        let e = error(red, None).locate(Path::new("s.toml"), TEXT);
        assert!(e.to_string().starts_with("s.toml:4:"), "{e}");
        let e = error(KeyPath::item("shapes", 7), None).locate(Path::new("s.toml"), TEXT);
        assert_eq!(e.to_string(), "s.toml:1:1: shapes[7] (sphere): broken");
    }
}
