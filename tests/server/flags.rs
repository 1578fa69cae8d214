//! The README's flag tables against `clayd --help`: every flag the binary
//! takes is in a table, every table row is a flag the binary takes, with
//! the same environment variable and default.

use std::collections::BTreeMap;
use std::process::Command;

/// A flag as `--help` shows it: its environment variable and default.
#[derive(Debug, Default, PartialEq)]
struct Shown {
    env: Option<String>,
    default: Option<String>,
}

/// `clayd --help`, flag by flag.
fn help() -> BTreeMap<String, Shown> {
    let out = Command::new(env!("CARGO_BIN_EXE_clayd")).arg("--help").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut flags = BTreeMap::new();
    let mut current: Option<String> = None;
    for line in text.lines() {
        let t = line.trim_start();
        if let Some(rest) = t.strip_prefix("--") {
            let name = rest.split([' ', '=']).next().unwrap().to_string();
            current = Some(name.clone());
            flags.insert(name, Shown::default());
        } else if t.starts_with('-') {
            // `-h, --help`, `-V, --version`.
            current = None;
        }
        let Some(name) = &current else { continue };
        let shown = flags.get_mut(name).unwrap();
        if let Some(env) = line.split("[env: ").nth(1) {
            shown.env = Some(env.split(['=', ']']).next().unwrap().to_string());
        }
        if let Some(default) = line.split("[default: ").nth(1) {
            shown.default = Some(default.split(']').next().unwrap().to_string());
        }
    }
    flags
}

/// A README default as `--help` writes it: `2^25`, `64 MiB`, `100 000`
/// and `1000` as numbers; `off`, `none …` and prose as no default.
fn normalise(readme: &str) -> Option<String> {
    let s = readme.trim().trim_matches('`');
    if let Some((base, exp)) = s.split_once('^') {
        return Some(base.parse::<u64>().ok()?.pow(exp.parse().ok()?).to_string());
    }
    for (unit, factor) in [(" KiB", 1u64 << 10), (" MiB", 1 << 20)] {
        if let Some(n) = s.strip_suffix(unit) {
            return Some((n.parse::<u64>().ok()? * factor).to_string());
        }
    }
    let digits = s.replace(' ', "");
    if digits.chars().all(|c| c.is_ascii_digit()) {
        return Some(digits);
    }
    // A path or address given as a literal.
    if readme.trim().starts_with('`') && !s.starts_with("--") {
        return Some(s.to_string());
    }
    None
}

/// Every row of every README table headed `| flag | environment | default |`.
fn readme_rows() -> Vec<(String, String, Option<String>)> {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md")).unwrap();
    let mut rows = Vec::new();
    let mut in_table = false;
    for line in readme.lines() {
        if line.starts_with("| flag | environment | default |") {
            in_table = true;
            continue;
        }
        if !line.starts_with('|') {
            in_table = false;
            continue;
        }
        if !in_table || line.starts_with("|---") {
            continue;
        }
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        let (flags, envs, default) = (cells[1], cells[2], cells[3]);
        // `--a` / `--b` rows name two flags, their envs and defaults in turn.
        let flags: Vec<&str> = flags.split(" / ").collect();
        let envs: Vec<&str> = envs.split(" / ").collect();
        let defaults: Vec<&str> = if flags.len() > 1 { default.split(" / ").collect() } else { vec![default] };
        assert_eq!((flags.len(), envs.len(), defaults.len()), (flags.len(), flags.len(), flags.len()), "{line}");
        for ((f, e), d) in flags.iter().zip(&envs).zip(&defaults) {
            let f = f.trim_matches('`').trim_start_matches("--").to_string();
            rows.push((f, e.trim_matches('`').to_string(), normalise(d)));
        }
    }
    rows
}

#[test]
fn the_readme_flag_tables_and_clayd_help_agree() {
    let help = help();
    let rows = readme_rows();
    assert!(rows.len() >= 20, "the README's tables were not found ({} rows)", rows.len());
    for (flag, env, default) in &rows {
        let shown = help.get(flag).unwrap_or_else(|| panic!("README names `--{flag}`, which clayd does not take"));
        assert_eq!(shown.env.as_deref(), Some(env.as_str()), "`--{flag}`'s environment variable");
        assert_eq!(&shown.default, default, "`--{flag}`'s default");
    }
    for flag in help.keys() {
        if flag == "help" || flag == "version" {
            continue;
        }
        assert!(rows.iter().any(|(f, ..)| f == flag), "`--{flag}` is in clayd --help but in no README table");
    }
}
