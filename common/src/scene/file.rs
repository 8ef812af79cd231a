//! Reading a TOML file into a chapter's scene type.

use std::path::{Path, PathBuf};

use clap::ValueEnum;
use serde::de::DeserializeOwned;
use serde::{Deserialize, Deserializer};

use crate::input::{TextError, read_text};

/// Why a scene file could not be read: the file, and where in it, and what was expected.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum SceneFileError {
    /// The file could not be read at all.
    #[error("cannot read {path}: {message}")]
    Unreadable {
        /// The scene file.
        path: PathBuf,
        /// What the operating system said.
        message: String,
    },
    /// The text is not valid TOML, or does not fit the scene type.
    #[error("{path}:{line}:{column}: {message}")]
    Invalid {
        /// The scene file.
        path: PathBuf,
        /// The line of the offending text, from 1.
        line: usize,
        /// The column of the offending text, from 1 (in characters).
        column: usize,
        /// What was wrong and what was expected.
        message: String,
    },
}

impl From<TextError> for SceneFileError {
    fn from(error: TextError) -> Self {
        match error {
            TextError::Unreadable { path, message } => Self::Unreadable { path, message },
            TextError::NotUtf8 {
                path,
                line,
                column,
                byte,
            } => Self::Invalid {
                path,
                line,
                column,
                message: format!(
                    "the byte {byte:#04x} is not valid UTF-8 (the file must be UTF-8 text)"
                ),
            },
        }
    }
}

/// The line and column (both from 1, the column in characters) of byte `offset` in `text`.
pub(crate) fn line_and_column(text: &str, offset: usize) -> (usize, usize) {
    let before = text.get(..offset.min(text.len())).unwrap_or(text);
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[line_start..].chars().count() + 1)
}

/// Parses `text`, the contents of `path`, as a `T`.
///
/// # Errors
/// [`SceneFileError::Invalid`] with the line and column of the offending text.
pub fn parse_toml<T: DeserializeOwned>(path: &Path, text: &str) -> Result<T, SceneFileError> {
    toml::from_str(text).map_err(|e| invalid(path, text, &e, None))
}

/// `error`, met while reading `text` (the contents of `path`), at the line and column where its
/// span starts, its message after `heading` (`film.width`) when there is one.
pub(crate) fn invalid(
    path: &Path,
    text: &str,
    error: &toml::de::Error,
    heading: Option<String>,
) -> SceneFileError {
    invalid_at(path, text, error.span(), error.message().trim(), heading)
}

/// The error `message` about the text at `span` of `text` (the contents of `path`), at the line
/// and column where the span starts (1:1 without one), after `heading` when there is one.
pub(crate) fn invalid_at(
    path: &Path,
    text: &str,
    span: Option<std::ops::Range<usize>>,
    message: &str,
    heading: Option<String>,
) -> SceneFileError {
    let (line, column) = span
        .clone()
        .map_or((1, 1), |s| line_and_column(text, s.start));
    let mut message = message.to_owned();
    // toml says only "duplicate key": name it, as the text at the error's span.
    if message == "duplicate key"
        && let Some(key) = span.and_then(|s| text.get(s)).map(str::trim)
    {
        message = format!("duplicate key `{key}`: a key or table may be given only once");
    }
    if let Some(heading) = heading {
        message = format!("{heading}: {message}");
    }
    SceneFileError::Invalid {
        path: path.to_path_buf(),
        line,
        column,
        message,
    }
}

/// Reads and parses the scene file at `path` as a `T`.
///
/// # Errors
/// [`SceneFileError::Unreadable`] when the file cannot be read, [`SceneFileError::Invalid`]
/// when it is not UTF-8 (at the first bad byte) or its contents do not parse.
pub fn load_toml<T: DeserializeOwned>(path: &Path) -> Result<T, SceneFileError> {
    let text = read_text(path)?;
    parse_toml(path, &text)
}

/// A [`ValueEnum`] read from its command-line name, with the names it could have been: a scene
/// file names patterns, filters and samplers as the command line does ([`Keys::optional_by_name`](crate::scene::Keys::optional_by_name)).
///
/// # Errors
/// A message naming the unknown name and every known one.
pub fn by_name<'de, D: Deserializer<'de>, T: ValueEnum>(deserializer: D) -> Result<T, D::Error> {
    let name = String::deserialize(deserializer)?;
    T::from_str(&name, false).map_err(|_| {
        let names: Vec<String> = T::value_variants()
            .iter()
            .filter_map(|v| v.to_possible_value().map(|p| format!("`{}`", p.get_name())))
            .collect();
        serde::de::Error::custom(format!(
            "unknown name `{name}`, expected one of {}",
            names.join(", ")
        ))
    })
}

/// `file` as named inside the scene file `scene`: relative paths are relative to the folder
/// that holds the scene file, not to the current folder.
#[must_use]
pub fn relative_to(scene: &Path, file: &Path) -> PathBuf {
    if file.is_absolute() {
        return file.to_path_buf();
    }
    scene.parent().unwrap_or(Path::new("")).join(file)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Film {
        width: u32,
        height: u32,
    }

    #[derive(Debug, Deserialize, PartialEq)]
    #[serde(deny_unknown_fields)]
    struct Scene {
        film: Film,
    }

    fn error(text: &str) -> SceneFileError {
        parse_toml::<Scene>(Path::new("scene.toml"), text).unwrap_err()
    }

    #[test]
    fn a_valid_file_parses() {
        let scene: Scene =
            parse_toml(Path::new("s.toml"), "[film]\nwidth = 4\nheight = 2\n").unwrap();
        assert_eq!(
            scene.film,
            Film {
                width: 4,
                height: 2
            }
        );
    }

    #[test]
    fn an_unknown_key_is_an_error_at_its_line_and_column() {
        let e = error("[film]\nwidth = 4\n  heigth = 2\n");
        let SceneFileError::Invalid {
            line,
            column,
            message,
            ..
        } = &e
        else {
            panic!("{e}");
        };
        assert_eq!((*line, *column), (3, 3), "{e}");
        assert!(message.contains("heigth"), "{e}");
        assert!(e.to_string().starts_with("scene.toml:3:3: "), "{e}");
    }

    #[test]
    fn a_wrong_type_names_what_was_expected() {
        let e = error("[film]\nwidth = \"wide\"\nheight = 2\n");
        assert!(e.to_string().starts_with("scene.toml:2:9: "), "{e}");
        assert!(e.to_string().contains("expected u32"), "{e}");
    }

    #[test]
    fn broken_syntax_and_missing_keys_are_errors() {
        assert!(
            error("[film\nwidth = 4\n")
                .to_string()
                .starts_with("scene.toml:1:")
        );
        assert!(error("[film]\nwidth = 4\n").to_string().contains("height"));
    }

    #[test]
    fn a_duplicate_key_or_table_is_named() {
        let e = error("[film]\nwidth = 4\nwidth = 5\nheight = 2\n");
        assert_eq!(
            e.to_string(),
            "scene.toml:3:1: duplicate key `width`: a key or table may be given only once"
        );
        let e = error("[film]\nwidth = 4\nheight = 2\n[film]\n");
        assert!(e.to_string().contains("duplicate key `film`"), "{e}");
    }

    #[test]
    fn a_missing_file_is_an_error_naming_it() {
        let e = load_toml::<Scene>(Path::new("no/such/scene.toml")).unwrap_err();
        assert!(matches!(e, SceneFileError::Unreadable { .. }));
        assert!(e.to_string().contains("no/such/scene.toml"), "{e}");
    }

    #[test]
    fn paths_are_relative_to_the_scene_file() {
        let scene = Path::new("chapters/03/scenes/edge.toml");
        assert_eq!(
            relative_to(scene, Path::new("meshes/bunny.obj")),
            Path::new("chapters/03/scenes/meshes/bunny.obj")
        );
        assert_eq!(
            relative_to(Path::new("edge.toml"), Path::new("a.obj")),
            Path::new("a.obj")
        );
    }

    #[test]
    fn columns_count_characters_not_bytes() {
        assert_eq!(line_and_column("ξ = 1\nab", 8), (2, 2));
        assert_eq!(line_and_column("ξξ", 2), (1, 2));
    }
}
