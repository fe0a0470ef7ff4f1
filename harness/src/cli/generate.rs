//! `harness gen`: one map of a family, from its options and a seed, as a scenario file (and,
//! with `--svg`, its picture).
//!
//! Design choice: a family's options are data (`families::Param`), so this command reads them
//! as `--name value` pairs checked against that table, and its help is generated from it,
//! instead of a hand-kept clap struct per family that could drift from the generator.

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, bail};
use families::{FAMILIES, Family};

/// What `harness gen FAMILY ...` asks for.
#[derive(Debug)]
pub struct GenRequest {
    /// The family.
    pub family: &'static Family,
    /// Its options as given, by name.
    pub given: Vec<(String, f64)>,
    /// The seed.
    pub seed: u64,
    /// The file to write (stdout when `None`).
    pub out: Option<PathBuf>,
    /// The scenario's name (default: the output's stem, or `FAMILY-SEED`).
    pub name: Option<String>,
    /// A picture of the map to write as well.
    pub svg: Option<PathBuf>,
}

/// Every family and its options, for `harness gen --help`.
pub fn help() -> String {
    let mut text = String::from(
        "Writes one map of a family as a scenario file, byte-identical for the same options and \
         seed.\n\nUsage: harness gen FAMILY [--OPTION VALUE]... --seed S [--out FILE] \
         [--name NAME] [--svg FILE]\n",
    );
    for family in &FAMILIES {
        text.push('\n');
        text.push_str(&family_help(family));
    }
    text
}

/// One family's options with their defaults and ranges.
pub fn family_help(family: &Family) -> String {
    let mut text = format!("{}: {}\n", family.name, family.about);
    for p in family.params {
        let flag = format!(
            "--{} <{}>",
            p.name.replace('_', "-"),
            if p.whole { "N" } else { "X" }
        );
        writeln!(
            text,
            "  {flag:<24} {} [default {}, {} to {}]",
            p.help, p.default, p.min, p.max
        )
        .unwrap();
    }
    text
}

/// Reads `FAMILY --option value ... --seed S [--out FILE] [--name NAME] [--svg FILE]` (also
/// `--option=value`).
pub fn parse(args: &[String]) -> anyhow::Result<GenRequest> {
    let Some((family, rest)) = args.split_first() else {
        bail!("name a family: {}", FAMILIES.map(|f| f.name).join(", "));
    };
    let family = families::find(family)?;
    let (mut given, mut seed, mut out, mut name, mut svg) = (Vec::new(), None, None, None, None);
    let mut tokens = rest.iter();
    while let Some(token) = tokens.next() {
        let Some(flag) = token.strip_prefix("--") else {
            bail!("unexpected {token:?}: options are --NAME VALUE");
        };
        let (key, value) = match flag.split_once('=') {
            Some((k, v)) => (k.to_string(), v.to_string()),
            None => {
                let value = tokens
                    .next()
                    .with_context(|| format!("--{flag} needs a value"))?;
                (flag.to_string(), value.clone())
            }
        };
        match key.as_str() {
            "seed" => {
                seed = Some(value.parse::<u64>().with_context(|| {
                    format!("--seed must be a whole number ≥ 0, got {value:?}")
                })?);
            }
            "out" => out = Some(PathBuf::from(value)),
            "name" => name = Some(value),
            "svg" => svg = Some(PathBuf::from(value)),
            _ => {
                let param = family.param(&key)?;
                let number = value
                    .parse::<f64>()
                    .with_context(|| format!("--{key} must be a number, got {value:?}"))?;
                given.push((param.name.to_string(), number));
            }
        }
    }
    let seed = seed.context("give --seed S: the same options and seed give the same map")?;
    Ok(GenRequest {
        family,
        given,
        seed,
        out,
        name,
        svg,
    })
}

/// Generates the requested map.
pub fn generate_map(request: &GenRequest) -> anyhow::Result<families::Generated> {
    let options = request.family.options(&request.given)?;
    let name = request.name.clone().unwrap_or_else(|| match &request.out {
        Some(path) => path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default(),
        None => format!("{}-{}", request.family.name, request.seed),
    });
    Ok(request.family.generate(&options, request.seed, &name)?)
}

/// `harness gen`: a family's map to `--out` or stdout; `--help` anywhere prints the families.
pub(super) fn generate(args: &[String], out: &mut impl std::io::Write) -> anyhow::Result<ExitCode> {
    if args.is_empty() || args.iter().any(|a| a == "--help" || a == "-h") {
        let help = match args.first().map(|f| families::find(f)) {
            Some(Ok(family)) => family_help(family),
            _ => help(),
        };
        write!(out, "{help}")?;
        return Ok(if args.is_empty() {
            ExitCode::FAILURE
        } else {
            ExitCode::SUCCESS
        });
    }
    let request = parse(args)?;
    let map = generate_map(&request)?;
    if let Some(svg) = &request.svg {
        report::charts::scenario_map(svg, &map.scenario.name, &map.scenario.problem)?;
    }
    let text = map.text;
    match &request.out {
        Some(path) => std::fs::write(path, &text)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => write!(out, "{text}")?,
    }
    Ok(ExitCode::SUCCESS)
}
