//! Which tests each solution region covers: the tests that fail when that region alone is a
//! stub, measured by `drt assignment --check` and kept beside the chapter in `regions.toml`. A
//! hand-out carries them, so that `drt assignment status` can say which of a student's functions
//! pass their tests; `--check` refuses a kept list that its measurement no longer matches.

use std::path::Path;

use anyhow::Context;
use serde::{Deserialize, Serialize};

use super::workspace::Chapter;

/// The file, in a chapter's folder, that keeps its regions' tests.
pub const COVERAGE_FILE: &str = "regions.toml";

/// The tests of every region of one chapter, in the order of its files and regions.
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Coverage {
    /// One entry per region.
    pub regions: Vec<RegionTests>,
}

/// The tests that fail when one region alone is a stub.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RegionTests {
    /// The function whose body the region is.
    pub function: String,
    /// Its file, relative to the workspace.
    pub file: String,
    /// The failing tests' names, sorted.
    pub tests: Vec<String>,
}

impl Coverage {
    /// The kept coverage of `chapter` in the workspace at `root`, if it has one.
    ///
    /// # Errors
    /// When the file exists but cannot be read.
    pub fn kept(root: &Path, chapter: &Chapter) -> anyhow::Result<Option<Self>> {
        let path = root.join(&chapter.folder).join(COVERAGE_FILE);
        if !path.is_file() {
            return Ok(None);
        }
        let text = std::fs::read_to_string(&path)
            .with_context(|| format!("cannot read {}", path.display()))?;
        toml::from_str(&text)
            .map(Some)
            .with_context(|| format!("cannot read {}", path.display()))
    }

    /// The file's text.
    ///
    /// # Errors
    /// Never in practice: every field is a string.
    pub fn to_toml(&self, chapter: &Chapter) -> anyhow::Result<String> {
        let body = toml::to_string(self).context("cannot write the regions' tests")?;
        Ok(format!(
            "# The tests that fail when each solution region of chapter {} alone is a stub, as \
             `drt assignment --chapter {} --check --update` measured them; `--check` refuses \
             this file when they change.\n{body}",
            chapter.number, chapter.number
        ))
    }

    /// The tests of `function` in `file`, if kept.
    #[must_use]
    pub fn tests_of(&self, function: &str, file: &str) -> Option<&[String]> {
        self.regions
            .iter()
            .find(|r| r.function == function && r.file == file)
            .map(|r| r.tests.as_slice())
    }
}

/// The names of the tests that failed in `output`, the text of a `cargo test` run, sorted and
/// each once: from the list each test binary ends with (`failures:`, then a name a line), which
/// names every failed test, also one whose message went elsewhere (a panic on a worker thread is
/// printed under the test that started the thread pool) and so has no section of its own.
#[must_use]
pub fn failed_tests(output: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut in_list = false;
    for line in output.lines() {
        if line == "failures:" {
            in_list = true;
            continue;
        }
        if in_list {
            match line.strip_prefix("    ") {
                Some(name) if !name.is_empty() && !name.contains(char::is_whitespace) => {
                    names.push(name.to_owned());
                }
                // The blank line after the first `failures:`, before the messages.
                None if line.is_empty() && names.is_empty() => {}
                _ => in_list = false,
            }
        }
    }
    names.sort();
    names.dedup();
    names
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn failed_tests_are_read_from_the_list_each_binary_ends_with() {
        // `c::three` failed with its message printed under another test: no section of its own.
        let output = "failures:\n\n---- b::two stdout ----\npanicked\n\n---- a::one stdout ----\n\
                      \nfailures:\n    a::one\n    b::two\n    c::three\n\ntest result: FAILED. 0 \
                      passed; 3 failed\n";
        assert_eq!(failed_tests(output), ["a::one", "b::two", "c::three"]);
        assert!(failed_tests("test result: ok. 3 passed").is_empty());
    }
}
