//! Reading the text files a user writes (scene files, OBJ meshes): a byte that is not UTF-8 is
//! reported at its line and column, not as a bare "stream did not contain valid UTF-8".

use std::path::{Path, PathBuf};

/// Why a text file could not be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextError {
    /// The file could not be read at all.
    #[error("cannot read {}: {message}", path.display())]
    Unreadable {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        message: String,
    },
    /// The file is not UTF-8.
    #[error("{}:{line}:{column}: the byte {byte:#04x} is not valid UTF-8 (the file must be UTF-8 text)", path.display())]
    NotUtf8 {
        /// The file.
        path: PathBuf,
        /// The line of the first bad byte, from 1.
        line: usize,
        /// Its column, from 1, in characters.
        column: usize,
        /// The byte.
        byte: u8,
    },
}

/// The contents of the text file at `path`.
///
/// # Errors
/// [`TextError::Unreadable`] when it cannot be read, [`TextError::NotUtf8`] at the line and
/// column of its first byte that is not UTF-8.
pub fn read_text(path: &Path) -> Result<String, TextError> {
    let bytes = std::fs::read(path).map_err(|e| TextError::Unreadable {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    String::from_utf8(bytes).map_err(|e| {
        let bytes = e.as_bytes();
        let valid = e.utf8_error().valid_up_to();
        // The prefix is valid UTF-8 by the error's own account.
        let before = String::from_utf8_lossy(&bytes[..valid]);
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        TextError::NotUtf8 {
            path: path.to_path_buf(),
            line,
            column: before[line_start..].chars().count() + 1,
            byte: bytes[valid],
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bad_byte_is_reported_at_its_line_and_column() {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let path = dir.path().join("scene.toml");
        std::fs::write(&path, b"[film]\nname = \"\xce\xbe\xff\"\n").expect("written");
        let e = read_text(&path).unwrap_err();
        assert!(
            matches!(
                e,
                TextError::NotUtf8 {
                    line: 2,
                    column: 10,
                    byte: 0xff,
                    ..
                }
            ),
            "{e:?}"
        );
        assert!(
            e.to_string()
                .ends_with(":2:10: the byte 0xff is not valid UTF-8 (the file must be UTF-8 text)"),
            "{e}"
        );
        std::fs::write(&path, "ξ = 1\n").expect("written");
        assert_eq!(read_text(&path), Ok("ξ = 1\n".to_owned()));
    }

    #[test]
    fn a_missing_file_is_unreadable() {
        let e = read_text(Path::new("no/such/file.obj")).unwrap_err();
        assert!(matches!(e, TextError::Unreadable { .. }), "{e:?}");
    }
}
