//! The stub of a solution region: its hint as a `// TODO:` comment and a `todo!` that compiles
//! wherever the region's code produced the function's value.

use super::Region;

/// Which hints a stub keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Hints {
    /// The short hint: the idea, the lecture's formula, the pitfall the tests check.
    #[default]
    Short,
    /// The short hint and the detailed one, which may all but give the solution.
    Detailed,
}

impl Hints {
    /// The lines of `region`'s hint that a stub shows: the short hint, then the detailed one
    /// (its first line labelled) if asked for.
    pub fn lines(self, region: &Region) -> Vec<String> {
        let mut lines = region.hint.clone();
        if self == Self::Detailed
            && let Some((first, rest)) = region.detail.split_first()
        {
            lines.push(format!("In detail: {first}"));
            lines.extend(rest.iter().cloned());
        }
        lines
    }
}

/// `text` with every one of `regions` (as parsed from that very text) replaced by its stub,
/// with `hints`; every other line, and every line ending, is kept.
#[must_use]
pub fn stub(text: &str, regions: &[Region], hints: Hints) -> String {
    let mut out = String::with_capacity(text.len());
    for (index, raw) in text.split_inclusive('\n').enumerate() {
        let number = index + 1;
        match regions
            .iter()
            .find(|r| (r.open_line..=r.end_line).contains(&number))
        {
            Some(region) if region.open_line == number => {
                let eol = if raw.ends_with("\r\n") { "\r\n" } else { "\n" };
                push_stub(&mut out, region, hints, eol);
            }
            Some(_) => {}
            None => out.push_str(raw),
        }
    }
    out
}

/// The environment variable that chooses, at run time, which regions of a [`switchable`] text
/// behave as their stubs: [`switch_value`] of one region's chapter and number, or
/// [`switch_all`] of a chapter.
pub const STUB_SWITCH: &str = "DRT_ASSIGNMENT_STUB";

/// The value of [`STUB_SWITCH`] that stubs region `number` (1-based) of the chapter `package`.
/// The chapter is part of it, so switchable chapters built together stub one region at a time.
#[must_use]
pub fn switch_value(package: &str, number: usize) -> String {
    format!("{package}:{number}")
}

/// The value of [`STUB_SWITCH`] that stubs every region of the chapter `package`, and none of
/// another chapter's: the chapter as the student's copy has it, on the solutions of the others.
#[must_use]
pub fn switch_all(package: &str) -> String {
    format!("{package}:all")
}

/// `text` with each of `regions` (as parsed from that very text) kept, and preceded by a switch
/// that ends the function with the region's stub when [`STUB_SWITCH`] holds
/// [`switch_value`] of `package` and the region's number (`first + i` for the `i`-th region)
/// or [`switch_all`] of `package`. With the variable unset, or naming another chapter or
/// region, every solution runs.
///
/// One build then runs the chapter's tests with all its regions, and then each alone, stubbed.
/// A stub replaces the tail of a function body and leaves its signature, so it behaves the same
/// as the switch.
#[must_use]
pub fn switchable(text: &str, regions: &[Region], package: &str, first: usize) -> String {
    let mut out = String::with_capacity(text.len() + regions.len() * 256);
    for (index, raw) in text.split_inclusive('\n').enumerate() {
        out.push_str(raw);
        let number = index + 1;
        if let Some((k, region)) = regions
            .iter()
            .enumerate()
            .find(|(_, r)| r.open_line == number)
        {
            let eol = if raw.ends_with("\r\n") { "\r\n" } else { "\n" };
            let message = todo_message(&region.hint[0]);
            // A cached flag: the switch costs one atomic load where the function runs hot.
            out.push_str(&format!(
                "{indent}if {{ static STUBBED: ::std::sync::OnceLock<bool> = \
                 ::std::sync::OnceLock::new(); *STUBBED.get_or_init(|| \
                 ::std::env::var_os(\"{STUB_SWITCH}\")\
                 .is_some_and(|v| v == \"{id}\" || v == \"{all}\")) }} \
                 {{ todo!(\"{message}\") }}{eol}",
                indent = region.indent,
                id = switch_value(package, first + k),
                all = switch_all(package),
            ));
        }
    }
    out
}

/// The 1-based line at which each region's stub starts once every region of the text is
/// stubbed with `hints`: the opening line, moved by what the stubs of earlier regions saved.
#[must_use]
pub fn stub_lines(regions: &[Region], hints: Hints) -> Vec<usize> {
    let mut saved = 0_isize;
    regions
        .iter()
        .map(|r| {
            let line = r.open_line.saturating_add_signed(-saved);
            let kept = hints.lines(r).len() + 1;
            saved += (r.end_line - r.open_line + 1) as isize - kept as isize;
            line
        })
        .collect()
}

/// Appends the stub of `region`: the hint as a `// TODO:` comment, then `todo!`.
fn push_stub(out: &mut String, region: &Region, hints: Hints, eol: &str) {
    let indent = &region.indent;
    for (k, line) in hints.lines(region).iter().enumerate() {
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
        assert_eq!(stub(TRIANGLE, &regions, Hints::Short), expected);
    }

    #[test]
    fn stub_lines_are_where_the_stubs_start_in_the_stubbed_text() {
        let regions = parse(TRIANGLE);
        let stubbed = stub(TRIANGLE, &regions, Hints::Short);
        let lines = stub_lines(&regions, Hints::Short);
        assert_eq!(lines, vec![3, 12]);
        for line in lines {
            let text = stubbed.lines().nth(line - 1).unwrap();
            assert!(text.trim_start().starts_with("// TODO: "), "{text}");
        }
    }

    /// A region with a short and a detailed hint, then one with a short hint alone.
    const DETAILED: &str = "\
fn f() -> u8 {
    // SOLUTION: the idea
    // DETAIL: one
    // two
    // three
    1
    // END SOLUTION
}

fn g() -> u8 {
    // SOLUTION: g's idea
    2
    // END SOLUTION
}
";

    #[test]
    fn a_stub_keeps_the_detailed_hint_only_when_asked() {
        let regions = parse(DETAILED);
        let short = stub(DETAILED, &regions, Hints::Short);
        assert!(
            short.contains("// TODO: the idea\n    todo!(\"the idea\")"),
            "{short}"
        );
        assert!(
            !short.contains("one") && !short.contains("three"),
            "{short}"
        );
        let detailed = stub(DETAILED, &regions, Hints::Detailed);
        assert!(
            detailed.contains(
                "// TODO: the idea\n    // In detail: one\n    // two\n    // three\n    \
                 todo!(\"the idea\")"
            ),
            "{detailed}"
        );
        for hints in [Hints::Short, Hints::Detailed] {
            let stubbed = stub(DETAILED, &regions, hints);
            let lines = stub_lines(&regions, hints);
            for (line, idea) in lines.into_iter().zip(["the idea", "g's idea"]) {
                let text = stubbed.lines().nth(line - 1).unwrap();
                assert_eq!(text.trim_start(), format!("// TODO: {idea}"), "{hints:?}");
            }
        }
    }

    #[test]
    fn switchable_keeps_every_solution_behind_a_numbered_switch() {
        let regions = parse(TRIANGLE);
        let text = switchable(TRIANGLE, &regions, "ch09-demo", 4);
        for (kept, line) in TRIANGLE
            .lines()
            .zip(text.lines().filter(|l| !l.contains("STUBBED")))
        {
            assert_eq!(kept, line);
        }
        let switches: Vec<&str> = text.lines().filter(|l| l.contains("STUBBED")).collect();
        assert_eq!(switches.len(), 2);
        assert!(
            switches[0].contains("v == \"ch09-demo:4\" || v == \"ch09-demo:all\""),
            "{}",
            switches[0]
        );
        assert!(
            switches[1].contains("v == \"ch09-demo:5\" || v == \"ch09-demo:all\""),
            "{}",
            switches[1]
        );
        assert!(switches[1].contains(&format!("var_os(\"{STUB_SWITCH}\")")));
        assert!(
            switches[1].ends_with(
                r#"{ todo!("π r² with \"std::f32::consts::PI\"; {{r}} is a \\field") }"#
            ),
            "{}",
            switches[1]
        );
        let lines: Vec<&str> = text.lines().collect();
        let after = lines
            .iter()
            .position(|l| l.contains("v == \"ch09-demo:4\""))
            .unwrap();
        assert!(lines[after - 1].trim_start().starts_with("// SOLUTION:"));
        assert!(lines[after].starts_with("    if {"), "{}", lines[after]);
    }

    #[test]
    fn stub_keeps_crlf_line_endings() {
        let text =
            "fn f() -> u8 {\r\n    // SOLUTION: one\r\n    1\r\n    // END SOLUTION\r\n}\r\n";
        let regions = parse(text);
        assert_eq!(
            stub(text, &regions, Hints::Short),
            "fn f() -> u8 {\r\n    // TODO: one\r\n    todo!(\"one\")\r\n}\r\n"
        );
    }
}
