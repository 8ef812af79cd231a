//! The stub of a solution region: its hint as a `// TODO:` comment and a `todo!` that compiles
//! wherever the region's code produced the function's value.

use super::Region;

/// Which regions of a text a stub replaces.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Selection {
    /// Every region of the text.
    All,
    /// The region at this 0-based index of the parsed list, and no other.
    One(usize),
}

/// `text` with the selected `regions` (as parsed from that very text) replaced by their stubs;
/// every other line, and every line ending, is kept.
///
/// An index past the end of `regions` in [`Selection::One`] selects nothing.
#[must_use]
pub fn stub(text: &str, regions: &[Region], selection: Selection) -> String {
    let chosen: Vec<&Region> = match selection {
        Selection::All => regions.iter().collect(),
        Selection::One(index) => regions.get(index).into_iter().collect(),
    };
    let mut out = String::with_capacity(text.len());
    for (index, raw) in text.split_inclusive('\n').enumerate() {
        let number = index + 1;
        match chosen
            .iter()
            .find(|r| (r.open_line..=r.end_line).contains(&number))
        {
            Some(region) if region.open_line == number => {
                let eol = if raw.ends_with("\r\n") { "\r\n" } else { "\n" };
                push_stub(&mut out, region, eol);
            }
            Some(_) => {}
            None => out.push_str(raw),
        }
    }
    out
}

/// The 1-based line at which each region's stub starts once every region of the text is
/// stubbed: the opening line, moved up by what the stubs of earlier regions saved.
#[must_use]
pub fn stub_lines(regions: &[Region]) -> Vec<usize> {
    let mut saved = 0;
    regions
        .iter()
        .map(|r| {
            let line = r.open_line - saved;
            saved += (r.end_line - r.open_line + 1) - (r.hint.len() + 1);
            line
        })
        .collect()
}

/// Appends the stub of `region`: the hint as a `// TODO:` comment, then `todo!`.
fn push_stub(out: &mut String, region: &Region, eol: &str) {
    let indent = &region.indent;
    for (k, line) in region.hint.iter().enumerate() {
        let label = if k == 0 { " TODO:" } else { "" };
        let sep = if k == 0 || !line.is_empty() { " " } else { "" };
        out.push_str(&format!("{indent}//{label}{sep}{line}{eol}"));
    }
    let message = todo_message(&region.hint[0]);
    out.push_str(&format!("{indent}todo!(\"{message}\"){eol}"));
}

/// `hint` as the contents of a string literal that is also a format string: backslashes and
/// quotes escaped, braces doubled.
fn todo_message(hint: &str) -> String {
    let mut message = String::with_capacity(hint.len());
    for c in hint.chars() {
        match c {
            '\\' => message.push_str("\\\\"),
            '"' => message.push_str("\\\""),
            '{' => message.push_str("{{"),
            '}' => message.push_str("}}"),
            c => message.push(c),
        }
    }
    message
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use super::*;
    use crate::assignment::markers::{TRIANGLE, parse_regions};

    fn parse(text: &str) -> Vec<Region> {
        parse_regions(Path::new("src/x.rs"), text).unwrap()
    }

    #[test]
    fn stubbing_all_regions_gives_todo_with_escaped_hint() {
        let regions = parse(TRIANGLE);
        let expected = "\
/// Samples a triangle.
pub fn sample_triangle(p0: Vec2, p1: Vec2, p2: Vec2, u: Vec2) -> Vec2 {
    // TODO: fold (ξ1, ξ2) back when ξ1 + ξ2 > 1 (use 1 − ξ1, 1 − ξ2),
    // then evaluate p(u, v) = (1 − u − v)·p0 + u·p1 + v·p2.
    todo!(\"fold (ξ1, ξ2) back when ξ1 + ξ2 > 1 (use 1 − ξ1, 1 − ξ2),\")
}

impl Disc {
    /// The area.
    #[must_use]
    pub fn area(&self) -> f32 {
        // TODO: π r² with \"std::f32::consts::PI\"; {r} is a \\field
        todo!(\"π r² with \\\"std::f32::consts::PI\\\"; {{r}} is a \\\\field\")
    }
}
";
        assert_eq!(stub(TRIANGLE, &regions, Selection::All), expected);
    }

    #[test]
    fn stub_lines_are_where_the_stubs_start_in_the_stubbed_text() {
        let regions = parse(TRIANGLE);
        let stubbed = stub(TRIANGLE, &regions, Selection::All);
        let lines = stub_lines(&regions);
        assert_eq!(lines, vec![3, 12]);
        for line in lines {
            let text = stubbed.lines().nth(line - 1).unwrap();
            assert!(text.trim_start().starts_with("// TODO: "), "{text}");
        }
    }

    #[test]
    fn stubbing_one_region_keeps_the_other_solution() {
        let regions = parse(TRIANGLE);
        let one = stub(TRIANGLE, &regions, Selection::One(1));
        assert!(one.contains("(1.0 - u - v) * p0 + u * p1 + v * p2\n    // END SOLUTION\n"));
        assert!(!one.contains("std::f32::consts::PI * self.r"));
        assert_eq!(one.matches("todo!(").count(), 1);
        assert_eq!(stub(TRIANGLE, &regions, Selection::One(2)), TRIANGLE);
    }

    #[test]
    fn stub_keeps_crlf_line_endings() {
        let text =
            "fn f() -> u8 {\r\n    // SOLUTION: one\r\n    1\r\n    // END SOLUTION\r\n}\r\n";
        let regions = parse(text);
        assert_eq!(
            stub(text, &regions, Selection::All),
            "fn f() -> u8 {\r\n    // TODO: one\r\n    todo!(\"one\")\r\n}\r\n"
        );
    }
}
