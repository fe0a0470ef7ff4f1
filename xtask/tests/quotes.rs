//! Figures quoted from a report are the report's: every Markdown page outside a results folder
//! (README.md, results/README.md, docs/) writes a figure it takes from a report inside a quote
//! span, and this test holds each span to the report's text as committed.
//!
//! A span opens with `<!-- quote PATH -->` or `<!-- quote PATH: KEY -->` and closes with
//! `<!-- /quote -->`. Inside it, text in double quotes ("…") must appear in the report word for
//! word (whitespace aside); every other number must be in a cell of one of the report's table
//! rows that has a cell naming KEY, or, without a KEY, a number the report writes. So a stale
//! figure (0.13 where the report now says 0.089) or a rounded one (3.66 for 3.644) fails.

use std::path::{Path, PathBuf};

const OPEN: &str = "<!-- quote ";
const CLOSE: &str = "<!-- /quote -->";

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// The pages that quote reports.
fn quoting_pages(root: &Path) -> Vec<PathBuf> {
    let mut pages = vec![root.join("README.md"), root.join("results/README.md")];
    for entry in std::fs::read_dir(root.join("docs")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "md") {
            pages.push(path);
        }
    }
    pages.sort();
    pages
}

/// One quote span: the report it quotes, its row key, and its text.
struct Span<'a> {
    report: &'a str,
    key: Option<&'a str>,
    text: &'a str,
}

/// Every quote span of `page`, or what is malformed.
fn spans(page: &str) -> Result<Vec<Span<'_>>, String> {
    let mut out = Vec::new();
    let mut rest = page;
    while let Some(at) = rest.find(OPEN) {
        let head = &rest[at + OPEN.len()..];
        let end = head.find("-->").ok_or("a quote marker is not closed")?;
        let (target, body) = (head[..end].trim(), &head[end + 3..]);
        let close = body
            .find(CLOSE)
            .ok_or_else(|| format!("the quote of {target} has no {CLOSE}"))?;
        let (report, key) = match target.split_once(": ") {
            Some((report, key)) => (report.trim(), Some(key.trim())),
            None => (target, None),
        };
        out.push(Span {
            report,
            key,
            text: &body[..close],
        });
        rest = &body[close + CLOSE.len()..];
    }
    Ok(out)
}

/// Runs of whitespace as one space.
fn squeezed(text: &str) -> String {
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

/// The numbers written in `text`, as written: digits with an optional decimal part, in words
/// of digits, dots and dashes ("3.644-3.791" is two); a word with a letter in it is a name
/// ("forest-12", "2x"), not a number.
fn numbers(text: &str) -> Vec<&str> {
    let is_word = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-');
    text.split(|c: char| !is_word(c))
        .filter(|word| !word.contains(|c: char| c.is_ascii_alphabetic() || c == '_'))
        .flat_map(|word| word.split('-'))
        .map(|n| n.trim_matches('.'))
        .filter(|n| !n.is_empty() && n.split('.').count() <= 2)
        .filter(|n| n.split('.').all(|part| !part.is_empty()))
        .collect()
}

/// Text outside double quotes (straight or curly), and the quoted pieces.
fn split_quoted(text: &str) -> (String, Vec<String>) {
    let (mut outside, mut quoted, mut current) = (String::new(), Vec::new(), None::<String>);
    for c in text.chars() {
        match (c, current.as_mut()) {
            ('"' | '“', None) => current = Some(String::new()),
            ('"' | '”', Some(_)) => quoted.extend(current.take()),
            (c, Some(q)) => q.push(c),
            (c, None) => outside.push(c),
        }
    }
    (outside, quoted)
}

/// Whether a table cell names `key`: is it, bold or not, or begins with it and a space
/// ("**rrt-connect-dubins** (ours)").
fn names(cell: &str, key: &str) -> bool {
    let plain = cell.replace("**", "");
    plain == key || plain.starts_with(&format!("{key} "))
}

/// The cells of every table row of `report` that has a cell naming `key` ([`names`]).
fn row_cells<'a>(report: &'a str, key: &str) -> Vec<&'a str> {
    report
        .lines()
        .filter(|l| l.trim_start().starts_with('|'))
        .map(|l| l.split('|').map(|c| c.trim()).collect::<Vec<_>>())
        .filter(|cells| cells.iter().any(|c| names(c, key)))
        .flatten()
        .collect()
}

/// What in `span` disagrees with `report`'s text.
fn problems(span: &Span<'_>, report: &str) -> Vec<String> {
    let mut found = Vec::new();
    let (outside, quoted) = split_quoted(span.text);
    let whole = squeezed(report);
    for piece in quoted {
        if !whole.contains(&squeezed(&piece)) {
            found.push(format!(
                "\"{}\" is not in {}",
                squeezed(&piece),
                span.report
            ));
        }
    }
    let written: Vec<&str> = match span.key {
        Some(key) => row_cells(report, key)
            .into_iter()
            .flat_map(numbers)
            .collect(),
        None => numbers(report),
    };
    for number in numbers(&outside) {
        if !written.contains(&number) {
            let place = span
                .key
                .map_or(String::new(), |key| format!("'s rows of {key}"));
            found.push(format!("{number} is not in {}{place}", span.report));
        }
    }
    found
}

#[test]
fn every_quoted_figure_is_its_reports() {
    let root = root();
    let mut checked = 0;
    let mut wrong = Vec::new();
    for page in quoting_pages(&root) {
        let text = std::fs::read_to_string(&page).unwrap();
        let name = page.strip_prefix(&root).unwrap().display().to_string();
        let spans = spans(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        for span in &spans {
            let report = std::fs::read_to_string(root.join(span.report))
                .unwrap_or_else(|e| panic!("{name} quotes {}: {e}", span.report));
            checked += 1;
            wrong.extend(
                problems(span, &report)
                    .into_iter()
                    .map(|p| format!("{name}: {p}")),
            );
        }
    }
    assert!(checked >= 4, "only {checked} quotes found");
    assert!(wrong.is_empty(), "{wrong:#?}");
}

#[test]
fn a_stale_or_rounded_figure_fails_and_the_reports_own_pass() {
    let report = "On forest-12 it \"found paths\" quickly.\n\n\
                  | scenario | planner | cpu (ms) |\n| --- | --- | ---: |\n\
                  | forest-12-dubins | rrt-connect-dubins | 0.089 |\n\
                  | forest-12-dubins | rrt-dubins | 0.13 |\n";
    let page = |text: &str| format!("<!-- quote r.md: rrt-connect-dubins -->{text}<!-- /quote -->");
    let check = |text: &str| {
        let page = page(text);
        let spans = spans(&page).unwrap();
        problems(&spans[0], report)
    };
    assert!(check("needed 0.089 ms (\"found paths\")").is_empty());
    // The figure of another row, a stale figure, a rounded one, a misquote.
    assert_eq!(check("needed 0.13 ms").len(), 1);
    assert_eq!(check("needed 0.09 ms").len(), 1);
    assert_eq!(check("it \"found paths fast\"").len(), 1);
    assert!(spans("<!-- quote r.md -->no end").is_err());
    assert_eq!(
        numbers("3.644-3.791, ρ = 1, 200 trials, 2x, forest-12"),
        ["3.644", "3.791", "1", "200"]
    );
}
