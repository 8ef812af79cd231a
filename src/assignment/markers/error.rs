//! What can be wrong with the markers of a source text, located by file and line.

use std::fmt;
use std::path::PathBuf;

use super::{CLOSE, DETAIL, OPEN};

/// What is wrong with the markers at one line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Problem {
    /// An opening marker has no closing marker.
    Unclosed,
    /// An opening marker stands inside the region opened at the given line.
    Nested {
        /// The line of the region that is still open.
        outer: usize,
    },
    /// A closing marker has no opening marker.
    EndWithoutOpening,
    /// The closing marker's indentation differs from its opening marker's.
    IndentMismatch {
        /// The line of the opening marker.
        open_line: usize,
    },
    /// The opening marker has no hint text.
    EmptyHint,
    /// No code stands between the hint and the closing marker.
    EmptyRegion,
    /// The closing marker is not followed by the function's closing brace.
    NotFunctionTail,
    /// No function precedes the opening marker.
    NoFunction,
    /// The region is in a `const fn`.
    ConstFn,
    /// The region's function returns `impl Trait`, for which `todo!()` has no type.
    ImplTraitReturn,
    /// An mdBook anchor line stands inside the region, so the stub would delete it.
    AnchorInside,
    /// The line looks like a marker but is not one of the two forms.
    Malformed,
    /// A second `DETAIL:` line in one hint.
    DetailTwice,
    /// A `DETAIL:` line without text.
    EmptyDetail,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Unclosed => write!(f, "the solution region opened here has no `{CLOSE}`"),
            Self::Nested { outer } => write!(
                f,
                "a solution region opens inside the one opened at line {outer}; regions do not nest"
            ),
            Self::EndWithoutOpening => write!(f, "`{CLOSE}` without an opening `{OPEN}` line"),
            Self::IndentMismatch { open_line } => write!(
                f,
                "`{CLOSE}` is not at the indentation of its `{OPEN}` line {open_line}"
            ),
            Self::EmptyHint => write!(
                f,
                "`{OPEN}` has an empty hint; the hint is what students read"
            ),
            Self::EmptyRegion => write!(f, "the solution region holds no code before `{CLOSE}`"),
            Self::NotFunctionTail => write!(
                f,
                "`{CLOSE}` must be followed by the closing brace of its function: a region is the \
                 whole tail of a function body"
            ),
            Self::NoFunction => write!(f, "the solution region is not inside a function"),
            Self::ConstFn => write!(f, "a solution region cannot stand in a `const fn`"),
            Self::ImplTraitReturn => write!(
                f,
                "a solution region cannot end a function that returns `impl Trait`: its stub \
                 `todo!()` would give the function no type to return"
            ),
            Self::AnchorInside => write!(
                f,
                "an mdBook anchor line inside a solution region would vanish from the stub"
            ),
            Self::Malformed => write!(
                f,
                "this looks like a solution marker but is neither `{OPEN} <hint>` nor `{CLOSE}`"
            ),
            Self::DetailTwice => write!(
                f,
                "a second `{DETAIL}` line; the detailed hint starts once and runs to the code"
            ),
            Self::EmptyDetail => write!(
                f,
                "`{DETAIL}` has no text; the detailed hint starts on its line"
            ),
        }
    }
}

/// A marker problem, located by file and 1-based line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MarkerError {
    /// The file, as the caller named it.
    pub file: PathBuf,
    /// The 1-based line of the problem.
    pub line: usize,
    /// What is wrong.
    pub problem: Problem,
}

impl fmt::Display for MarkerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}: {}", self.file.display(), self.line, self.problem)
    }
}

impl std::error::Error for MarkerError {}
