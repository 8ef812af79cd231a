//! Solution regions: the marked tail of a function body that a student copy replaces by a stub.
//!
//! A region opens with `// SOLUTION: <hint>`, may continue its hint on the plain `//` comment
//! lines right after, and closes with `// END SOLUTION` at the same indentation, on the line
//! before the function's closing brace. The hint is short: the idea, the lecture's formula, the
//! pitfall the tests check. A `// DETAIL: <text>` line among the hint's lines starts the detailed
//! hint, which runs to the end of the comment: a student's copy shows it only when the instructor
//! asks (`--hints detailed`). The stub keeps the hint as a `// TODO:` comment and ends the body
//! with `todo!("<first hint line>")`, so it compiles with the signature alone. The
//! marker style follows the assignments of the Dartmouth teaching renderer darts, reduced to one
//! form, and the exercise checks of rustlings.

mod error;
mod stub;

use std::path::Path;

pub use self::error::{MarkerError, Problem};
pub use self::stub::{Hints, STUB_SWITCH, stub, stub_lines, switch_all, switch_value, switchable};

/// The opening marker, followed by the first hint line.
const OPEN: &str = "// SOLUTION:";
/// The closing marker, alone on its line.
const CLOSE: &str = "// END SOLUTION";
/// The label of the hint line that starts the detailed hint.
const DETAIL: &str = "DETAIL:";

/// One solution region of a source text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Region {
    /// The 1-based line of the `// SOLUTION:` marker.
    pub open_line: usize,
    /// The 1-based line of the `// END SOLUTION` marker.
    pub end_line: usize,
    /// The whitespace before both markers: the indentation of the function body.
    pub indent: String,
    /// The short hint, one entry per comment line, without the comment slashes and the label.
    pub hint: Vec<String>,
    /// The detailed hint, after the `DETAIL:` label, one entry per comment line; empty when the
    /// region has none.
    pub detail: Vec<String>,
    /// The name of the function whose body the region ends.
    pub function: String,
}

/// What one line of source is, as far as markers go.
enum Line<'a> {
    Open(&'a str),
    Close,
    Malformed,
    Other,
}

fn classify(code: &str) -> Line<'_> {
    if let Some(hint) = code.strip_prefix(OPEN) {
        return Line::Open(hint.trim());
    }
    if code == CLOSE {
        return Line::Close;
    }
    let Some(body) = code.strip_prefix("//").map(str::trim_start) else {
        return Line::Other;
    };
    let first_word = body.split([' ', ':']).next().unwrap_or_default();
    if first_word == "SOLUTION" || body.starts_with("END SOLUTION") {
        Line::Malformed
    } else {
        Line::Other
    }
}

/// The text of a plain `//` comment (not `///` nor `//!`), or `None` for any other line.
fn plain_comment(code: &str) -> Option<&str> {
    let body = code.strip_prefix("//")?;
    (!body.starts_with('/') && !body.starts_with('!')).then(|| body.trim())
}

/// The leading whitespace of `line` and the rest, without trailing whitespace.
fn split_indent(line: &str) -> (&str, &str) {
    let code = line.trim_start();
    (&line[..line.len() - code.len()], code.trim_end())
}

/// The function named on `line`, with whether it is a `const fn`; `None` when no `fn` is there.
fn function_on(line: &str) -> Option<(&str, bool)> {
    let code = line.trim_start();
    if code.starts_with("//") {
        return None;
    }
    code.match_indices("fn ").find_map(|(at, _)| {
        let before = &code[..at];
        if !(before.is_empty() || before.ends_with(char::is_whitespace)) {
            return None;
        }
        let rest = code[at + 3..].trim_start();
        let end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        (end > 0).then(|| {
            (
                &rest[..end],
                before.split_whitespace().any(|w| w == "const"),
            )
        })
    })
}

/// Whether the function whose text starts `signature` returns `impl Trait`: the text after the
/// parameter list, with nested parentheses skipped, starts with `-> impl`.
fn returns_impl_trait(signature: &str) -> bool {
    let Some(start) = signature.find('(') else {
        return false;
    };
    let mut depth = 0_usize;
    for (at, c) in signature[start..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if depth == 0 {
            let rest = signature[start + at + 1..].trim_start();
            return rest
                .strip_prefix("->")
                .is_some_and(|r| r.trim_start().starts_with("impl "));
        }
    }
    false
}

/// A region whose opening marker has been read.
struct Open {
    line: usize,
    indent: String,
    hint: Vec<String>,
    detail: Vec<String>,
    in_hint: bool,
    code_lines: usize,
}

/// Parses the solution regions of `text`, in order; `file` only names the text in errors.
///
/// # Errors
/// The first marker problem, with its file and line: an unclosed or nested region, a closing
/// marker without opening or at another indentation, an empty hint or body, a region that does
/// not end its function body, a region in a `const fn` or in a function returning
/// `impl Trait`, an anchor inside a region, or a malformed marker.
pub fn parse_regions(file: &Path, text: &str) -> Result<Vec<Region>, MarkerError> {
    let error = |line, problem| MarkerError {
        file: file.to_path_buf(),
        line,
        problem,
    };
    let lines: Vec<&str> = text.lines().collect();
    let mut regions = Vec::new();
    let mut open: Option<Open> = None;
    for (index, raw) in lines.iter().enumerate() {
        let number = index + 1;
        let (indent, code) = split_indent(raw);
        match classify(code) {
            Line::Open(hint) => {
                if let Some(outer) = &open {
                    return Err(error(number, Problem::Nested { outer: outer.line }));
                }
                if hint.is_empty() {
                    return Err(error(number, Problem::EmptyHint));
                }
                open = Some(Open {
                    line: number,
                    indent: indent.to_owned(),
                    hint: vec![hint.to_owned()],
                    detail: Vec::new(),
                    in_hint: true,
                    code_lines: 0,
                });
            }
            Line::Close => {
                let Some(region) = open.take() else {
                    return Err(error(number, Problem::EndWithoutOpening));
                };
                let region = close(&lines, index, indent, region)
                    .map_err(|(line, problem)| error(line, problem))?;
                regions.push(region);
            }
            Line::Malformed => return Err(error(number, Problem::Malformed)),
            Line::Other => {
                let Some(region) = &mut open else { continue };
                if code.starts_with("// ANCHOR") {
                    return Err(error(number, Problem::AnchorInside));
                }
                match plain_comment(code) {
                    Some(text) if region.in_hint && indent == region.indent => {
                        if let Some(detail) = text.strip_prefix(DETAIL) {
                            let problem = if !region.detail.is_empty() {
                                Some(Problem::DetailTwice)
                            } else if detail.trim().is_empty() {
                                Some(Problem::EmptyDetail)
                            } else {
                                None
                            };
                            if let Some(problem) = problem {
                                return Err(error(number, problem));
                            }
                            region.detail.push(detail.trim().to_owned());
                        } else if region.detail.is_empty() {
                            region.hint.push(text.to_owned());
                        } else {
                            region.detail.push(text.to_owned());
                        }
                    }
                    _ => {
                        region.in_hint = false;
                        region.code_lines += usize::from(!code.is_empty());
                    }
                }
            }
        }
    }
    match open {
        Some(region) => Err(error(region.line, Problem::Unclosed)),
        None => Ok(regions),
    }
}

/// The region `open` that the marker on the 0-based line `index`, indented by `indent`, closes,
/// once it is checked; a problem comes with its 1-based line.
fn close(
    lines: &[&str],
    index: usize,
    indent: &str,
    open: Open,
) -> Result<Region, (usize, Problem)> {
    let number = index + 1;
    if indent != open.indent {
        return Err((
            number,
            Problem::IndentMismatch {
                open_line: open.line,
            },
        ));
    }
    if open.code_lines == 0 {
        return Err((number, Problem::EmptyRegion));
    }
    let closes_function = lines.get(index + 1).is_some_and(|next| {
        let (next_indent, next_code) = split_indent(next);
        next_code.starts_with('}') && next_indent.len() < indent.len()
    });
    if !closes_function {
        return Err((number, Problem::NotFunctionTail));
    }
    let before = &lines[..open.line - 1];
    let function = before
        .iter()
        .enumerate()
        .rev()
        .find_map(|(at, l)| function_on(l).map(|f| (at, f)));
    let Some((at, (function, is_const))) = function else {
        return Err((open.line, Problem::NoFunction));
    };
    if is_const {
        return Err((open.line, Problem::ConstFn));
    }
    if returns_impl_trait(&before[at..].join("\n")) {
        return Err((open.line, Problem::ImplTraitReturn));
    }
    Ok(Region {
        open_line: open.line,
        end_line: number,
        indent: open.indent,
        hint: open.hint,
        detail: open.detail,
        function: function.to_owned(),
    })
}

/// Two regions, one with a hint of two lines and one whose hint needs escaping. The first is not
/// the chapter's solution (a copy would hold it): it sorts (ξ1, ξ2) instead of folding them.
#[cfg(test)]
const TRIANGLE: &str = "\
/// Samples a triangle.
pub fn sample_triangle(p0: Vec2, p1: Vec2, p2: Vec2, u: Vec2) -> Vec2 {
    // SOLUTION: fold (ξ1, ξ2) back when ξ1 + ξ2 > 1 (use 1 − ξ1, 1 − ξ2),
    // then evaluate p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2.
    let (u, v) = if u.x < u.y { (u.x, u.y - u.x) } else { (u.y, u.x - u.y) };
    (1.0 - u - v) * p0 + u * p1 + v * p2
    // END SOLUTION
}

impl Disc {
    /// The area.
    #[must_use]
    pub fn area(&self) -> f32 {
        // SOLUTION: π r² with \"std::f32::consts::PI\"; {r} is a \\field
        std::f32::consts::PI * self.r * self.r
        // END SOLUTION
    }
}
";

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Vec<Region>, MarkerError> {
        parse_regions(Path::new("src/x.rs"), text)
    }

    fn problem(text: &str) -> (usize, Problem) {
        let e = parse(text).expect_err("the markers are wrong");
        (e.line, e.problem)
    }

    #[test]
    fn regions_are_found_with_lines_hint_indent_and_function() {
        let regions = parse(TRIANGLE).unwrap();
        assert_eq!(regions.len(), 2);
        assert_eq!(
            regions[0],
            Region {
                open_line: 3,
                end_line: 7,
                indent: "    ".into(),
                hint: vec![
                    "fold (ξ1, ξ2) back when ξ1 + ξ2 > 1 (use 1 − ξ1, 1 − ξ2),".into(),
                    "then evaluate p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2.".into(),
                ],
                detail: vec![],
                function: "sample_triangle".into(),
            }
        );
        assert_eq!((regions[1].open_line, regions[1].end_line), (14, 16));
        assert_eq!(regions[1].indent, "        ");
        assert_eq!(regions[1].function, "area");
    }

    #[test]
    fn hint_ends_at_the_first_code_line_and_body_comments_stay_code() {
        let text = "fn f() -> u8 {\n    // SOLUTION: a\n    // b\n    let x = 1;\n    // why\n    \
                    x\n    // END SOLUTION\n}\n";
        let regions = parse(text).unwrap();
        assert_eq!(regions[0].hint, vec!["a", "b"]);
    }

    #[test]
    fn a_detail_line_starts_the_detailed_hint_which_runs_to_the_code() {
        let text = "fn f() -> u8 {\n    // SOLUTION: a\n    // b\n    // DETAIL: c\n    // d\n    \
                    1\n    // END SOLUTION\n}\n";
        let regions = parse(text).unwrap();
        assert_eq!(regions[0].hint, vec!["a", "b"]);
        assert_eq!(regions[0].detail, vec!["c", "d"]);
    }

    #[test]
    fn a_second_or_empty_detail_line_is_an_error() {
        let twice = "fn f() -> u8 {\n    // SOLUTION: a\n    // DETAIL: c\n    // DETAIL: d\n    \
                     1\n    // END SOLUTION\n}\n";
        assert_eq!(problem(twice), (4, Problem::DetailTwice));
        let empty = "fn f() -> u8 {\n    // SOLUTION: a\n    // DETAIL:\n    1\n    \
                     // END SOLUTION\n}\n";
        assert_eq!(problem(empty), (3, Problem::EmptyDetail));
    }

    #[test]
    fn text_without_markers_has_no_regions() {
        let text = "/// SOLUTION: in a doc comment, words are fine\nfn f() {}\n// SOLUTIONS vary\n";
        assert_eq!(parse(text).unwrap(), vec![]);
    }

    #[test]
    fn unclosed_region_is_an_error_at_its_opening() {
        let text = "fn f() -> u8 {\n    // SOLUTION: one\n    1\n}\n";
        assert_eq!(problem(text), (2, Problem::Unclosed));
    }

    #[test]
    fn nested_region_is_an_error_naming_the_outer_one() {
        let text = "fn f() -> u8 {\n    // SOLUTION: a\n    // SOLUTION: b\n    1\n    \
                    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (3, Problem::Nested { outer: 2 }));
    }

    #[test]
    fn end_without_opening_is_an_error() {
        let text = "fn f() -> u8 {\n    1\n    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (3, Problem::EndWithoutOpening));
    }

    #[test]
    fn end_at_another_indentation_is_an_error() {
        let text = "fn f() -> u8 {\n    // SOLUTION: one\n    1\n  // END SOLUTION\n}\n";
        assert_eq!(problem(text), (4, Problem::IndentMismatch { open_line: 2 }));
    }

    #[test]
    fn empty_hint_is_an_error() {
        let text = "fn f() -> u8 {\n    // SOLUTION:   \n    1\n    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (2, Problem::EmptyHint));
    }

    #[test]
    fn region_without_code_is_an_error() {
        let text = "fn f() {\n    // SOLUTION: nothing\n    // more\n\n    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (5, Problem::EmptyRegion));
    }

    #[test]
    fn region_that_does_not_end_the_body_is_an_error() {
        let text = "fn f() -> u8 {\n    // SOLUTION: one\n    let x = 1;\n    // END SOLUTION\n    \
                    x\n}\n";
        assert_eq!(problem(text), (4, Problem::NotFunctionTail));
    }

    #[test]
    fn region_outside_a_function_is_an_error() {
        let text = "mod m {\n    // SOLUTION: one\n    const X: u8 = 1;\n    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (2, Problem::NoFunction));
    }

    #[test]
    fn region_in_const_fn_is_an_error() {
        let text =
            "pub const fn f() -> u8 {\n    // SOLUTION: one\n    1\n    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (2, Problem::ConstFn));
    }

    #[test]
    fn region_in_function_returning_impl_trait_is_an_error() {
        let text = "pub fn f(\n    g: impl Fn(u8) -> u8,\n) -> impl Iterator<Item = u8> {\n    \
                    // SOLUTION: one\n    std::iter::once(g(1))\n    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (4, Problem::ImplTraitReturn));
        let fine = "fn f(g: impl Fn(u8) -> u8) -> u8 {\n    // SOLUTION: one\n    g(1)\n    \
                    // END SOLUTION\n}\n";
        assert_eq!(parse(fine).unwrap().len(), 1);
    }

    #[test]
    fn anchor_inside_region_is_an_error() {
        let text = "fn f() -> u8 {\n    // SOLUTION: one\n    1\n    // ANCHOR_END: f\n    \
                    // END SOLUTION\n}\n";
        assert_eq!(problem(text), (4, Problem::AnchorInside));
    }

    #[test]
    fn malformed_markers_are_errors() {
        for bad in [
            "// SOLUTION one",
            "//SOLUTION: one",
            "// END SOLUTION.",
            "// END SOLUTION x",
        ] {
            let text = format!("fn f() -> u8 {{\n    {bad}\n    1\n}}\n");
            assert_eq!(problem(&text), (2, Problem::Malformed), "{bad}");
        }
    }

    #[test]
    fn error_message_names_file_line_and_problem() {
        let e = parse("fn f() {\n    // END SOLUTION\n}\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "src/x.rs:2: `// END SOLUTION` without an opening `// SOLUTION:` line"
        );
    }
}
