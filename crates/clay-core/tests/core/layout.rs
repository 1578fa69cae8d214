//! The workspace's modules import one another without a cycle, at any
//! depth, in every crate: a repository-wide rule (ARCHITECTURE.md, "arrows
//! one way") kept here beside the other repository-wide check, the spec's
//! copy.
//!
//! Read from the sources, not from the compiler: for each folder of a
//! crate's `src`, its child modules (files and folders) are the nodes, and
//! a child names a sibling through `crate::<folder path>::<sibling>` or
//! `super::<sibling>` (from `child.rs` or `child/mod.rs`; one `super::`
//! more per folder further down), `use` groups included. Comments are left
//! out.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`, with its depth below `dir` (1: `dir/x.rs`).
fn rust_files(dir: &Path, depth: usize, out: &mut Vec<(PathBuf, usize)>) {
    let mut entries: Vec<_> = fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            rust_files(&p, depth + 1, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push((p, depth));
        }
    }
}

/// The source without `//` comments (doc comments name modules freely).
fn code(path: &Path) -> String {
    fs::read_to_string(path).unwrap().lines().map(|l| l.split("//").next().unwrap_or("")).collect::<Vec<_>>().join("\n")
}

/// The identifiers that follow `prefix` in `src`, one path segment each,
/// and the names inside a `prefix{...}` group.
fn named_after(src: &str, prefix: &str) -> BTreeSet<String> {
    let mut names = BTreeSet::new();
    let word = |s: &str| s.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect::<String>();
    let mut rest = src;
    while let Some(at) = rest.find(prefix) {
        let before = rest[..at].chars().next_back();
        rest = &rest[at + prefix.len()..];
        // `super::x` inside `super::super::x` or `a::super::` is not ours.
        if before.is_some_and(|c| c == ':' || c.is_alphanumeric() || c == '_') {
            continue;
        }
        if let Some(group) = rest.strip_prefix('{') {
            let end = group.find('}').unwrap_or(group.len());
            for item in group[..end].split(',') {
                names.insert(word(item.trim()));
            }
        } else {
            names.insert(word(rest));
        }
    }
    names
}

/// The cycles among `dir`'s child modules (`path`: the folder's module path
/// below the crate root, empty at the root).
fn cycles_in(dir: &Path, path: &[String]) -> Vec<Vec<String>> {
    let mut children: BTreeMap<String, Vec<(PathBuf, usize)>> = BTreeMap::new();
    for e in fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_stem().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            let mut files = Vec::new();
            rust_files(&p, 2, &mut files);
            children.entry(name).or_default().extend(files);
        } else if p.extension().is_some_and(|e| e == "rs") && !["mod", "lib", "main"].contains(&name.as_str()) {
            children.entry(name).or_default().push((p, 1));
        }
    }
    let crate_prefix = path.iter().fold("crate::".to_string(), |p, seg| format!("{p}{seg}::"));
    let mut edges: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    for (child, files) in &children {
        let named = edges.entry(child).or_default();
        for (file, depth) in files {
            let src = code(file);
            named.extend(named_after(&src, &crate_prefix));
            // This folder is `super::` from `child.rs` and `child/mod.rs`,
            // one `super::` more for each folder further down.
            let ups = depth - usize::from(file.file_name().is_some_and(|f| f == "mod.rs"));
            named.extend(named_after(&src, &"super::".repeat(ups)));
        }
        named.retain(|n| n != child && children.contains_key(n));
    }
    // Depth-first search for back edges: each cycle found once, as a path.
    let mut found = Vec::new();
    let mut done = BTreeSet::new();
    fn visit<'a>(
        n: &'a str,
        edges: &'a BTreeMap<&'a str, BTreeSet<String>>,
        stack: &mut Vec<&'a str>,
        done: &mut BTreeSet<&'a str>,
        found: &mut Vec<Vec<String>>,
    ) {
        if let Some(at) = stack.iter().position(|s| *s == n) {
            found.push(stack[at..].iter().map(|s| s.to_string()).chain([n.to_string()]).collect());
            return;
        }
        if !done.insert(n) {
            return;
        }
        stack.push(n);
        for m in &edges[n] {
            visit(m, edges, stack, done, found);
        }
        stack.pop();
    }
    for n in edges.keys() {
        visit(n, &edges, &mut Vec::new(), &mut done, &mut found);
    }
    found
}

/// Every folder of every crate's `src`, with its module path.
fn folders(dir: &Path, path: Vec<String>, out: &mut Vec<(PathBuf, Vec<String>)>) {
    out.push((dir.to_path_buf(), path.clone()));
    let mut subdirs: Vec<_> = fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.is_dir()).collect();
    subdirs.sort();
    for d in subdirs {
        let mut p = path.clone();
        p.push(d.file_name().unwrap().to_string_lossy().into_owned());
        folders(&d, p, out);
    }
}

#[test]
fn no_crate_has_a_module_import_cycle() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut checked = 0;
    let mut cycles = Vec::new();
    let mut names: Vec<_> = fs::read_dir(&crates).unwrap().map(|e| e.unwrap().path().join("src")).collect();
    names.sort();
    for src in names.into_iter().filter(|s| s.is_dir()) {
        let mut all = Vec::new();
        folders(&src, Vec::new(), &mut all);
        for (dir, path) in all {
            checked += 1;
            for c in cycles_in(&dir, &path) {
                cycles.push(format!("{}: {}", dir.display(), c.join(" -> ")));
            }
        }
    }
    assert!(checked > 10, "only {checked} folders found under {}", crates.display());
    assert!(cycles.is_empty(), "module import cycles:\n{}", cycles.join("\n"));
}

/// The reader itself: a cycle written into scratch files is found, through
/// `crate::` paths, `super::` groups and a nested file's `super::super::`.
#[test]
fn a_cycle_in_scratch_sources_is_found() {
    let root = std::env::temp_dir().join(format!("clay-layout-{}", std::process::id()));
    let _ = fs::remove_dir_all(&root);
    fs::create_dir_all(root.join("c")).unwrap();
    fs::write(root.join("a.rs"), "use crate::b::X; // crate::d::Y in a comment\n").unwrap();
    fs::write(root.join("b.rs"), "use super::{c, e};\n").unwrap();
    fs::write(root.join("c/mod.rs"), "mod inner;\n").unwrap();
    fs::write(root.join("c/inner.rs"), "fn f() { super::super::a::g() }\n").unwrap();
    fs::write(root.join("d.rs"), "use crate::a;\n").unwrap();
    fs::write(root.join("e.rs"), "").unwrap();
    let found = cycles_in(&root, &[]);
    fs::remove_dir_all(&root).unwrap();
    assert_eq!(found, vec![vec!["a", "b", "c", "a"]], "d names a, nothing names d (a's mention is a comment)");
}
