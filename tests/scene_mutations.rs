//! Seeded mutations of every shipped scene and mesh, run through `drt render` as a user would:
//! lines deleted, duplicated and truncated, values swapped for values of other types, a fourth
//! element added to a vector, bytes flipped, and numbers replaced by the extremes of a table.
//! Whatever the file now says, the command must end within its time with one of two outcomes:
//!
//! - exit 0 with a finite image and nothing else left in the folder, or
//! - exit 1 with one `error:` line that places the fault in the scene file (`scene.toml:L:C:`),
//!   and no image or temporary file left behind;
//!
//! never a panic, an abort, a signal or a hang. Where the mutation makes the file wrong for
//! certain (a key given twice, a vector of four numbers, a number no key of a scene accepts), the
//! outcome must be the refusal. The mutations are drawn from fixed seeds, so a failure names a
//! case that reproduces; as the scene format grows, its new keys are mutated too.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use drt_common::rng::{StreamRng, UnitInterval, stream_rng};

/// How long one render of an 8 × 6 image may take before it counts as a hang.
const TIMEOUT: Duration = Duration::from_secs(60);

/// Random mutations per file, and extreme numbers per file.
const RANDOM_PER_FILE: usize = 120;
const EXTREMES_PER_FILE: usize = 48;

/// Values of other types for `key = value` lines.
const OTHER_VALUES: &[&str] = &[
    "true",
    "\"x\"",
    "[]",
    "[1, 2]",
    "[1, 2, 3, 4]",
    "[1, 2, \"x\"]",
    "[[1, 2, 3]]",
    "{}",
    "{ a = 1 }",
    "-1",
    "0",
    "1979-05-27",
    "nan",
    "-inf",
];

/// Numbers that no key of a scene file accepts but a direction's (`normal`, `up`: any non-zero
/// length): not finite, beyond f32, beyond i64, or far beyond the supported range (as a float,
/// they are no count, seed or depth either).
const NOWHERE_VALID: &[&str] = &[
    "nan",
    "inf",
    "1e39",
    "1e20",
    "3.4e38",
    "-3.4e38",
    "99999999999999999999",
];

/// Numbers at and past the edges of what f32, u32 and the supported range hold.
const EXTREMES: &[&str] = &[
    "0",
    "-0.0",
    "1e-45",
    "1e-30",
    "1e-5",
    "-1",
    "1e6",
    "1000000.1",
    "-1e6",
    "65536",
    "65537",
    "8192",
    "1e20",
    "3.4e38",
    "-3.4e38",
    "1e39",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "99999999999999999999",
    "nan",
    "inf",
];

/// A shipped scene: its folder, and its file name there.
struct Shipped {
    folder: PathBuf,
    scene: String,
    /// The OBJ files it reads, relative to its folder.
    meshes: Vec<String>,
}

/// Every shipped scene of every chapter, with the meshes it names.
fn shipped_scenes() -> Vec<Shipped> {
    let chapters = Path::new(env!("CARGO_MANIFEST_DIR")).join("chapters");
    let mut scenes = Vec::new();
    let mut folders: Vec<PathBuf> = std::fs::read_dir(&chapters)
        .expect("the chapters folder")
        .map(|e| e.expect("an entry").path().join("scenes"))
        .filter(|p| p.is_dir())
        .collect();
    folders.sort();
    for folder in folders {
        let mut names: Vec<String> = std::fs::read_dir(&folder)
            .expect("a scenes folder")
            .filter_map(|e| {
                let name = e.expect("an entry").file_name().into_string().ok()?;
                name.ends_with(".toml").then_some(name)
            })
            .collect();
        names.sort();
        for scene in names {
            let text = std::fs::read_to_string(folder.join(&scene)).expect("a scene");
            let meshes = text
                .lines()
                .filter_map(|l| l.trim().strip_prefix("path = \""))
                .filter_map(|l| l.split('"').next().map(str::to_owned))
                .collect();
            scenes.push(Shipped {
                folder: folder.clone(),
                scene,
                meshes,
            });
        }
    }
    scenes
}

/// One mutated file and what was done to it.
struct Case {
    /// Which shipped scene.
    scene: usize,
    /// The file mutated, relative to the scene's folder.
    file: String,
    /// Its mutated bytes.
    bytes: Vec<u8>,
    /// What was done, for the failure message.
    what: String,
    /// Whether the mutation makes the file wrong for certain.
    must_refuse: bool,
}

/// A mutated file, what was done to it, and whether it must be refused.
type Mutation = (Vec<u8>, String, bool);

/// Whether byte `at` of `bytes` lies in a comment (after a `#` on its line).
fn in_comment(bytes: &[u8], at: usize) -> bool {
    let line_start = bytes[..at]
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    bytes[line_start..at].contains(&b'#')
}

/// Whether byte `at` of `bytes` lies on the line of a direction, which may have any length.
fn is_direction(bytes: &[u8], at: usize) -> bool {
    let line_start = bytes[..at]
        .iter()
        .rposition(|&b| b == b'\n')
        .map_or(0, |i| i + 1);
    let line = String::from_utf8_lossy(&bytes[line_start..at]).into_owned();
    let key = line.trim_start();
    key.starts_with("normal") || key.starts_with("up")
}

/// Whether `line` sets a key (`key = value`) outside a comment.
fn sets_a_key(line: &[u8]) -> bool {
    let text = String::from_utf8_lossy(line);
    let code = text.split('#').next().unwrap_or("");
    code.contains(" = ") && !code.trim_start().starts_with('[')
}

/// The lines of `bytes`, without their line feeds.
fn lines(bytes: &[u8]) -> Vec<Vec<u8>> {
    bytes.split(|&b| b == b'\n').map(<[u8]>::to_vec).collect()
}

/// `lines` joined by line feeds.
fn joined(lines: &[Vec<u8>]) -> Vec<u8> {
    lines.join(&b'\n')
}

/// A uniform index below `n` (n > 0).
fn below(rng: &mut StreamRng, n: usize) -> usize {
    ((rng.unit_f64() * n as f64) as usize).min(n - 1)
}

/// The byte ranges of the numbers in `bytes`: runs of digits, signs, points and exponents that
/// start with a digit (or a sign before one) and do not continue a name.
fn numbers(bytes: &[u8]) -> Vec<std::ops::Range<usize>> {
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            || (bytes[i] == b'-' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit));
        let continues_name =
            i > 0 && (bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_');
        if starts && !continues_name {
            let start = i;
            i += 1;
            while i < bytes.len()
                && matches!(bytes[i], b'0'..=b'9' | b'.' | b'e' | b'E' | b'+' | b'-')
            {
                i += 1;
            }
            found.push(start..i);
        } else {
            i += 1;
        }
    }
    found
}

/// One random mutation of `bytes`; `toml` says whether it is a scene file, where a duplicated
/// key and a four-number vector are wrong for certain.
fn mutate(bytes: &[u8], toml: bool, rng: &mut StreamRng) -> Mutation {
    let mut lines = lines(bytes);
    let i = below(rng, lines.len());
    let line = String::from_utf8_lossy(&lines[i]).into_owned();
    match below(rng, 6) {
        0 => {
            lines.remove(i);
            (
                joined(&lines),
                format!("deleted line {}: {line}", i + 1),
                false,
            )
        }
        1 => {
            let duplicate_key = toml && sets_a_key(&lines[i]);
            lines.insert(i, lines[i].clone());
            let what = format!("duplicated line {}: {line}", i + 1);
            (joined(&lines), what, duplicate_key)
        }
        2 => {
            let at = below(rng, lines[i].len().max(1));
            lines[i].truncate(at);
            let what = format!("cut line {} after {at} bytes: {line}", i + 1);
            (joined(&lines), what, false)
        }
        3 => {
            let value = OTHER_VALUES[below(rng, OTHER_VALUES.len())];
            let what = match line.split_once(" = ") {
                Some((key, _)) => {
                    lines[i] = format!("{key} = {value}").into_bytes();
                    format!("line {}: {key} = {value}", i + 1)
                }
                None => {
                    lines[i].extend_from_slice(value.as_bytes());
                    format!("appended {value} to line {}: {line}", i + 1)
                }
            };
            (joined(&lines), what, false)
        }
        4 if toml => {
            // A fourth element for a vector of three: the first such line from line i on.
            let is_vector = |k: &usize| {
                let text = String::from_utf8_lossy(&lines[*k]).into_owned();
                let code = text.split('#').next().unwrap_or("");
                code.contains("= [") && code.matches(',').count() == 2
            };
            let k = (0..lines.len())
                .map(|k| (i + k) % lines.len())
                .find(is_vector)
                .expect("a scene has vectors");
            let extended = String::from_utf8_lossy(&lines[k]).replacen(']', ", 0.0]", 1);
            lines[k] = extended.clone().into_bytes();
            (joined(&lines), format!("line {}: {extended}", k + 1), true)
        }
        _ => {
            let mut flipped = bytes.to_vec();
            let at = below(rng, flipped.len());
            let bit = below(rng, 8);
            flipped[at] ^= 1 << bit;
            (flipped, format!("flipped bit {bit} of byte {at}"), false)
        }
    }
}

/// `bytes` with a randomly chosen number replaced by a value of [`EXTREMES`] or
/// [`NOWHERE_VALID`]; in a scene file, a value of the second outside a comment must be refused.
fn extreme(bytes: &[u8], toml: bool, rng: &mut StreamRng) -> Mutation {
    let found = numbers(bytes);
    let range = found[below(rng, found.len())].clone();
    let k = below(rng, EXTREMES.len() + NOWHERE_VALID.len());
    let value = match EXTREMES.get(k) {
        Some(value) => value,
        None => NOWHERE_VALID[k - EXTREMES.len()],
    };
    let must_refuse = toml
        && k >= EXTREMES.len()
        && !in_comment(bytes, range.start)
        && !(is_direction(bytes, range.start) && value.parse::<f32>().is_ok_and(f32::is_finite));
    let mut out = bytes[..range.start].to_vec();
    out.extend_from_slice(value.as_bytes());
    out.extend_from_slice(&bytes[range.end..]);
    let line = bytes[..range.start].iter().filter(|&&b| b == b'\n').count() + 1;
    let old = String::from_utf8_lossy(&bytes[range]).into_owned();
    (out, format!("line {line}: {old} → {value}"), must_refuse)
}

/// Every case: for each shipped scene and each mesh it reads, random mutations and extremes.
fn cases(scenes: &[Shipped]) -> Vec<Case> {
    let mut cases = Vec::new();
    for (s, shipped) in scenes.iter().enumerate() {
        let files = std::iter::once(shipped.scene.clone()).chain(shipped.meshes.iter().cloned());
        for (f, file) in files.enumerate() {
            let bytes = std::fs::read(shipped.folder.join(&file)).expect("a shipped file");
            let mut rng = stream_rng(20_261_215, &[s as u64, f as u64]);
            let toml = file.ends_with(".toml");
            let mut mutated: Vec<Mutation> = (0..RANDOM_PER_FILE)
                .map(|_| mutate(&bytes, toml, &mut rng))
                .collect();
            mutated.extend((0..EXTREMES_PER_FILE).map(|_| extreme(&bytes, toml, &mut rng)));
            for (bytes, what, must_refuse) in mutated {
                cases.push(Case {
                    scene: s,
                    file: file.clone(),
                    bytes,
                    what,
                    must_refuse,
                });
            }
        }
    }
    cases
}

/// The files under `dir`, other than the scene's own inputs.
fn left_behind(dir: &Path, inputs: &[PathBuf]) -> Vec<PathBuf> {
    let mut found = Vec::new();
    let mut folders = vec![dir.to_path_buf()];
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder).expect("a readable folder") {
            let path = entry.expect("an entry").path();
            if path.is_dir() {
                folders.push(path);
            } else if !inputs.contains(&path) {
                found.push(path);
            }
        }
    }
    found
}

/// Runs one case in a folder of its own; `Err` says what went wrong.
fn run(case: &Case, shipped: &Shipped) -> Result<(), String> {
    let dir = tempfile::tempdir().map_err(|e| e.to_string())?;
    let mut inputs = Vec::new();
    for file in std::iter::once(&shipped.scene).chain(&shipped.meshes) {
        let target = dir.path().join(if *file == shipped.scene {
            "scene.toml"
        } else {
            file
        });
        std::fs::create_dir_all(target.parent().expect("a folder")).map_err(|e| e.to_string())?;
        let bytes = if *file == case.file {
            case.bytes.clone()
        } else {
            std::fs::read(shipped.folder.join(file)).map_err(|e| e.to_string())?
        };
        std::fs::write(&target, bytes).map_err(|e| e.to_string())?;
        inputs.push(target);
    }
    let args = [
        "render",
        "scene.toml",
        "--width",
        "8",
        "--height",
        "6",
        "--spp",
        "1",
        "--out",
        "out.exr",
        "--quiet",
    ];
    let mut child = Command::new(env!("CARGO_BIN_EXE_drt"))
        .args(args)
        .current_dir(dir.path())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| e.to_string())?;
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().map_err(|e| e.to_string())? {
            break status;
        }
        if start.elapsed() > TIMEOUT {
            let _ = child.kill();
            return Err(format!("no end after {TIMEOUT:?}"));
        }
        std::thread::sleep(Duration::from_millis(2));
    };
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().expect("piped"), &mut stderr)
        .map_err(|e| e.to_string())?;
    let image = dir.path().join("out.exr");
    let extra = left_behind(dir.path(), &inputs);
    match status.code() {
        Some(0) if case.must_refuse => Err("exit 0 for a file that is wrong for certain".into()),
        Some(0) => {
            if extra != [image.clone()] {
                return Err(format!("exit 0, but the folder holds {extra:?}"));
            }
            let pixels = image::open(&image)
                .map_err(|e| e.to_string())?
                .into_rgb32f();
            if let Some(p) = pixels.pixels().find(|p| !p.0.iter().all(|c| c.is_finite())) {
                return Err(format!("exit 0 with a non-finite pixel {p:?}"));
            }
            Ok(())
        }
        Some(1) => {
            let one_line = stderr.lines().count() == 1 && stderr.starts_with("error: ");
            if !one_line || !stderr.contains("scene.toml:") || stderr.contains("panicked") {
                return Err(format!("a refusal that does not place its fault: {stderr}"));
            }
            if !extra.is_empty() {
                return Err(format!("refused ({stderr}), but left {extra:?}"));
            }
            Ok(())
        }
        _ => Err(format!("ended with {status}: {stderr}")),
    }
}

#[test]
fn every_mutation_of_every_shipped_scene_and_mesh_ends_in_an_image_or_a_placed_error() {
    let scenes = shipped_scenes();
    // Chapter 03's scenes, of the first format, are among them (a week's hand-out before it
    // has none, and leaves this file out).
    let first = Path::new(env!("CARGO_MANIFEST_DIR")).join("chapters/03-antialiasing/scenes");
    assert!(
        scenes.len() >= 3
            && scenes.iter().any(|s| !s.meshes.is_empty())
            && scenes.iter().any(|s| s.folder == first),
        "the shipped scenes and their meshes are found"
    );
    let cases = cases(&scenes);
    let workers = std::thread::available_parallelism().map_or(2, usize::from);
    let failures: Vec<String> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers)
            .map(|w| {
                let (cases, scenes) = (&cases, &scenes);
                scope.spawn(move || {
                    let mine = cases.iter().skip(w).step_by(workers);
                    mine.filter_map(|case| {
                        let shipped = &scenes[case.scene];
                        run(case, shipped).err().map(|e| {
                            format!("{} / {}: {}: {e}", shipped.scene, case.file, case.what)
                        })
                    })
                    .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a worker"))
            .collect()
    });
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
