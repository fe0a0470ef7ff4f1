//! `docs/cli.md`'s synopsis is the binary's own: every command `harness --help` lists has a line
//! there and no other does, and each command's flags in the synopsis are exactly those its
//! `--help` gives (for `gen`, those of its usage line: a family's own options are written
//! `--OPTION`).

use std::collections::BTreeSet;
use std::process::Command;

/// `harness ARGS --help`'s text.
fn help(args: &[&str]) -> String {
    let out = Command::new(env!("CARGO_BIN_EXE_harness"))
        .args(args)
        .arg("--help")
        .output()
        .unwrap();
    assert!(out.status.success(), "harness {args:?} --help failed");
    String::from_utf8(out.stdout).unwrap()
}

/// The `--long-flags` of `text` (lower case, so placeholders such as `--OPTION` are not one),
/// `--help` and `--version` aside.
fn flags(text: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    for (at, _) in text.match_indices("--") {
        let name: String = text[at + 2..]
            .chars()
            .take_while(|c| c.is_ascii_lowercase() || *c == '-')
            .collect();
        let starts_word = at == 0 || !text[..at].ends_with(|c: char| c.is_alphanumeric());
        if starts_word && !name.is_empty() && !["help", "version"].contains(&name.as_str()) {
            found.insert(format!("--{name}"));
        }
    }
    found
}

/// The commands of `harness --help`, `help` aside.
fn commands() -> Vec<String> {
    let text = help(&[]);
    let listed = text.split("Commands:\n").nth(1).unwrap();
    let listed = listed.split("\n\n").next().unwrap();
    listed
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|c| *c != "help")
        .map(str::to_string)
        .collect()
}

/// Each synopsis entry of `docs/cli.md`: the command word and its text (continuation lines
/// included).
fn synopsis() -> Vec<(String, String)> {
    let page = include_str!("../../docs/cli.md");
    let block = page.split("```text\n").nth(1).unwrap();
    let block = block.split("```").next().unwrap();
    let mut entries: Vec<(String, String)> = Vec::new();
    for line in block.lines() {
        if let Some(rest) = line.strip_prefix("harness ") {
            let command = rest.split_whitespace().next().unwrap().to_string();
            entries.push((command, line.to_string()));
        } else if let Some(last) = entries.last_mut() {
            last.1.push('\n');
            last.1.push_str(line);
        }
    }
    entries
}

#[test]
fn the_synopsis_lists_exactly_the_binarys_commands() {
    let documented: BTreeSet<String> = synopsis().into_iter().map(|(c, _)| c).collect();
    let listed: BTreeSet<String> = commands().into_iter().collect();
    assert!(listed.len() >= 10, "found only {listed:?}");
    assert_eq!(documented, listed);
}

#[test]
fn the_synopsis_gives_each_command_its_flags() {
    let entries = synopsis();
    for command in commands() {
        let text: String = entries
            .iter()
            .filter(|(c, _)| *c == command)
            .map(|(_, t)| t.as_str())
            .collect::<Vec<_>>()
            .join("\n");
        let own = match command.as_str() {
            "export" | "import" => help(&[command.as_str(), "ompl"]),
            "gen" => help(&["gen"])
                .lines()
                .find(|l| l.starts_with("Usage:"))
                .unwrap()
                .to_string(),
            _ => help(&[command.as_str()]),
        };
        let (documented, given) = (flags(&text), flags(&own));
        assert_eq!(
            documented, given,
            "`harness {command}`: docs/cli.md's flags (left) against its --help (right)"
        );
    }
}
