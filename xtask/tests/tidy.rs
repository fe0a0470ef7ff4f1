//! Tidiness the compiler does not check, over every file of the repository: every Rust module
//! opens with a `//!` paragraph saying what it is for; no Rust line is longer than 100
//! characters; every repository file a comment, a doc or a Markdown page names exists; the
//! crates' dependencies `docs/architecture.md` states are their manifests'; the README stays a
//! front door of at most 200 lines.

use std::path::{Path, PathBuf};

const MAX_LINE: usize = 100;

/// The top-level folders a path named in a comment or document may start with.
const TOP_LEVEL: [&str; 7] = [
    "crates",
    "docs",
    "examples",
    "harness",
    "results",
    "scenarios",
    "xtask",
];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Every file under `dir` (relative to the repository), build output and git's folder aside.
fn files_under(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.is_dir() {
            if name != "target" && !name.starts_with('.') {
                files_under(&path, out);
            }
        } else {
            out.push(path);
        }
    }
}

fn repository_files() -> Vec<PathBuf> {
    let mut files = Vec::new();
    files_under(&root(), &mut files);
    files.sort();
    files
}

fn with_extension<'a>(files: &'a [PathBuf], ext: &'a str) -> impl Iterator<Item = &'a PathBuf> {
    files
        .iter()
        .filter(move |p| p.extension().is_some_and(|e| e == ext))
}

#[test]
fn every_module_opens_with_its_purpose() {
    let files = repository_files();
    let rust: Vec<&PathBuf> = with_extension(&files, "rs").collect();
    assert!(rust.len() > 50, "found {} Rust files", rust.len());
    let missing: Vec<String> = rust
        .iter()
        .filter(|p| !std::fs::read_to_string(p).unwrap().starts_with("//!"))
        .map(|p| p.display().to_string())
        .collect();
    assert!(missing.is_empty(), "no `//!` at the top of {missing:#?}");
}

#[test]
fn no_rust_line_is_longer_than_100_characters() {
    let files = repository_files();
    let mut long = Vec::new();
    for path in with_extension(&files, "rs") {
        for (n, line) in std::fs::read_to_string(path).unwrap().lines().enumerate() {
            let width = line.chars().count();
            if width > MAX_LINE {
                long.push(format!("{}:{}: {width} characters", path.display(), n + 1));
            }
        }
    }
    assert!(long.is_empty(), "{long:#?}");
}

/// The repository paths named in `text`: a top-level folder, then path characters, ending in a
/// file extension (`docs/formats.md`, `crates/judge/src/validity.rs`). A pattern (`<name>`, `*`)
/// ends the name before it, so it is not taken for a path.
fn named_paths(text: &str) -> Vec<String> {
    let mut found = Vec::new();
    let bytes = text.as_bytes();
    for top in TOP_LEVEL {
        let needle = format!("{top}/");
        let mut from = 0;
        while let Some(at) = text[from..].find(&needle) {
            let start = from + at;
            from = start + needle.len();
            let before = start.checked_sub(1).map(|i| bytes[i]);
            if before
                .is_some_and(|b| b.is_ascii_alphanumeric() || b == b'/' || b == b'_' || b == b'-')
            {
                continue;
            }
            let end = text[start..]
                .find(|c: char| !(c.is_ascii_alphanumeric() || "/._-".contains(c)))
                .map_or(text.len(), |e| start + e);
            let name = text[start..end].trim_end_matches('.');
            let has_extension = name
                .rsplit('/')
                .next()
                .is_some_and(|last| last.contains('.') && !last.starts_with('.'));
            let followed_by_pattern = text[end..].starts_with(['<', '*', '{']);
            if has_extension && !followed_by_pattern {
                found.push(name.to_string());
            }
        }
    }
    found
}

#[test]
fn every_file_named_exists() {
    let root = root();
    let files = repository_files();
    let mut checked = 0;
    let mut missing = Vec::new();
    let texts = ["rs", "md", "toml"]
        .into_iter()
        .flat_map(|ext| with_extension(&files, ext).collect::<Vec<_>>());
    for path in texts {
        let text = std::fs::read_to_string(path).unwrap();
        for name in named_paths(&text) {
            checked += 1;
            if !root.join(&name).exists() {
                missing.push(format!("{} names {name}", path.display()));
            }
        }
    }
    assert!(checked > 20, "only {checked} names checked");
    assert!(missing.is_empty(), "{missing:#?}");
}

#[test]
fn names_are_found_in_prose_and_patterns_are_not() {
    let text = "see `docs/formats.md`, crates/judge/src/validity.rs; not scenarios/<name>.toml, \
                crates/*/tests/x.rs, results/ alone, or harness/tests/ (a folder).";
    assert_eq!(
        named_paths(text),
        ["crates/judge/src/validity.rs", "docs/formats.md"]
    );
}

/// The crates of the workspace, by package name, with their manifests.
fn workspace_crates() -> Vec<(String, toml::Table)> {
    let root = root();
    let workspace: toml::Table =
        toml::from_str(&std::fs::read_to_string(root.join("Cargo.toml")).unwrap()).unwrap();
    workspace["workspace"]["members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            let manifest = root.join(m.as_str().unwrap()).join("Cargo.toml");
            let table: toml::Table =
                toml::from_str(&std::fs::read_to_string(manifest).unwrap()).unwrap();
            let name = table["package"]["name"].as_str().unwrap().to_string();
            (name, table)
        })
        .collect()
}

/// `docs/architecture.md` names each crate's dependencies among ours as `**name** (a, b)` (or
/// "depends on nothing of ours"); they must be its manifest's.
#[test]
fn the_architectures_dependencies_are_the_manifests() {
    let crates = workspace_crates();
    let ours: Vec<&str> = crates.iter().map(|(n, _)| n.as_str()).collect();
    let text = std::fs::read_to_string(root().join("docs/architecture.md")).unwrap();
    let mut checked = 0;
    let mut wrong = Vec::new();
    let mut rest = text.as_str();
    while let Some(open) = rest.find("**").map(|at| at + 2) {
        let Some(close) = rest[open..].find("**").map(|c| open + c) else {
            break;
        };
        let names: Vec<&str> = rest[open..close].split(", ").collect();
        let after = &rest[close + 2..];
        rest = after;
        let said: Option<Vec<&str>> = if after.starts_with(" depends on nothing of ours") {
            Some(Vec::new())
        } else if let Some(list) = after.strip_prefix(" (") {
            let list = &list[..list.find(')').unwrap_or(0)];
            let list = list.split(':').next().unwrap_or("");
            Some(list.split(", ").map(str::trim).collect())
        } else {
            None
        };
        let Some(mut said) = said else { continue };
        if !names.iter().all(|n| ours.contains(n)) || !said.iter().all(|d| ours.contains(d)) {
            continue;
        }
        said.sort_unstable();
        for name in names {
            let manifest = &crates.iter().find(|(n, _)| n == name).unwrap().1;
            let mut deps: Vec<&str> = manifest
                .get("dependencies")
                .and_then(toml::Value::as_table)
                .map(|t| {
                    t.keys()
                        .map(String::as_str)
                        .filter(|d| ours.contains(d))
                        .collect()
                })
                .unwrap_or_default();
            deps.sort_unstable();
            checked += 1;
            if deps != said {
                wrong.push(format!(
                    "{name}: the doc says {said:?}, Cargo.toml has {deps:?}"
                ));
            }
        }
    }
    assert!(
        checked >= 10,
        "only {checked} crates' dependencies found in the doc"
    );
    assert!(wrong.is_empty(), "{wrong:#?}");
}

/// The README is the front door: at most 200 lines, everything else in `docs/`.
#[test]
fn the_readme_is_a_front_door() {
    let text = std::fs::read_to_string(root().join("README.md")).unwrap();
    let lines = text.lines().count();
    assert!(
        lines <= 200,
        "README.md has {lines} lines; move detail to docs/"
    );
    for page in [
        "docs/cli.md",
        "docs/formats.md",
        "docs/guarantees.md",
        "docs/cluster.md",
    ] {
        assert!(
            text.contains(&format!("]({page})")),
            "README.md links no {page}"
        );
    }
}
