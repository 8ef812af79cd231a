//! Atomic file output with errors that say what went wrong in words a user can act on.

use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The folder that should hold the file does not exist.
    #[error("cannot write {path}: the folder {folder} does not exist")]
    MissingFolder {
        /// The file that was to be written.
        path: PathBuf,
        /// Its missing folder.
        folder: PathBuf,
    },
    /// Something that is not a folder stands where the file's folder should be.
    #[error("cannot write {path}: {folder} is a file, not a folder")]
    NotAFolder {
        /// The file that was to be written.
        path: PathBuf,
        /// The file in the way.
        folder: PathBuf,
    },
    /// The path names a folder.
    #[error("cannot write {path}: it is a folder; name a file inside it")]
    IsAFolder {
        /// The folder named.
        path: PathBuf,
    },
    /// The file's extension names no format this writer knows.
    #[error("cannot write {path}: unknown extension (expected {expected})")]
    UnknownFormat {
        /// The file that was to be written.
        path: PathBuf,
        /// The extensions that are understood.
        expected: &'static str,
    },
    /// The operating system refused.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file that was to be written.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The encoder (PNG, EXR, SVG) failed.
    #[error("cannot encode {path}: {message}")]
    Encode {
        /// The file that was to be written.
        path: PathBuf,
        /// What the encoder said.
        message: String,
    },
}

/// The folder that holds `path`, checked to be one: `.` for a bare file name.
///
/// # Errors
/// [`OutputError::IsAFolder`] when `path` itself is a folder, [`OutputError::NotAFolder`] when a
/// file stands where the folder or one of its parents should be, [`OutputError::MissingFolder`]
/// when the folder does not exist.
fn folder_of(path: &Path) -> Result<PathBuf, OutputError> {
    if path.is_dir() {
        return Err(OutputError::IsAFolder {
            path: path.to_path_buf(),
        });
    }
    let folder = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    if folder.is_dir() {
        return Ok(folder);
    }
    // The nearest ancestor that exists tells a missing folder from a file in the way.
    match folder
        .ancestors()
        .find(|a| a.exists() && !a.as_os_str().is_empty())
    {
        Some(existing) if !existing.is_dir() => Err(OutputError::NotAFolder {
            path: path.to_path_buf(),
            folder: existing.to_path_buf(),
        }),
        _ => Err(OutputError::MissingFolder {
            path: path.to_path_buf(),
            folder,
        }),
    }
}

/// A new temporary file beside `path`, in its folder `folder`, removed when dropped.
fn temporary_beside(path: &Path, folder: &Path) -> Result<tempfile::NamedTempFile, OutputError> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".drt-").suffix(".part");
    // A temporary file is private (0600); the finished one is an ordinary, readable output.
    #[cfg(unix)]
    builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o644));
    builder
        .tempfile_in(folder)
        .map_err(|source| OutputError::Io {
            path: path.to_path_buf(),
            source,
        })
}

/// Checks that `path` can be written, before the work that produces it: its folder exists, is a
/// folder and takes new files (a temporary file is created there and removed), and `path` is not
/// itself a folder.
///
/// # Errors
/// As [`write_atomically`] would fail before writing.
pub fn check_writable(path: &Path) -> Result<(), OutputError> {
    let folder = folder_of(path)?;
    temporary_beside(path, &folder).map(drop)
}

/// Writes `path` by handing `write` a buffered writer on a temporary file in the same folder, then
/// renaming it over `path`. On any error the temporary file is removed and `path` is untouched.
///
/// # Errors
/// [`OutputError::MissingFolder`] when the folder does not exist, [`OutputError::NotAFolder`] or
/// [`OutputError::IsAFolder`] when a file or folder is in the way, [`OutputError::Io`] when it
/// cannot be written, or the error `write` returns.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> Result<(), OutputError>,
) -> Result<(), OutputError> {
    let folder = folder_of(path)?;
    let io = |source| OutputError::Io {
        path: path.to_path_buf(),
        source,
    };
    let temp = temporary_beside(path, &folder)?;
    {
        let mut writer = BufWriter::new(temp.as_file());
        write(&mut writer)?;
        writer.flush().map_err(io)?;
    }
    temp.persist(path).map_err(|e| io(e.error))?;
    Ok(())
}

/// Writes `text` to `path` atomically.
///
/// # Errors
/// As [`write_atomically`].
pub fn write_text(path: &Path, text: &str) -> Result<(), OutputError> {
    write_atomically(path, |w| {
        w.write_all(text.as_bytes())
            .map_err(|source| OutputError::Io {
                path: path.to_path_buf(),
                source,
            })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_the_whole_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        write_text(&path, "hello").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "hello");
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let mode = std::fs::metadata(&path).unwrap().permissions().mode();
            assert_eq!(mode & 0o044, 0o044, "outputs are readable by all: {mode:o}");
        }
    }

    #[test]
    fn missing_folder_is_a_clear_error() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("missing").join("a.txt");
        let err = write_atomically(&path, |_| Ok(())).unwrap_err();
        assert!(matches!(err, OutputError::MissingFolder { .. }));
        assert!(err.to_string().contains("does not exist"), "{err}");
    }

    #[test]
    fn a_failed_write_leaves_nothing_behind() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("a.txt");
        std::fs::write(&path, "old").unwrap();
        let err = write_atomically(&path, |w| {
            let _ = w.write_all(b"half");
            Err(OutputError::Encode {
                path: PathBuf::new(),
                message: "boom".into(),
            })
        });
        assert!(err.is_err());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 1);
    }
}
