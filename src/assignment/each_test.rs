//! A chapter's tests run one process each, each under its own limits, so that a submission's loop
//! or huge allocation fails the tests that reach it and no others.
//!
//! Cargo builds the test binaries (`--no-run`, with JSON messages that name them); each binary
//! lists its tests (`--list --format terse`) and runs one of them at a time (`--exact NAME`), in
//! the package's folder as `cargo test` would, with a wall-clock limit, and with `ulimit` limits
//! on its memory, processor time and the size of the files it writes.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use anyhow::Context;

/// The limits of each test's process.
#[derive(Debug, Clone, Copy)]
pub struct TestLimits {
    /// Wall-clock seconds, and as many seconds of processor time per core.
    pub seconds: u64,
    /// Memory (address space), in GiB.
    pub memory_gib: u64,
}

/// How one test ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TestOutcome {
    /// Its name, as its binary lists it (`thin_lens::every_ray_meets_its_focal_point`).
    pub name: String,
    /// Whether it passed.
    pub passed: bool,
    /// Why not: the first lines of its panic's message, or the limit it ran into.
    pub message: String,
}

/// The test binaries of `package` that cargo built, from the JSON messages of
/// `cargo test --no-run --message-format json-render-diagnostics`.
#[must_use]
pub fn test_binaries(messages: &str) -> Vec<PathBuf> {
    messages
        .lines()
        .filter_map(|line| serde_json::from_str::<serde_json::Value>(line).ok())
        .filter(|m| m["reason"] == "compiler-artifact" && m["profile"]["test"] == true)
        .filter_map(|m| m["executable"].as_str().map(PathBuf::from))
        .collect()
}

/// Every test of every binary in `binaries`, listed in `folder` (the package's): the binary that
/// holds it and its name.
///
/// # Errors
/// When a binary cannot be run or does not list its tests.
pub fn list_all(binaries: &[PathBuf], folder: &Path) -> anyhow::Result<Vec<(PathBuf, String)>> {
    let mut tests = Vec::new();
    for binary in binaries {
        tests.extend(
            list(binary, folder)?
                .into_iter()
                .map(|name| (binary.clone(), name)),
        );
    }
    Ok(tests)
}

/// Runs each of `tests` (a binary and a test's name) alone, in `folder`, with the environment
/// variables `env`, each under `limits`, until `deadline`: the tests left then are failed as not
/// run. With `until_failure`, no test starts after the first failure.
///
/// # Errors
/// When a binary cannot be run.
pub fn run_each(
    tests: &[(&Path, &str)],
    folder: &Path,
    env: &[(&str, &str)],
    limits: TestLimits,
    deadline: Instant,
    until_failure: bool,
) -> anyhow::Result<Vec<TestOutcome>> {
    // As many tests at a time as there are cores, as `cargo test` runs them: most are
    // single-threaded.
    let workers = std::thread::available_parallelism().map_or(1, usize::from);
    let next = AtomicUsize::new(0);
    let failed = AtomicBool::new(false);
    let slots: Vec<Mutex<Option<anyhow::Result<TestOutcome>>>> =
        tests.iter().map(|_| Mutex::new(None)).collect();
    std::thread::scope(|scope| {
        for _ in 0..workers {
            scope.spawn(|| {
                loop {
                    let index = next.fetch_add(1, Ordering::Relaxed);
                    if index >= tests.len() || (until_failure && failed.load(Ordering::Relaxed)) {
                        break;
                    }
                    let (binary, name) = tests[index];
                    let outcome = if Instant::now() >= deadline {
                        Ok(TestOutcome {
                            name: name.to_owned(),
                            passed: false,
                            message: "not run: the submission's time for its tests ran out"
                                .to_owned(),
                        })
                    } else {
                        run_one(binary, folder, name, env, limits, deadline)
                    };
                    if outcome.as_ref().map_or(true, |o| !o.passed) {
                        failed.store(true, Ordering::Relaxed);
                    }
                    if let Ok(mut slot) = slots[index].lock() {
                        *slot = Some(outcome);
                    }
                }
            });
        }
    });
    let mut outcomes = Vec::new();
    for slot in slots {
        if let Some(outcome) = slot.into_inner().ok().flatten() {
            outcomes.push(outcome?);
        }
    }
    Ok(outcomes)
}

/// The tests of `binary`, by name.
fn list(binary: &Path, folder: &Path) -> anyhow::Result<Vec<String>> {
    let output = Command::new(binary)
        .args(["--list", "--format", "terse"])
        .current_dir(folder)
        .stdin(Stdio::null())
        .output()
        .with_context(|| format!("cannot run {}", binary.display()))?;
    if !output.status.success() {
        anyhow::bail!("{} does not list its tests", binary.display());
    }
    Ok(String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|l| l.strip_suffix(": test"))
        .map(str::to_owned)
        .collect())
}

/// Runs the test `name` of `binary` alone, under `limits`, stopped at `deadline` at the latest.
fn run_one(
    binary: &Path,
    folder: &Path,
    name: &str,
    env: &[(&str, &str)],
    limits: TestLimits,
    deadline: Instant,
) -> anyhow::Result<TestOutcome> {
    // A test may keep every core busy (the renders do): processor time for all of them.
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get() as u64);
    let script = format!(
        "ulimit -v {}; ulimit -t {}; ulimit -f {}; exec \"$0\" --exact \"$1\" --test-threads=1",
        limits.memory_gib * 1024 * 1024,
        limits.seconds * cores,
        1024 * 1024
    );
    let mut command = Command::new("sh");
    command
        .args(["-c", &script])
        .arg(binary)
        .arg(name)
        .current_dir(folder)
        .env("CARGO_MANIFEST_DIR", folder)
        // A failure's message, not the frames of the panic; snapshots are compared, never written.
        .env("RUST_BACKTRACE", "0")
        .env("INSTA_UPDATE", "no")
        .envs(env.iter().copied());
    let stop = deadline.min(Instant::now() + Duration::from_secs(limits.seconds));
    let (status, output) =
        run_until(command, stop).with_context(|| format!("cannot run {}", binary.display()))?;
    let (passed, message) = match status {
        None => (false, format!("did not finish within {} s", limits.seconds)),
        Some(status) if status.success() => (true, String::new()),
        Some(status) => {
            let message = panic_message(&output, name);
            if message.is_empty() {
                // Killed by a limit (processor time, memory) or a signal, with no panic.
                (
                    false,
                    format!("ended with {status}, past a limit or aborted"),
                )
            } else {
                (false, message)
            }
        }
    };
    Ok(TestOutcome {
        name: name.to_owned(),
        passed,
        message,
    })
}

/// The first lines of the panic's message of `test` in its binary's `output`.
#[must_use]
pub fn panic_message(output: &str, test: &str) -> String {
    let header = format!("---- {test} stdout ----");
    let lines: Vec<&str> = output
        .lines()
        .skip_while(|l| *l != header)
        .skip(1)
        .skip_while(|l| !l.contains("panicked at"))
        .skip(1)
        .take_while(|l| {
            !l.is_empty() && !l.starts_with("note:") && !l.starts_with("stack backtrace")
        })
        .take(6)
        .collect();
    lines.join("\n")
}

/// Runs `command` with its standard output and error read together, and kills it at `stop`.
/// Returns its status, none when it was killed, and what it wrote.
///
/// # Errors
/// When it cannot be started or waited for.
pub fn run_until(
    mut command: Command,
    stop: Instant,
) -> std::io::Result<(Option<std::process::ExitStatus>, String)> {
    let mut child = command
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()?;
    let readers = [
        child.stdout.take().map(read_all),
        child.stderr.take().map(read_all),
    ];
    let status = loop {
        if let Some(status) = child.try_wait()? {
            break Some(status);
        }
        if Instant::now() > stop {
            let _ = child.kill();
            let _ = child.wait();
            break None;
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let mut output = String::new();
    for reader in readers.into_iter().flatten() {
        output.push_str(&reader.join().unwrap_or_default());
    }
    Ok((status, output))
}

/// Reads a child's pipe to the end on a thread of its own.
fn read_all(mut pipe: impl std::io::Read + Send + 'static) -> std::thread::JoinHandle<String> {
    std::thread::spawn(move || {
        let mut text = String::new();
        let mut bytes = Vec::new();
        if pipe.read_to_end(&mut bytes).is_ok() {
            text = String::from_utf8_lossy(&bytes).into_owned();
        }
        text
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_test_binaries_are_the_artifacts_of_the_test_profile() {
        let messages = r#"{"reason":"compiler-artifact","profile":{"test":false},"executable":"/t/debug/ch01"}
{"reason":"compiler-artifact","profile":{"test":true},"executable":"/t/debug/deps/ch01-abc"}
{"reason":"compiler-artifact","profile":{"test":true},"executable":null}
{"reason":"build-finished","success":true}
not JSON"#;
        assert_eq!(
            test_binaries(messages),
            [PathBuf::from("/t/debug/deps/ch01-abc")]
        );
    }
}
