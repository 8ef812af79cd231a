//! The book's listings cannot drift: every `{{#include file:anchor}}` names a file that exists and an
//! anchor that is opened and closed in it, every page of the summary exists, and the math survives
//! Markdown.

use std::path::{Path, PathBuf};

fn book_src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("book")
        .join("src")
}

fn pages() -> Vec<PathBuf> {
    let mut pages: Vec<PathBuf> = std::fs::read_dir(book_src())
        .expect("book/src exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    pages
}

/// Every `{{#include …}}` target of a page: (path, optional anchor or line range).
fn includes(text: &str) -> Vec<(String, Option<String>)> {
    let mut found = Vec::new();
    let mut rest = text;
    while let Some(start) = rest.find("{{#include ") {
        let after = &rest[start + "{{#include ".len()..];
        let end = after.find("}}").expect("an include is closed with }}");
        let target = after[..end].trim();
        match target.split_once(':') {
            Some((path, anchor)) => found.push((path.to_owned(), Some(anchor.to_owned()))),
            None => found.push((target.to_owned(), None)),
        }
        rest = &after[end..];
    }
    found
}

#[test]
fn every_included_anchor_exists_and_is_closed() {
    let mut checked = 0;
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for (path, anchor) in includes(&text) {
            if path.starts_with("generated/") {
                continue; // written by `drt gallery` and `drt report` before the book is built
            }
            let file = page.parent().unwrap().join(&path);
            let source = std::fs::read_to_string(&file).unwrap_or_else(|e| {
                panic!(
                    "{}: includes {path}, which cannot be read: {e}",
                    page.display()
                )
            });
            let Some(anchor) = anchor else { continue };
            if anchor.chars().next().is_some_and(|c| c.is_ascii_digit()) {
                continue; // a line range, not an anchor
            }
            let opens = source
                .lines()
                .filter(|l| {
                    l.trim_start().trim_start_matches("//").trim() == format!("ANCHOR: {anchor}")
                })
                .count();
            let closes = source
                .lines()
                .filter(|l| {
                    l.trim_start().trim_start_matches("//").trim()
                        == format!("ANCHOR_END: {anchor}")
                })
                .count();
            assert_eq!(
                opens,
                1,
                "{}: anchor {anchor} opened {opens} times in {path}",
                page.display()
            );
            assert_eq!(
                closes,
                1,
                "{}: anchor {anchor} closed {closes} times in {path}",
                page.display()
            );
            checked += 1;
        }
    }
    assert!(checked > 0, "the book includes no anchored code at all");
}

#[test]
fn every_page_of_the_summary_exists() {
    let summary = std::fs::read_to_string(book_src().join("SUMMARY.md")).unwrap();
    for line in summary.lines() {
        if let Some(open) = line.find("](") {
            let target = &line[open + 2..line[open..].find(')').unwrap() + open];
            assert!(
                book_src().join(target).is_file(),
                "SUMMARY.md links {target}, which is missing"
            );
        }
    }
}

/// The math is rendered at build time from the page's own text, before Markdown reads it: a
/// formula is TeX between `\(` `\)` or `\[` `\]`. A doubled backslash before one of those or
/// before `,` (as Markdown, read first, would need) is TeX's line break: the formula would show
/// a break and a bracket, or not be found at all. Fenced code keeps its text.
#[test]
fn math_on_every_page_is_plain_tex() {
    let mut doubled = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).expect("a readable page");
        let mut fenced = false;
        for (number, line) in text.lines().enumerate() {
            if line.trim_start().starts_with("```") {
                fenced = !fenced;
                continue;
            }
            let found = ["\\\\(", "\\\\)", "\\\\[", "\\\\]", "\\\\,"]
                .iter()
                .any(|d| line.contains(d));
            if !fenced && found {
                let name = page.file_name().unwrap().to_string_lossy().into_owned();
                doubled.push(format!("{name}:{}: {line}", number + 1));
            }
        }
    }
    assert!(
        doubled.is_empty(),
        "doubled backslashes in math:\n{}",
        doubled.join("\n")
    );
}
