//! `drt assignment` on a tiny fixture workspace: one chapter `chapters/01-demo` without
//! dependencies, whose lib holds a region that its test covers and, when asked, a second region
//! that no test covers.

use std::fs;
use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, SystemTime};

use tempfile::TempDir;

const MANIFEST: &str = "[workspace]\nmembers = [\"chapters/*\"]\nresolver = \"3\"\n";

const CHAPTER_MANIFEST: &str = "[package]\nname = \"ch01-demo\"\nversion = \"0.1.0\"\n\
                                edition = \"2024\"\n\n[dependencies]\n";

const COVERED: &str = "\
//! A demo chapter.

/// The answer.
#[must_use]
pub fn answer() -> u32 {
    // SOLUTION: multiply \"six\" by seven
    // DETAIL: the product of the two numbers
    6 * 7
    // END SOLUTION
}

#[cfg(test)]
mod tests {
    #[test]
    fn answer_is_42() {
        assert_eq!(super::answer(), 42);
    }
}
";

const UNCOVERED: &str = "
/// Twice `x`; no test calls it.
#[must_use]
pub fn twice(x: u32) -> u32 {
    // SOLUTION: add x to itself
    x + x
    // END SOLUTION
}
";

/// A fixture workspace in a temp dir; `uncovered` adds the region that no test covers.
fn fixture(uncovered: bool) -> TempDir {
    let dir = tempfile::tempdir().unwrap();
    let root = dir.path().join("ws");
    let chapter = root.join("chapters/01-demo");
    fs::create_dir_all(chapter.join("src")).unwrap();
    fs::create_dir_all(root.join("target/debug")).unwrap();
    fs::create_dir_all(root.join(".git")).unwrap();
    fs::write(root.join("Cargo.toml"), MANIFEST).unwrap();
    fs::write(root.join("README.md"), "# Demo\n").unwrap();
    fs::write(root.join("target/debug/junk"), "built").unwrap();
    fs::write(root.join(".git/HEAD"), "ref").unwrap();
    for dir in [
        "book/src/generated",
        "book/src/generated/interactive",
        "book/book",
        "book/browser-check/node_modules",
        ".ci",
        "out",
    ] {
        fs::create_dir_all(root.join(dir)).unwrap();
        fs::write(root.join(dir).join("file"), "made").unwrap();
    }
    fs::write(root.join("book/src/page.md"), "# Page\n").unwrap();
    fs::write(chapter.join("Cargo.toml"), CHAPTER_MANIFEST).unwrap();
    let lib = if uncovered {
        format!("{COVERED}{UNCOVERED}")
    } else {
        COVERED.to_owned()
    };
    fs::write(chapter.join("src/lib.rs"), lib).unwrap();
    dir
}

fn drt(current_dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drt"))
        .arg("assignment")
        .args(args)
        .current_dir(current_dir)
        .output()
        .unwrap()
}

/// `drt assignment --chapter <chapter> --check` on the fixture, with a target folder beside it.
fn check(dir: &TempDir, chapter: &str) -> Output {
    let target = dir.path().join("target");
    drt(
        &dir.path().join("ws"),
        &[
            "--chapter",
            chapter,
            "--check",
            "--target-dir",
            target.to_str().unwrap(),
        ],
    )
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// A file of the fixture that the copy takes unchanged.
const MANIFEST_PATH: &str = "Cargo.toml";

/// A time long past, for that file.
fn old() -> SystemTime {
    SystemTime::UNIX_EPOCH + Duration::from_secs(1 << 30)
}

#[test]
fn detailed_hints_add_the_detail_under_the_short_hint() {
    let dir = fixture(false);
    let out = dir.path().join("copy");
    let run = drt(
        &dir.path().join("ws"),
        &[
            "--chapter",
            "01",
            "--hints",
            "detailed",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let lib = fs::read_to_string(out.join("chapters/01-demo/src/lib.rs")).unwrap();
    assert!(
        lib.contains(
            "    // TODO: multiply \"six\" by seven\n    // In detail: the product of the two \
             numbers\n    todo!("
        ),
        "{lib}"
    );
    let readme = fs::read_to_string(out.join("README.md")).unwrap();
    assert!(
        readme.contains("- `answer` in `chapters/01-demo/src/lib.rs:6`\n"),
        "{readme}"
    );
}

#[test]
fn stubbed_copy_has_todo_and_no_solution_and_no_build_output() {
    let dir = fixture(true);
    let out = dir.path().join("copy");
    fs::File::options()
        .write(true)
        .open(dir.path().join("ws").join(MANIFEST_PATH))
        .unwrap()
        .set_modified(old())
        .unwrap();
    let run = drt(
        &dir.path().join("ws/chapters/01-demo/src"),
        &["--chapter", "01", "--out", out.to_str().unwrap()],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let stdout = text(&run.stdout);
    assert!(
        stdout.contains("stubbed 2 regions of chapter 01 (ch01-demo)"),
        "{stdout}"
    );

    let lib = fs::read_to_string(out.join("chapters/01-demo/src/lib.rs")).unwrap();
    assert!(
        lib.contains("    // TODO: multiply \"six\" by seven\n"),
        "{lib}"
    );
    assert!(
        lib.contains("    todo!(\"multiply \\\"six\\\" by seven\")\n"),
        "{lib}"
    );
    assert!(lib.contains("todo!(\"add x to itself\")"), "{lib}");
    assert!(!lib.contains("6 * 7") && !lib.contains("x + x"), "{lib}");
    assert!(!lib.contains("SOLUTION"), "{lib}");
    // Short hints unless the instructor asks for the detailed ones.
    assert!(!lib.contains("product of the two"), "{lib}");

    assert!(out.join("Cargo.toml").is_file() && out.join("WORKSPACE.md").is_file());
    assert!(out.join(".ci/file").is_file() && out.join("book/src/page.md").is_file());
    // A file copied unchanged keeps its time, so cargo may take its build as up to date.
    let modified = |path: &Path| fs::metadata(path).unwrap().modified().unwrap();
    assert_eq!(modified(&out.join(MANIFEST_PATH)), old());
    // What the stubs leave unused is no warning until the bodies are written.
    let manifest = fs::read_to_string(out.join("chapters/01-demo/Cargo.toml")).unwrap();
    assert!(manifest.ends_with("[lints.rust]\ndead_code = \"allow\"\nunused_imports = \"allow\"\nunused_variables = \"allow\"\n"), "{manifest}");
    for left_out in [
        "target",
        ".git",
        "out",
        "book/book",
        "book/src/generated/interactive",
        "book/browser-check/node_modules",
    ] {
        assert!(!out.join(left_out).exists(), "{left_out} was copied");
    }
    // The figures come with the hand-out, for its book: its stubs cannot draw them.
    assert!(out.join("book/src/generated/file").is_file());
    let marker = fs::read_to_string(out.join("ASSIGNMENT.toml")).unwrap();
    assert!(marker.contains("stubbed = [\"01\"]"), "{marker}");
    assert!(marker.contains("function = \"answer\""), "{marker}");
    // GitHub Classroom grades each function on its own step.
    let workflow = fs::read_to_string(out.join(".github/workflows/classroom.yml")).unwrap();
    assert!(
        workflow.contains("command: 'cargo test --locked --no-fail-fast -p ch01-demo'"),
        "{workflow}"
    );
    assert!(
        workflow.contains("runners: region-1,region-2\n"),
        "{workflow}"
    );
    let readme = fs::read_to_string(out.join("README.md")).unwrap();
    assert!(
        readme.contains("- `answer` in `chapters/01-demo/src/lib.rs:6`\n"),
        "{readme}"
    );
    assert!(readme.contains("cargo test -p ch01-demo"), "{readme}");
}

#[test]
fn check_passes_when_every_region_is_covered() {
    let dir = fixture(false);
    let run = check(&dir, "all");
    let stdout = text(&run.stdout);
    assert!(run.status.success(), "{stdout}\n{}", text(&run.stderr));
    assert!(
        stdout.contains("ch01-demo  solution  tests pass  ok"),
        "{stdout}"
    );
    assert!(
        stdout.contains("ch01-demo  all 1 regions  tests fail  ok"),
        "{stdout}"
    );
    let region = "ch01-demo  region 1/1 chapters/01-demo/src/lib.rs:6 answer  tests fail  ok";
    assert!(stdout.contains(region), "{stdout}");
    assert!(stdout.contains("every requirement holds"), "{stdout}");
}

#[test]
fn check_reports_the_uncovered_region_and_fails() {
    let dir = fixture(true);
    let run = check(&dir, "01");
    let stdout = text(&run.stdout);
    let stderr = text(&run.stderr);
    assert!(!run.status.success(), "{stdout}");
    let covered = "ch01-demo  region 1/2 chapters/01-demo/src/lib.rs:6 answer  tests fail  ok";
    assert!(stdout.contains(covered), "{stdout}");
    let uncovered = "ch01-demo  region 2/2 chapters/01-demo/src/lib.rs:23 twice  tests fail  \
                     VIOLATED: the tests pass with this region stubbed: no test covers it";
    assert!(stdout.contains(uncovered), "{stdout}");
    assert!(stderr.contains("1 of 6 requirements violated"), "{stderr}");
    assert!(
        stderr.contains("region 2/2 chapters/01-demo/src/lib.rs:23 twice"),
        "{stderr}"
    );
}

#[test]
fn a_stub_that_does_not_compile_is_reported_and_the_solutions_are_still_run() {
    let dir = fixture(true);
    let lib = dir.path().join("ws/chapters/01-demo/src/lib.rs");
    // With `twice` stubbed its parameter goes unused, which this chapter denies.
    let text_of_lib = fs::read_to_string(&lib).unwrap();
    fs::write(&lib, format!("#![deny(unused_variables)]\n{text_of_lib}")).unwrap();
    let run = check(&dir, "01");
    let stdout = text(&run.stdout);
    assert!(!run.status.success(), "{stdout}");
    let broken = "stubbed copy (1 chapter)  compiles  VIOLATED: the stubbed code does not compile";
    assert!(stdout.contains(broken), "{stdout}");
    assert!(stdout.contains("unused variable: `x`"), "{stdout}");
    let built = "switchable copy (1 chapter)  builds  ok";
    assert!(stdout.contains(built), "{stdout}");
    assert!(
        stdout.contains("ch01-demo  solution  tests pass  ok"),
        "{stdout}"
    );
}

/// A second chapter on top of the first: its one region, `thrice`, no test covers; its test
/// calls chapter 01's `answer`, whose region has the same number in its own chapter.
const NEXT: &str = "\
//! A chapter that builds on 01.

/// Chapter 01's answer.
#[must_use]
pub fn answer_again() -> u32 {
    ch01_demo::answer()
}

/// Three times `x`; no test calls it.
#[must_use]
pub fn thrice(x: u32) -> u32 {
    // SOLUTION: add x to itself twice
    x + x + x
    // END SOLUTION
}

#[cfg(test)]
mod tests {
    #[test]
    fn answer_again_is_42() {
        assert_eq!(super::answer_again(), 42);
    }
}
";

#[test]
fn a_region_switch_stubs_its_own_chapter_only_and_the_copy_keeps_the_solutions() {
    let dir = fixture(false);
    let root = dir.path().join("ws");
    let next = root.join("chapters/02-next");
    fs::create_dir_all(next.join("src")).unwrap();
    let manifest = "[package]\nname = \"ch02-next\"\nversion = \"0.1.0\"\nedition = \"2024\"\n\n\
                    [dependencies]\nch01-demo = { path = \"../01-demo\" }\n";
    fs::write(next.join("Cargo.toml"), manifest).unwrap();
    fs::write(next.join("src/lib.rs"), NEXT).unwrap();
    let target = dir.path().join("target");
    let copy = dir.path().join("copy");
    let run = drt(
        &root,
        &[
            "--chapter",
            "all",
            "--check",
            "--target-dir",
            target.to_str().unwrap(),
            "--out",
            copy.to_str().unwrap(),
        ],
    );
    let stdout = text(&run.stdout);
    assert!(!run.status.success(), "{stdout}");
    // Chapter 01, checked first, stays switchable under chapter 02: were its switch to answer
    // to region 1 of chapter 02, chapter 02's test would fail there and hide the gap.
    let uncovered = "ch02-next  region 1/1 chapters/02-next/src/lib.rs:12 thrice  tests fail  \
                     VIOLATED: the tests pass with this region stubbed: no test covers it";
    assert!(stdout.contains(uncovered), "{stdout}");
    assert!(
        stdout.contains("ch02-next  solution  tests pass  ok"),
        "{stdout}"
    );
    let unstubbed = "ch02-next  all 1 regions  tests fail  \
                     VIOLATED: the tests pass with every region stubbed";
    assert!(stdout.contains(unstubbed), "{stdout}");
    assert!(stdout.contains("8 steps: 2 violated"), "{stdout}");
    for (chapter, text) in [("01-demo", COVERED), ("02-next", NEXT)] {
        let kept = fs::read_to_string(copy.join("chapters").join(chapter).join("src/lib.rs"));
        assert_eq!(kept.unwrap(), text, "chapter {chapter} of the copy");
    }
}

#[test]
fn unknown_chapter_is_a_clear_error() {
    let dir = fixture(false);
    let out = dir.path().join("copy");
    let run = drt(
        &dir.path().join("ws"),
        &["--chapter", "99", "--out", out.to_str().unwrap()],
    );
    assert!(!run.status.success());
    let stderr = text(&run.stderr);
    assert!(stderr.contains("there is no chapter 99"), "{stderr}");
    assert!(stderr.contains("the chapters are 01"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn non_empty_out_is_a_clear_error() {
    let dir = fixture(false);
    let out = dir.path().join("copy");
    fs::create_dir_all(&out).unwrap();
    fs::write(out.join("keep.txt"), "mine").unwrap();
    let run = drt(
        &dir.path().join("ws"),
        &["--chapter", "01", "--out", out.to_str().unwrap()],
    );
    assert!(!run.status.success());
    let stderr = text(&run.stderr);
    assert!(stderr.contains("exists and is not empty"), "{stderr}");
    assert_eq!(fs::read_dir(&out).unwrap().count(), 1);
}

#[test]
fn chapter_without_regions_is_a_clear_error() {
    let dir = fixture(false);
    let lib = dir.path().join("ws/chapters/01-demo/src/lib.rs");
    fs::write(&lib, "//! Nothing marked.\n").unwrap();
    let run = drt(&dir.path().join("ws"), &["--chapter", "01", "--check"]);
    assert!(!run.status.success());
    let stderr = text(&run.stderr);
    assert!(
        stderr.contains("chapter 01 has no solution regions"),
        "{stderr}"
    );
}

#[test]
fn folder_outside_any_workspace_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let run = drt(
        dir.path(),
        &[
            "--workspace",
            dir.path().to_str().unwrap(),
            "--chapter",
            "01",
            "--check",
        ],
    );
    assert!(!run.status.success());
    let stderr = text(&run.stderr);
    assert!(
        stderr.contains("is not a workspace: it has no Cargo.toml"),
        "{stderr}"
    );
}

#[test]
fn marker_errors_name_file_and_line() {
    let dir = fixture(false);
    let lib = dir.path().join("ws/chapters/01-demo/src/lib.rs");
    fs::write(&lib, COVERED.replace("    // END SOLUTION\n", "")).unwrap();
    let out = dir.path().join("copy");
    let run = drt(
        &dir.path().join("ws"),
        &["--chapter", "01", "--out", out.to_str().unwrap()],
    );
    assert!(!run.status.success());
    let stderr = text(&run.stderr);
    assert!(
        stderr.contains("chapters/01-demo/src/lib.rs:6: the solution region opened here"),
        "{stderr}"
    );
}

/// A chapter 01 whose solution has a line long enough to be looked for in the student's book.
const LONG: &str = "\
/// The answer.
#[must_use]
pub fn answer() -> u32 {
    // SOLUTION: multiply six by seven
    let answer = 6 * 7;
    answer
    // END SOLUTION
}
";

/// `drt assignment --book` with `$MDBOOK` set to `mdbook`.
fn drt_book(root: &Path, out: &Path, mdbook: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_drt"))
        .args(["assignment", "--chapter", "01", "--book", "--out"])
        .arg(out)
        .current_dir(root)
        .env("MDBOOK", mdbook)
        .output()
        .unwrap()
}

/// A stand-in for mdBook in `dir`: `--version`, and `build <book>`, which writes the text of the
/// book's pages into one HTML page, escaped as mdBook escapes code.
#[cfg(unix)]
fn fake_mdbook(dir: &Path) -> std::path::PathBuf {
    use std::os::unix::fs::PermissionsExt;
    let path = dir.join("mdbook");
    let script = "#!/bin/sh\n[ \"$1\" = --version ] && exit 0\nmkdir -p \"$2/book\" && \
                  sed 's/</\\&lt;/g' \"$2\"/src/*.md > \"$2/book/index.html\"\n";
    fs::write(&path, script).unwrap();
    fs::set_permissions(&path, fs::Permissions::from_mode(0o755)).unwrap();
    path
}

#[cfg(unix)]
#[test]
fn the_student_book_is_built_with_the_figures_and_refused_when_a_page_shows_a_solution() {
    let dir = fixture(false);
    let root = dir.path().join("ws");
    fs::write(root.join("chapters/01-demo/src/lib.rs"), LONG).unwrap();
    let mdbook = fake_mdbook(dir.path());

    let out = dir.path().join("clean");
    let run = drt_book(&root, &out, &mdbook);
    let stdout = text(&run.stdout);
    assert!(run.status.success(), "{stdout}\n{}", text(&run.stderr));
    assert!(
        stdout.contains("no page shows any of the 1 solution line looked for"),
        "{stdout}"
    );
    assert!(out.join("book/book/index.html").is_file());
    assert!(out.join("book/src/generated/file").is_file());
    // The interactive figures' module is compiled from the solutions.
    assert!(!out.join("book/src/generated/interactive").exists());

    fs::write(
        root.join("book/src/page.md"),
        "# Page\n\nWrite `let answer = 6 * 7;` and `a < b`.\n",
    )
    .unwrap();
    // A page that copies a solution line is found in the copy before any book is built, and
    // the copy is taken back.
    let out = dir.path().join("leaky");
    let run = drt_book(&root, &out, &mdbook);
    let stderr = text(&run.stderr);
    assert!(!run.status.success(), "{}", text(&run.stdout));
    assert!(
        stderr.contains(
            "the copy holds 1 solution line:\n  book/src/page.md holds \
             `let answer = 6 * 7;` of answer"
        ),
        "{stderr}"
    );
    assert!(!out.exists(), "a copy that leaks is left behind");
}

#[test]
fn the_student_book_without_mdbook_is_a_clear_error_and_writes_nothing() {
    let dir = fixture(false);
    let out = dir.path().join("copy");
    let run = drt_book(
        &dir.path().join("ws"),
        &out,
        &dir.path().join("no-such-mdbook"),
    );
    assert!(!run.status.success());
    let stderr = text(&run.stderr);
    assert!(stderr.contains("--book needs mdBook"), "{stderr}");
    assert!(stderr.contains("cargo install --locked mdbook"), "{stderr}");
    assert!(!out.exists());
}

#[test]
fn status_in_a_hand_out_lists_what_is_to_write_and_the_first_failure() {
    let dir = fixture(false);
    let out = dir.path().join("copy");
    let run = drt(
        &dir.path().join("ws"),
        &["--chapter", "01", "--out", out.to_str().unwrap()],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let status = drt(&out.join("chapters"), &["status"]);
    let said = text(&status.stdout);
    assert!(status.status.success(), "{}", text(&status.stderr));
    assert!(
        said.starts_with("ch01-demo: 0 of 1 functions written; tests: 0 passed, 1 failed\n"),
        "{said}"
    );
    assert!(
        said.contains("  to write  answer  (chapters/01-demo/src/lib.rs:6)\n"),
        "{said}"
    );
    assert!(
        said.contains("  first failure: tests::answer_is_42\n"),
        "{said}"
    );
    assert!(said.contains("not yet implemented: multiply"), "{said}");

    // The student writes the body.
    let lib = out.join("chapters/01-demo/src/lib.rs");
    let stubbed = fs::read_to_string(&lib).unwrap();
    let todo = stubbed
        .lines()
        .find(|l| l.contains("todo!("))
        .unwrap()
        .to_owned();
    fs::write(&lib, stubbed.replace(&todo, "    6 * 7")).unwrap();
    let status = drt(&out, &["status"]);
    let said = text(&status.stdout);
    assert!(
        said.starts_with("ch01-demo: 1 of 1 functions written; tests: 1 passed, 0 failed\n"),
        "{said}"
    );
    assert!(said.contains("  written   answer"), "{said}");
    assert!(said.contains("  done: every test passes\n"), "{said}");
}

#[test]
fn status_outside_a_hand_out_says_where_to_run_it() {
    let dir = fixture(false);
    let status = drt(&dir.path().join("ws"), &["status"]);
    let err = text(&status.stderr);
    assert!(!status.status.success(), "{err}");
    assert!(
        err.contains("is not a hand-out (it has no ASSIGNMENT.toml)"),
        "{err}"
    );
}

#[test]
fn the_regions_tests_are_kept_with_update_and_a_stale_list_is_refused() {
    let dir = fixture(false);
    let target = dir.path().join("target");
    let ws = dir.path().join("ws");
    let check_with = |extra: &[&str]| {
        let mut args = vec![
            "--chapter",
            "01",
            "--check",
            "--target-dir",
            target.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        drt(&ws, &args)
    };
    let run = check_with(&["--update"]);
    assert!(run.status.success(), "{}", text(&run.stdout));
    let kept = ws.join("chapters/01-demo/regions.toml");
    let file = fs::read_to_string(&kept).unwrap();
    assert!(
        file.contains("function = \"answer\"")
            && file.contains("tests = [\"tests::answer_is_42\"]"),
        "{file}"
    );
    let run = check_with(&[]);
    let stdout = text(&run.stdout);
    assert!(run.status.success(), "{stdout}");
    assert!(
        stdout.contains("regions.toml  matches the tests"),
        "{stdout}"
    );
    fs::write(&kept, file.replace("tests::answer_is_42", "tests::renamed")).unwrap();
    let run = check_with(&[]);
    let stdout = text(&run.stdout);
    assert!(!run.status.success(), "a stale list passed: {stdout}");
    assert!(
        stdout.contains(
            "VIOLATED: the regions' tests have changed: run the check again with --update"
        ),
        "{stdout}"
    );
}

#[test]
fn status_says_which_written_functions_pass_their_tests() {
    let dir = fixture(false);
    let ws = dir.path().join("ws");
    fs::write(
        ws.join("chapters/01-demo/regions.toml"),
        "[[regions]]\nfunction = \"answer\"\nfile = \"chapters/01-demo/src/lib.rs\"\n\
         tests = [\"tests::answer_is_42\"]\n",
    )
    .unwrap();
    let out = dir.path().join("copy");
    let run = drt(&ws, &["--chapter", "01", "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let lib = out.join("chapters/01-demo/src/lib.rs");
    let stubbed = fs::read_to_string(&lib).unwrap();
    let todo = stubbed
        .lines()
        .find(|l| l.contains("todo!("))
        .unwrap()
        .to_owned();
    let status_with = |body: &str| {
        fs::write(&lib, stubbed.replace(&todo, body)).unwrap();
        text(&drt(&out, &["status"]).stdout)
    };
    let said = status_with("    6 * 6");
    assert!(said.contains("  failing 1 of 1 tests answer  ("), "{said}");
    assert!(
        said.contains("  first failure: tests::answer_is_42\n"),
        "{said}"
    );
    let said = status_with("    6 * 7");
    assert!(said.contains("  done      answer  ("), "{said}");
    assert!(said.contains("  done: every test passes\n"), "{said}");
}

/// A chapter of two functions, each covered by its own test.
const TWO_REGIONS: &str = "\
//! A demo chapter.

/// The answer.
#[must_use]
pub fn answer() -> u32 {
    // SOLUTION: multiply six by seven
    6 * 7
    // END SOLUTION
}

/// Twice `x`.
#[must_use]
pub fn twice(x: u32) -> u32 {
    // SOLUTION: add x to itself
    x + x
    // END SOLUTION
}

#[cfg(test)]
mod tests {
    #[test]
    fn answer_is_42() {
        assert_eq!(super::answer(), 42);
    }

    #[test]
    fn twice_doubles() {
        assert_eq!(super::twice(4), 8);
    }
}
";

const TWO_REGIONS_TESTS: &str = "[[regions]]\nfunction = \"answer\"\n\
    file = \"chapters/01-demo/src/lib.rs\"\ntests = [\"tests::answer_is_42\"]\n\n\
    [[regions]]\nfunction = \"twice\"\nfile = \"chapters/01-demo/src/lib.rs\"\n\
    tests = [\"tests::twice_doubles\"]\n";

#[test]
fn grading_scores_each_function_on_its_own_tests_and_survives_bad_submissions() {
    let dir = fixture(false);
    let ws = dir.path().join("ws");
    let lib = "chapters/01-demo/src/lib.rs";
    fs::write(ws.join(lib), TWO_REGIONS).unwrap();
    fs::write(ws.join("chapters/01-demo/regions.toml"), TWO_REGIONS_TESTS).unwrap();
    let fresh = dir.path().join("fresh");
    let run = drt(&ws, &["--chapter", "01", "--out", fresh.to_str().unwrap()]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let handed_out = fs::read_to_string(fresh.join(lib)).unwrap();
    let todo: Vec<String> = handed_out
        .lines()
        .filter(|l| l.contains("todo!("))
        .map(str::to_owned)
        .collect();
    // Each submission is the hand-out with the two bodies written as given.
    let submission = |name: &str, answer: &str, twice: &str, tests_edited: bool| {
        let folder = dir.path().join(name);
        let mut text = handed_out
            .replacen(&todo[0], answer, 1)
            .replacen(&todo[1], twice, 1);
        if tests_edited {
            text = text.replace("assert_eq!(super::answer(), 42)", "assert!(true)");
        }
        fs::create_dir_all(folder.join("chapters/01-demo/src")).unwrap();
        fs::write(folder.join(lib), text).unwrap();
        folder
    };
    let wrong = submission("wrong", "    6 * 6", "    x + x", false);
    let broken = submission("broken", "    \"six\" * 7", "    x + x", false);
    let panics = submission("panics", "    panic!(\"no\")", "    x + x", false);
    let cheats = submission("cheats", &todo[0], "    x + x", true);
    let loops = submission("loops", "    loop {}", "    x + x", false);
    let hog = submission(
        "hog",
        "    std::hint::black_box(vec![1u8; 1 << 34]).len() as u32",
        "    x + x",
        false,
    );
    let out = dir.path().join("grades");
    let target = dir.path().join("target");
    let mut args = vec![
        "grade",
        "--chapter",
        "01",
        "--out",
        out.to_str().unwrap(),
        "--timeout",
        "60",
        "--test-timeout",
        "5",
        "--memory",
        "1",
        "--target-dir",
        target.to_str().unwrap(),
    ];
    let folders = [&ws, &fresh, &wrong, &broken, &panics, &cheats, &loops, &hog];
    let names: Vec<&str> = folders.iter().map(|f| f.to_str().unwrap()).collect();
    args.extend(names);
    let before = fs::read_to_string(wrong.join(lib)).unwrap();
    // `grade` runs in the reference workspace; the workspace itself is the reference's
    // submission, and scores every point.
    let run = drt(&ws, &args);
    let said = text(&run.stdout);
    assert!(run.status.success(), "{said}\n{}", text(&run.stderr));
    let class = fs::read_to_string(out.join("class.csv")).unwrap();
    assert_eq!(
        class,
        "submission,score,max_score,answer,twice\nws,2,2,1,1\nfresh,0,2,0,0\nwrong,1,2,0,1\n\
         broken,1,2,0,1\npanics,1,2,0,1\ncheats,1,2,0,1\nloops,1,2,0,1\nhog,1,2,0,1\n",
        "{said}"
    );
    let broken_results = fs::read_to_string(out.join("broken/results.json")).unwrap();
    assert!(
        broken_results.contains("does not compile"),
        "{broken_results}"
    );
    let wrong_results = fs::read_to_string(out.join("wrong/results.json")).unwrap();
    assert!(
        wrong_results.contains("failing: tests::answer_is_42")
            && wrong_results.contains("\"max_score\": 1.0"),
        "{wrong_results}"
    );
    // A loop and a huge allocation fail the test that reaches them, and no other: each test
    // runs alone, under its own limits.
    let loops_results = fs::read_to_string(out.join("loops/results.json")).unwrap();
    assert!(
        loops_results.contains("failing: tests::answer_is_42\\ndid not finish within 5 s"),
        "{loops_results}"
    );
    let hog_results = fs::read_to_string(out.join("hog/results.json")).unwrap();
    assert!(
        hog_results.contains("failing: tests::answer_is_42\\nended with signal: 6 (SIGABRT)"),
        "{hog_results}"
    );
    // A submission is only read.
    assert_eq!(fs::read_to_string(wrong.join(lib)).unwrap(), before);
}

#[test]
fn a_hand_out_leaves_the_held_back_tests_and_their_names_out() {
    let dir = fixture(false);
    let ws = dir.path().join("ws");
    let tests = ws.join("chapters/01-demo/tests");
    fs::create_dir_all(&tests).unwrap();
    fs::write(
        tests.join("main.rs"),
        "mod held_back; // held back from hand-outs\nmod visible;\n",
    )
    .unwrap();
    fs::write(tests.join("held_back.rs"), "#[test]\nfn secret() {}\n").unwrap();
    fs::write(tests.join("visible.rs"), "#[test]\nfn seen() {}\n").unwrap();
    fs::write(
        ws.join("chapters/01-demo/regions.toml"),
        "[[regions]]\nfunction = \"answer\"\nfile = \"chapters/01-demo/src/lib.rs\"\n\
         tests = [\"held_back::secret\", \"tests::answer_is_42\"]\n",
    )
    .unwrap();
    let out = dir.path().join("copy");
    let run = drt(&ws, &["--chapter", "01", "--out", out.to_str().unwrap()]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let copied = out.join("chapters/01-demo/tests");
    assert!(
        !copied.join("held_back.rs").exists(),
        "the held-back module was copied"
    );
    assert_eq!(
        fs::read_to_string(copied.join("main.rs")).unwrap(),
        "mod visible;\n"
    );
    assert!(copied.join("visible.rs").is_file());
    let marker = fs::read_to_string(out.join("ASSIGNMENT.toml")).unwrap();
    assert!(
        marker.contains("tests = [\"tests::answer_is_42\"]"),
        "{marker}"
    );
    assert!(!marker.contains("secret"), "{marker}");
    let workflow = fs::read_to_string(out.join(".github/workflows/classroom.yml")).unwrap();
    assert!(!workflow.contains("secret"), "{workflow}");
}

const LATER: &str = "\
//! A chapter after 01, which a week-01 hand-out must not hold.

/// Three times `x`.
#[must_use]
pub fn thrice(x: u32) -> u32 {
    // SOLUTION: three of x
    x.wrapping_mul(3).wrapping_add(0)
    // END SOLUTION
}

#[cfg(test)]
mod tests {
    #[test]
    fn thrice_triples() {
        assert_eq!(super::thrice(2), 6);
    }
}
";

#[test]
fn a_week_s_hand_out_holds_no_later_chapter_and_builds() {
    let dir = fixture(false);
    let root = dir.path().join("ws");
    let later = root.join("chapters/02-later");
    fs::create_dir_all(later.join("src")).unwrap();
    let manifest = "[package]\nname = \"ch02-later\"\nversion = \"0.1.0\"\nedition = \"2024\"\n";
    fs::write(later.join("Cargo.toml"), manifest).unwrap();
    fs::write(later.join("src/lib.rs"), LATER).unwrap();
    let book = root.join("book/src");
    let summary = "# Summary\n\n- [01](ch01-demo.md)\n- [02](ch02-later.md)\n- [Appendix](appendix.md)\n\
                   - [Other](other.md)\n";
    fs::write(book.join("SUMMARY.md"), summary).unwrap();
    fs::write(book.join("ch01-demo.md"), "# 01\n").unwrap();
    fs::write(book.join("ch02-later.md"), "# 02\n").unwrap();
    fs::write(
        book.join("appendix.md"),
        "Both: ch01-demo and ch02-later.\n",
    )
    .unwrap();
    fs::write(book.join("other.md"), "Only chapters/01-demo.\n").unwrap();
    let generated = book.join("generated");
    for figure in [
        "gallery/ch01-demo/a.svg",
        "gallery/ch02-later/b.svg",
        "report/ch02-later.md",
    ] {
        fs::create_dir_all(generated.join(figure).parent().unwrap()).unwrap();
        fs::write(generated.join(figure), "<svg/>").unwrap();
    }
    let report = "# Report\n\n## Demo (ch01-demo)\n\n| a |\n\n## Later (ch02-later)\n\n| b |\n";
    fs::write(generated.join("report/report.md"), report).unwrap();
    let lock = Command::new(env!("CARGO"))
        .args(["generate-lockfile", "--offline"])
        .current_dir(&root)
        .output()
        .unwrap();
    assert!(lock.status.success(), "{}", text(&lock.stderr));

    let out = dir.path().join("week01");
    let run = drt(&root, &["--chapter", "01", "--out", out.to_str().unwrap()]);
    let stdout = text(&run.stdout);
    assert!(run.status.success(), "{stdout}{}", text(&run.stderr));
    assert!(
        stdout.contains("chapter 02 left out; no file of it holds any of the 1 solution line"),
        "{stdout}"
    );
    for gone in [
        "chapters/02-later",
        "book/src/ch02-later.md",
        "book/src/appendix.md",
        "book/src/generated/gallery/ch02-later",
        "book/src/generated/report/ch02-later.md",
    ] {
        assert!(!out.join(gone).exists(), "{gone} is in the week's copy");
    }
    for kept in [
        "book/src/other.md",
        "book/src/generated/gallery/ch01-demo/a.svg",
    ] {
        assert!(
            out.join(kept).exists(),
            "{kept} is missing from the week's copy"
        );
    }
    let summary = fs::read_to_string(out.join("book/src/SUMMARY.md")).unwrap();
    assert_eq!(
        summary,
        "# Summary\n\n- [01](ch01-demo.md)\n- [Other](other.md)\n"
    );
    let report = fs::read_to_string(out.join("book/src/generated/report/report.md")).unwrap();
    assert_eq!(report, "# Report\n\n## Demo (ch01-demo)\n\n| a |\n");
    let lock = fs::read_to_string(out.join("Cargo.lock")).unwrap();
    assert!(
        lock.contains("\"ch01-demo\"") && !lock.contains("ch02-later"),
        "{lock}"
    );

    // The copy builds as it is, its lock file unchanged, and only the week's stub fails.
    let test = Command::new(env!("CARGO"))
        .args(["test", "--offline", "--locked", "--workspace"])
        .env("CARGO_TARGET_DIR", dir.path().join("target"))
        .current_dir(&out)
        .output()
        .unwrap();
    let said = format!("{}{}", text(&test.stdout), text(&test.stderr));
    assert!(!test.status.success(), "{said}");
    assert!(
        said.contains("test tests::answer_is_42 ... FAILED"),
        "{said}"
    );
    assert!(!said.contains("warning"), "{said}");
}

#[test]
fn a_week_carries_the_student_s_earlier_chapters_over_once_their_tests_pass() {
    let dir = fixture(false);
    let root = dir.path().join("ws");
    let later = root.join("chapters/02-later");
    fs::create_dir_all(later.join("src")).unwrap();
    let manifest = "[package]\nname = \"ch02-later\"\nversion = \"0.1.0\"\nedition = \"2024\"\n";
    fs::write(later.join("Cargo.toml"), manifest).unwrap();
    fs::write(later.join("src/lib.rs"), LATER).unwrap();
    let week01 = dir.path().join("week01");
    let run = drt(
        &root,
        &["--chapter", "01", "--out", week01.to_str().unwrap()],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let lib = week01.join("chapters/01-demo/src/lib.rs");
    let stubbed = fs::read_to_string(&lib).unwrap();
    let stub = "    todo!(\"multiply \\\"six\\\" by seven\")";
    assert!(stubbed.contains(stub), "{stubbed}");
    let target = dir.path().join("target");
    let next_week = |name: &str, from: &Path| {
        let out = dir.path().join(name);
        let args = [
            "--chapter",
            "02",
            "--from",
            from.to_str().unwrap(),
            "--target-dir",
            target.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        (drt(&root, &args), out)
    };

    // A body that fails its test is not carried over, and no copy is left.
    fs::write(&lib, stubbed.replace(stub, "    40 + 1")).unwrap();
    let (run, out) = next_week("wrong", &week01);
    let stderr = text(&run.stderr);
    assert!(!run.status.success(), "{}", text(&run.stdout));
    assert!(
        stderr.contains(
            "chapter 01 (ch01-demo) cannot be carried over: its tests fail: \
                         tests::answer_is_42"
        ),
        "{stderr}"
    );
    assert!(!out.exists(), "a refused copy is left behind");

    // The student's own body, once it passes, replaces the reference's solution.
    fs::write(&lib, stubbed.replace(stub, "    40 + 2")).unwrap();
    let (run, out) = next_week("week02", &week01);
    let stdout = text(&run.stdout);
    assert!(run.status.success(), "{stdout}{}", text(&run.stderr));
    assert!(
        stdout.contains("carried over the student's chapters 01 from"),
        "{stdout}"
    );
    let carried = fs::read_to_string(out.join("chapters/01-demo/src/lib.rs")).unwrap();
    assert!(
        carried.contains("    40 + 2\n") && !carried.contains("6 * 7"),
        "{carried}"
    );
    let stubbed_later = fs::read_to_string(out.join("chapters/02-later/src/lib.rs")).unwrap();
    assert!(
        stubbed_later.contains("todo!(\"three of x\")"),
        "{stubbed_later}"
    );

    // Only a hand-out can be carried from.
    let (run, _) = next_week("nothing", &root);
    assert!(
        text(&run.stderr).contains("not a hand-out"),
        "{}",
        text(&run.stderr)
    );
}

#[test]
fn each_wrong_solution_costs_its_own_function_s_point_and_no_other_s() {
    let dir = fixture(false);
    let ws = dir.path().join("ws");
    let lib = "chapters/01-demo/src/lib.rs";
    // `twice`'s test goes through `answer`: graded on the reference's `answer`, a wrong
    // `answer` costs `twice` nothing.
    let through = TWO_REGIONS.replace(
        "assert_eq!(super::twice(4), 8);",
        "assert_eq!(super::twice(super::answer()), 84);",
    );
    fs::write(ws.join(lib), &through).unwrap();
    fs::write(ws.join("chapters/01-demo/regions.toml"), TWO_REGIONS_TESTS).unwrap();
    let wrong_file = |twice: &str| {
        format!(
            "[[wrong]]\nfunction = \"answer\"\nfile = \"{lib}\"\nmistake = \"six squared\"\n\
             body = '''\n    6 * 6\n'''\n\n[[wrong]]\nfunction = \"twice\"\nfile = \"{lib}\"\n\
             mistake = \"squared\"\nbody = '''\n{twice}\n'''\n"
        )
    };
    let wrong = ws.join("chapters/01-demo/wrong.toml");
    let target = dir.path().join("target");
    let check = |name: &str| {
        let out = dir.path().join(name);
        let args = [
            "grade",
            "--chapter",
            "01",
            "--wrong",
            "--target-dir",
            target.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        drt(&ws, &args)
    };

    fs::write(&wrong, wrong_file("    x * x")).unwrap();
    let run = check("caught");
    let said = text(&run.stdout);
    assert!(run.status.success(), "{said}{}", text(&run.stderr));
    assert!(
        said.contains("ch01-demo  answer: six squared  caught  (failing: tests::answer_is_42)")
            && said.contains("each of the 2 wrong solutions costs its own function's point"),
        "{said}"
    );

    // A submission wrong in `answer` alone keeps `twice`'s point.
    let submission = dir.path().join("only-answer");
    fs::create_dir_all(submission.join("chapters/01-demo/src")).unwrap();
    fs::write(
        submission.join(lib),
        through.replace("    6 * 7\n", "    6 * 6\n"),
    )
    .unwrap();
    let out = dir.path().join("grades");
    let args = [
        "grade",
        "--chapter",
        "01",
        "--target-dir",
        target.to_str().unwrap(),
    ];
    let run = drt(
        &ws,
        &[
            &args[..],
            &["--out", out.to_str().unwrap(), submission.to_str().unwrap()],
        ]
        .concat(),
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let class = fs::read_to_string(out.join("class.csv")).unwrap();
    assert!(class.ends_with("only-answer,1,2,0,1\n"), "{class}");

    // A "wrong" solution that passes, and one that does not compile, are each named.
    fs::write(&wrong, wrong_file("    x + x")).unwrap();
    let run = check("passes");
    let said = text(&run.stderr);
    assert!(!run.status.success(), "{}", text(&run.stdout));
    assert!(
        said.contains("twice (squared): VIOLATED: its tests pass"),
        "{said}"
    );
    fs::write(&wrong, wrong_file("    x * \"x\"")).unwrap();
    let said = text(&check("broken").stderr);
    assert!(
        said.contains("twice (squared): VIOLATED: does not compile"),
        "{said}"
    );

    // No hand-out holds them.
    let copy = dir.path().join("copy");
    let run = drt(&ws, &["--chapter", "01", "--out", copy.to_str().unwrap()]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    assert!(!copy.join("chapters/01-demo/wrong.toml").exists());
}
