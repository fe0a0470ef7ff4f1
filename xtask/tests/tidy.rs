//! Tidiness the compiler does not check, over every file of the repository: every Rust module
//! opens with a `//!` paragraph saying what it is for; no Rust line is longer than 100
//! characters; every repository file a comment, a doc or a Markdown page names exists; the
//! crates' dependencies `docs/architecture.md` states are their manifests'; the README stays a
//! front door of at most 200 lines; no source file passes 800 lines; no two modules of a crate
//! name each other round a circle.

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

/// The modules of one crate's `src/`, by path (`""` for the root, `run::tables`), each with its
/// code: tests and comments removed.
fn crate_modules(src: &Path) -> Vec<(String, String)> {
    let mut files = Vec::new();
    files_under(src, &mut files);
    let mut modules = Vec::new();
    for file in files
        .iter()
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
    {
        let relative = file.strip_prefix(src).unwrap().with_extension("");
        let mut parts: Vec<String> = relative
            .components()
            .map(|c| c.as_os_str().to_string_lossy().into_owned())
            .collect();
        if matches!(
            parts.last().map(String::as_str),
            Some("lib" | "main" | "mod")
        ) {
            parts.pop();
        }
        let text = std::fs::read_to_string(file).unwrap();
        let text = text.split("#[cfg(test)]\nmod tests").next().unwrap();
        let code: Vec<&str> = text
            .lines()
            .map(|l| l.split("//").next().unwrap())
            .collect();
        modules.push((parts.join("::"), code.join("\n")));
    }
    modules
}

/// `use a::{b, c::{d, e}}` as the paths `a::b`, `a::c::d`, `a::c::e`.
fn expand_use(prefix: &str, body: &str, out: &mut Vec<String>) {
    let (mut depth, mut item) = (0, String::new());
    let mut items = Vec::new();
    for c in body.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        if c == ',' && depth == 0 {
            items.push(std::mem::take(&mut item));
        } else {
            item.push(c);
        }
    }
    items.push(item);
    for item in items.iter().map(|i| i.trim()).filter(|i| !i.is_empty()) {
        match item.split_once("::{") {
            Some((head, rest)) => {
                let inner = rest.strip_suffix('}').unwrap_or(rest);
                expand_use(&format!("{prefix}::{head}"), inner, out);
            }
            None => out.push(format!("{prefix}::{item}")),
        }
    }
}

/// Every `crate::...` and `super::...` path a module's code names, braces expanded.
fn module_paths(code: &str) -> Vec<String> {
    let mut paths = Vec::new();
    let mut rest = code;
    while let Some(at) = rest.find("use ") {
        rest = &rest[at + 4..];
        let Some(end) = rest.find(';') else { break };
        let statement = &rest[..end];
        if let Some((prefix, body)) = statement.split_once("::{") {
            let body = body.strip_suffix('}').unwrap_or(body);
            expand_use(prefix.trim(), body, &mut paths);
        }
    }
    for root in ["crate::", "super::"] {
        for (at, _) in code.match_indices(root) {
            let path: String = code[at..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
                .collect();
            paths.push(path);
        }
    }
    paths
}

/// The items a module defines itself (`fn`, `struct`, ... at the start of a line).
fn defined_items(code: &str) -> Vec<String> {
    let kinds = [
        "fn ", "struct ", "enum ", "const ", "type ", "trait ", "static ",
    ];
    code.lines()
        .filter_map(|line| {
            let line = line.trim_start();
            let line = ["pub(crate) ", "pub(super) ", "pub "]
                .iter()
                .find_map(|p| line.strip_prefix(p))
                .unwrap_or(line);
            let rest = kinds.iter().find_map(|k| line.strip_prefix(k))?;
            Some(
                rest.chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect(),
            )
        })
        .collect()
}

/// The module graph of one crate: which module names which (by `crate::`, `super::` and a
/// `use child::` of its own children).
fn module_graph(src: &Path) -> (Vec<String>, Vec<Vec<usize>>) {
    let modules = crate_modules(src);
    let names: Vec<String> = modules.iter().map(|(n, _)| n.clone()).collect();
    let items: Vec<Vec<String>> = modules.iter().map(|(_, c)| defined_items(c)).collect();
    let find = |path: &str| names.iter().position(|n| n == path);
    let mut edges = vec![Vec::new(); names.len()];
    for (i, (name, code)) in modules.iter().enumerate() {
        let parent = name.rsplit_once("::").map_or("", |(p, _)| p);
        for path in module_paths(code) {
            let (base, rest) = match path.split_once("::") {
                Some(("crate", rest)) => ("", rest),
                Some(("super", rest)) => (parent, rest),
                _ => continue,
            };
            let parts: Vec<&str> = rest.split("::").filter(|p| !p.is_empty()).collect();
            let module = (1..=parts.len()).rev().find_map(|k| {
                let joined = parts[..k].join("::");
                find(&if base.is_empty() {
                    joined
                } else {
                    format!("{base}::{joined}")
                })
            });
            let module = module.or_else(|| {
                let owner = find(base)?;
                items[owner]
                    .iter()
                    .any(|it| Some(it.as_str()) == parts.first().copied())
                    .then_some(owner)
            });
            if let Some(j) = module.filter(|&j| j != i) {
                edges[i].push(j);
            }
        }
        for line in code.lines().filter_map(|l| l.strip_prefix("use ")) {
            let child = line.split("::").next().unwrap();
            let path = if name.is_empty() {
                child.to_string()
            } else {
                format!("{name}::{child}")
            };
            if let Some(j) = find(&path) {
                edges[i].push(j);
            }
        }
    }
    (names, edges)
}

/// The groups of modules that name each other round a circle (Tarjan's strongly connected
/// components of more than one module).
fn circles(edges: &[Vec<usize>]) -> Vec<Vec<usize>> {
    struct Search<'a> {
        edges: &'a [Vec<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        stack: Vec<usize>,
        on_stack: Vec<bool>,
        next: usize,
        found: Vec<Vec<usize>>,
    }
    impl Search<'_> {
        fn visit(&mut self, v: usize) {
            self.index[v] = Some(self.next);
            self.low[v] = self.next;
            self.next += 1;
            self.stack.push(v);
            self.on_stack[v] = true;
            for &w in &self.edges[v] {
                match self.index[w] {
                    None => {
                        self.visit(w);
                        self.low[v] = self.low[v].min(self.low[w]);
                    }
                    Some(iw) if self.on_stack[w] => self.low[v] = self.low[v].min(iw),
                    Some(_) => {}
                }
            }
            if Some(self.low[v]) == self.index[v] {
                let mut group = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack[w] = false;
                    group.push(w);
                    if w == v {
                        break;
                    }
                }
                if group.len() > 1 {
                    self.found.push(group);
                }
            }
        }
    }
    let n = edges.len();
    let mut search = Search {
        edges,
        index: vec![None; n],
        low: vec![0; n],
        stack: Vec::new(),
        on_stack: vec![false; n],
        next: 0,
        found: Vec::new(),
    };
    for v in 0..n {
        if search.index[v].is_none() {
            search.visit(v);
        }
    }
    search.found
}

/// The detector itself finds a circle where there is one.
#[test]
fn a_circle_of_modules_is_found() {
    let dir = std::env::temp_dir().join(format!("tidy-circles-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("run")).unwrap();
    let write = |name: &str, text: &str| std::fs::write(dir.join(name), text).unwrap();
    write("lib.rs", "//! x\nmod a;\nmod run;\npub fn shared() {}\n");
    write("a.rs", "//! x\nuse crate::run::{self, Thing};\n");
    write(
        "run/mod.rs",
        "//! x\nmod tables;\nuse tables::Row;\npub struct Thing;\n",
    );
    write(
        "run/tables.rs",
        "//! x\nuse super::Thing; // crate::a in a comment\npub struct Row;\n",
    );
    let (names, edges) = module_graph(&dir);
    let found: Vec<Vec<&str>> = circles(&edges)
        .iter()
        .map(|g| {
            let mut g: Vec<&str> = g.iter().map(|&i| names[i].as_str()).collect();
            g.sort_unstable();
            g
        })
        .collect();
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(found, [vec!["run", "run::tables"]]);
}

/// No module of a crate names another that (through others) names it back.
#[test]
fn no_circle_between_modules_of_a_crate() {
    let root = root();
    let mut sources: Vec<PathBuf> = ["harness/src", "xtask/src"]
        .iter()
        .map(|p| root.join(p))
        .collect();
    for parent in ["crates", "examples"] {
        for entry in std::fs::read_dir(root.join(parent)).unwrap() {
            let src = entry.unwrap().path().join("src");
            if src.is_dir() {
                sources.push(src);
            }
        }
    }
    assert!(sources.len() >= 15, "found {} crates", sources.len());
    let mut found = Vec::new();
    for src in &sources {
        let (names, edges) = module_graph(src);
        for group in circles(&edges) {
            let mut group: Vec<&str> = group.iter().map(|&i| names[i].as_str()).collect();
            group.sort_unstable();
            found.push(format!("{}: {group:?}", src.display()));
        }
    }
    assert!(
        found.is_empty(),
        "modules naming each other round a circle: {found:#?}"
    );
}

/// No Rust source file is longer than 800 lines: past that, a module is doing two jobs.
#[test]
fn no_rust_file_is_longer_than_800_lines() {
    let files = repository_files();
    let long: Vec<String> = with_extension(&files, "rs")
        .filter_map(|path| {
            let lines = std::fs::read_to_string(path).unwrap().lines().count();
            (lines > 800).then(|| format!("{}: {lines} lines", path.display()))
        })
        .collect();
    assert!(long.is_empty(), "{long:#?}");
}
