//! `drt assignment`: student copies of the workspace generated from the one real source, and the
//! check that proves the tests test.
//!
//! The chapters mark the lecture's key functions with solution regions (see [`markers`]). A
//! copy replaces the regions of the chosen chapters by stubs that keep the hint and compile;
//! `--check` proves, rustlings style, that the solutions pass and that every stub makes at least
//! one test fail.

mod carry;
mod check;
mod classroom;
mod copy;
mod coverage;
mod each_test;
mod grade;
pub(crate) mod handout;
mod markers;
mod readme;
mod renders;
mod student_book;
mod week;
pub(crate) mod workspace;
mod wrong;

use std::path::{Path, PathBuf};

use anyhow::Context;

use self::copy::{Stubs, copy_workspace, leave_out_held_back, write_chapter};
use self::handout::HANDOUT_MARKER;
use self::handout::Handout;
use self::markers::Hints;
use self::workspace::find_root;
use self::workspace::{Chapter, check_root, select_chapters};

/// The options of `drt assignment`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct Args {
    /// What to do in a hand-out instead of writing one.
    #[command(subcommand)]
    command: Option<AssignmentCommand>,
    /// The chapter whose solution regions become stubs: its number (`01`) or `all`.
    #[arg(long, required = true)]
    chapter: Option<String>,
    /// The folder that receives the copy; it must not exist or be empty. With `--check` it is
    /// optional (a temporary folder, removed at the end) and keeps the solutions.
    #[arg(long, required_unless_present = "check")]
    out: Option<PathBuf>,
    /// Instead of writing a student copy, prove that the solutions pass the chapter's tests,
    /// that the stubs compile and that each region alone stubbed makes a test fail.
    #[arg(long)]
    check: bool,
    /// Also build the copy's book, the student's edition: its listings show the stubs and their
    /// hints, and it is checked to show no line of a solution. Needs mdBook (`$MDBOOK` or
    /// `mdbook`) and the workspace's figures in `book/src/generated`.
    #[arg(long, conflicts_with = "check")]
    book: bool,
    /// Which hints the stubs keep: the short ones (the idea, the lecture's formula, the pitfall
    /// the tests check) or the detailed ones too, which may all but give the solution.
    #[arg(long, value_enum, default_value_t = Hints::Short, conflicts_with = "check")]
    hints: Hints,
    /// The workspace to copy [default: the one around the current folder].
    #[arg(long)]
    workspace: Option<PathBuf>,
    /// A week's copy only: the student's copy of an earlier week, whose functions of the
    /// chapters before this week's replace the reference's solutions, once their tests pass in
    /// the new copy. This runs the student's code, under the grader's limits.
    #[arg(long, value_name = "PREVIOUS_COPY", conflicts_with = "check")]
    from: Option<PathBuf>,
    /// Cargo's target folder for `--check` and `--from`, reused across steps and runs
    /// [default: <workspace>/target/assignment-check, or assignment-carry].
    #[arg(long)]
    target_dir: Option<PathBuf>,
    /// With `--check`: write each chapter's `regions.toml` (the tests that fail when each region
    /// alone is a stub) from what the check measures, instead of comparing the two.
    #[arg(long, requires = "check")]
    update: bool,
}

/// The commands of `drt assignment` besides writing or checking a copy.
#[derive(Debug, clap::Subcommand)]
enum AssignmentCommand {
    /// In a hand-out: which functions are still to write, and how the chapter's tests fare,
    /// with the first failure's message (runs `cargo test -p <chapter>`).
    Status,
    /// Grade submissions in the instructor's workspace: each submission's bodies of the
    /// chapter's functions, grafted into a clean copy of this workspace and tested by its own
    /// tests, one point per function. This runs the students' code: its tests run under limits
    /// (wall and CPU time, memory, file size) in a temporary copy, and a submission is only read.
    Grade {
        /// The chapter to grade: its number (`02`).
        #[arg(long)]
        chapter: String,
        /// The folder of the results: `NAME/results.json` (Gradescope's format) per submission,
        /// and `class.csv`.
        #[arg(long)]
        out: PathBuf,
        /// The submissions: folders, each a hand-out with the student's work.
        #[arg(required_unless_present = "wrong")]
        submissions: Vec<PathBuf>,
        /// Instead of submissions, grade the chapter's plausible wrong solutions (its
        /// `wrong.toml`), and fail unless each compiles and costs its own function's point.
        #[arg(long, conflicts_with = "submissions")]
        wrong: bool,
        /// Seconds a submission's build, and then all its tests, may take.
        #[arg(long, default_value_t = 600)]
        timeout: u64,
        /// Seconds one test may take (and as many seconds of processor time per core): a test
        /// past it fails, and the others still run.
        #[arg(long, default_value_t = 120)]
        test_timeout: u64,
        /// GiB of memory each test process may use.
        #[arg(long, default_value_t = 8)]
        memory: u64,
        /// Cargo's target folder, shared by every submission
        /// [default: <workspace>/target/assignment-grade].
        #[arg(long)]
        target_dir: Option<PathBuf>,
    },
}

/// Writes the student copy, or runs the check, as `args` says.
///
/// # Errors
/// When the workspace or the chapter cannot be found, a marker is wrong, the copy cannot be
/// written, or (with `--check`) a requirement is violated.
pub fn run(args: Args) -> anyhow::Result<()> {
    let here = || std::env::current_dir().context("cannot read the current folder");
    match args.command {
        Some(AssignmentCommand::Status) => return handout::status(&find_root(&here()?)?),
        Some(AssignmentCommand::Grade {
            chapter,
            out,
            submissions,
            wrong,
            timeout,
            test_timeout,
            memory,
            target_dir,
        }) => {
            let root = find_root(&here()?)?;
            let mut chosen = select_chapters(&root, &chapter)?;
            if chosen.len() != 1 {
                anyhow::bail!("grade one chapter at a time: --chapter 02, not {chapter}");
            }
            let places = grade::Places {
                target_dir: match target_dir {
                    Some(dir) => absolute(&dir)?,
                    None => root.join("target").join("assignment-grade"),
                },
                out: absolute(&out)?,
                root,
            };
            let submissions: Vec<PathBuf> = submissions
                .iter()
                .map(|s| absolute(s))
                .collect::<anyhow::Result<_>>()?;
            let limits = grade::Limits {
                seconds: timeout,
                test_seconds: test_timeout,
                until_first_failure: false,
                memory_gib: memory,
            };
            if wrong {
                return self::wrong::check(&places, &chosen.remove(0), limits);
            }
            return grade::run(&places, &chosen.remove(0), &submissions, limits).map(|_| ());
        }
        None => {}
    }
    let chapter = args.chapter.as_deref().context("--chapter is required")?;
    let root = match &args.workspace {
        Some(path) => {
            let root = absolute(path)?;
            check_root(&root)?;
            root
        }
        None => find_root(&std::env::current_dir().context("cannot read the current folder")?)?,
    };
    let chapters = select_chapters(&root, chapter)?;
    let out = args.out.as_deref().map(absolute).transpose()?;
    // A week's copy holds no chapter after its own; `all` is every chapter, for self-study.
    let later: Vec<Chapter> = if chapter == "all" {
        Vec::new()
    } else {
        let week = chapters
            .last()
            .map(|c| c.number.clone())
            .unwrap_or_default();
        select_chapters(&root, "all")?
            .into_iter()
            .filter(|c| c.number > week)
            .collect()
    };
    if args.check {
        let target_dir = match &args.target_dir {
            Some(dir) => absolute(dir)?,
            None => root.join("target").join("assignment-check"),
        };
        let places = check::Places {
            root,
            out,
            target_dir,
            update: args.update,
        };
        return check::run(&places, &chapters);
    }
    let out = out.context("--out is required without --check")?;
    if args.book {
        student_book::check_prerequisites(&root)?;
    }
    let from = match &args.from {
        Some(_) if chapter == "all" => {
            anyhow::bail!("--from carries earlier chapters into a week's copy: give --chapter N")
        }
        Some(previous) => Some(Carry {
            previous: absolute(previous)?,
            target_dir: match &args.target_dir {
                Some(dir) => absolute(dir)?,
                None => root.join("target").join("assignment-carry"),
            },
        }),
        None => None,
    };
    copy::check_out_is_free(&out)?;
    let existed = out.exists();
    if let Err(error) = generate(&root, &chapters, &later, &out, args.hints, from.as_ref()) {
        // Nothing half-written stays: a copy that failed is no hand-out.
        remove_written(&out, existed);
        return Err(error);
    }
    if args.book {
        let (built, lines) = student_book::write(&out, &chapters)?;
        println!(
            "wrote the student's book, {}; no page shows any of the {lines} solution {} looked for",
            built.join("index.html").display(),
            readme::plural(lines, "line")
        );
    }
    Ok(())
}

/// Where `--from` carries the student's earlier chapters from, and where their tests build.
struct Carry {
    previous: PathBuf,
    target_dir: PathBuf,
}

/// Writes the copy with every region of `chapters` stubbed with `hints`, without the chapters
/// of `later` and, with `from`, with the student's own earlier chapters; and its README, the
/// student's. Then checks that no file of it holds a line of their solutions.
fn generate(
    root: &Path,
    chapters: &[Chapter],
    later: &[Chapter],
    out: &Path,
    hints: Hints,
    from: Option<&Carry>,
) -> anyhow::Result<()> {
    copy_workspace(root, out)?;
    leave_out_held_back(out)?;
    for chapter in chapters {
        write_chapter(out, chapter, Stubs::All(hints))?;
        copy::allow_what_stubs_leave_unused(out, &chapter.folder)?;
    }
    student_book::copy_figures(root, out)?;
    week::cut(out, later)?;
    if let Some(from) = from {
        let week = chapters
            .first()
            .map(|c| c.number.clone())
            .unwrap_or_default();
        let earlier: Vec<Chapter> = select_chapters(root, "all")?
            .into_iter()
            .filter(|c| c.number < week)
            .collect();
        let carried = carry::carry_over(&from.previous, out, &earlier, &from.target_dir)?;
        let numbers: Vec<&str> = carried.iter().map(|c| c.number.as_str()).collect();
        println!(
            "carried over the student's chapters {} from {}: their tests pass",
            if numbers.is_empty() {
                "(none held)".to_owned()
            } else {
                numbers.join(", ")
            },
            from.previous.display()
        );
    }
    let handout = Handout::of(root, chapters, hints)?;
    let marker = out.join(HANDOUT_MARKER);
    std::fs::write(&marker, handout.to_toml()?)
        .with_context(|| format!("cannot write {}", marker.display()))?;
    let workflow = out.join(classroom::WORKFLOW);
    if let Some(folder) = workflow.parent() {
        std::fs::create_dir_all(folder)
            .with_context(|| format!("cannot create {}", folder.display()))?;
    }
    std::fs::write(&workflow, classroom::workflow(&handout))
        .with_context(|| format!("cannot write {}", workflow.display()))?;
    // The copy's README is the student's; the workspace's own stays beside it.
    let readme = out.join("README.md");
    if readme.is_file() {
        let workspace = out.join("WORKSPACE.md");
        std::fs::rename(&readme, &workspace).with_context(|| {
            format!(
                "cannot move {} to {}",
                readme.display(),
                workspace.display()
            )
        })?;
    }
    std::fs::write(&readme, readme::assignment_readme(chapters, hints))
        .with_context(|| format!("cannot write {}", readme.display()))?;
    let hidden: Vec<Chapter> = chapters.iter().chain(later).cloned().collect();
    let looked_for = week::check_no_leaks(root, out, &hidden, later)?;
    println!("{}", readme::summary(chapters, &out.display().to_string()));
    println!(
        "{}; no file of it holds any of the {looked_for} solution {} looked for",
        week::held(chapters, later),
        readme::plural(looked_for, "line")
    );
    Ok(())
}

/// Removes what a failed [`generate`] wrote into `out`: the folder itself when it did not exist
/// before (`existed`), else its entries.
fn remove_written(out: &Path, existed: bool) {
    if !existed {
        let _ = std::fs::remove_dir_all(out);
    } else if let Ok(entries) = std::fs::read_dir(out) {
        for entry in entries.flatten() {
            let path = entry.path();
            let _ = if path.is_dir() {
                std::fs::remove_dir_all(&path)
            } else {
                std::fs::remove_file(&path)
            };
        }
    }
}

fn absolute(path: &Path) -> anyhow::Result<PathBuf> {
    std::path::absolute(path).with_context(|| format!("cannot resolve {}", path.display()))
}
