//! The module graph has no cycles: the stages follow the data flow, configuration at the
//! bottom. Edges are read from the source (every `crate::module` path outside comments,
//! at the granularity of the top-level modules of src/lib.rs), and within each folder
//! between its files (`super::file`, `crate::folder::file`). Inside the crate a path names
//! the module that defines a thing, never the crate root's re-export of it: `lib.rs`'s
//! `pub use` list is the surface for callers outside, and an import through it would be
//! an arrow from a stage to whatever module lib.rs took the name from.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The names `line` reaches through `prefix` (`prefix::name` or `prefix::{a, b::c}`).
fn names_after(line: &str, prefix: &str) -> Vec<String> {
    let ident = |s: &str| -> String { s.chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect() };
    let mut out = Vec::new();
    for (i, _) in line.match_indices(prefix) {
        // `xcrate::` or `foo_super::` is not the prefix.
        if line[..i].chars().next_back().is_some_and(|c| c.is_alphanumeric() || c == '_') {
            continue;
        }
        let rest = &line[i + prefix.len()..];
        if let Some(inner) = rest.strip_prefix('{') {
            let inner = &inner[..inner.find('}').unwrap_or(inner.len())];
            out.extend(inner.split(',').map(|p| ident(p.trim())).filter(|n| !n.is_empty()));
        } else {
            let n = ident(rest);
            if !n.is_empty() {
                out.push(n);
            }
        }
    }
    out
}

/// The code lines of a file: comments (`//`, `//!`, `///`) left out, and the unit tests
/// (from the first `#[cfg(test)]` on, and files named `tests.rs`: see [`is_unit_tests`]),
/// which may use any module of the crate.
fn code_lines(text: &str) -> impl Iterator<Item = &str> {
    numbered_code_lines(text).map(|(_, l)| l)
}

/// [`code_lines`] with their line numbers (from 1).
fn numbered_code_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines()
        .map(str::trim_start)
        .enumerate()
        .take_while(|(_, l)| !l.starts_with("#[cfg(test)]"))
        .filter(|(_, l)| !l.starts_with("//"))
        .map(|(i, l)| (i + 1, l))
}

/// The modules `lib.rs` declares (`mod x;`, `pub mod x;`, `pub(crate) mod x;`).
fn declared_modules(text: &str) -> BTreeSet<String> {
    text.lines()
        .map(str::trim_start)
        .filter(|l| !l.starts_with("//"))
        .filter_map(|l| {
            l.split_once("mod ").filter(|(before, _)| before.trim().is_empty() || before.trim().starts_with("pub"))
        })
        .map(|(_, after)| after.trim_end_matches(';').trim().to_string())
        .filter(|m| m.chars().all(|c| c.is_alphanumeric() || c == '_'))
        .collect()
}

/// A file of unit tests (`mod tests;` beside the code), which may use any module.
fn is_unit_tests(file: &Path) -> bool {
    file.file_name().is_some_and(|n| n == "tests.rs" || n == "testing.rs")
}

/// Top-level module → the top-level modules its code names.
fn graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in files {
        let rel = file.strip_prefix(&src).unwrap();
        let first = rel.components().next().unwrap().as_os_str().to_string_lossy().to_string();
        if first == "bin" || first == "lib.rs" || is_unit_tests(&file) {
            continue;
        }
        let module = first.trim_end_matches(".rs").to_string();
        let text = std::fs::read_to_string(&file).unwrap();
        let targets = edges.entry(module.clone()).or_default();
        for line in code_lines(&text) {
            targets.extend(names_after(line, "crate::").into_iter().filter(|n| *n != module));
        }
    }
    edges
}

/// Every folder of src/ (but bin/) → its files' graph: file module → the sibling file
/// modules it names (`super::x` from a file, `self::x` or `crate::folder::x` from any).
/// `mod.rs` is the folder's own surface, as lib.rs is the crate's, and is left out.
fn folder_graphs() -> BTreeMap<String, BTreeMap<String, BTreeSet<String>>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut graphs: BTreeMap<String, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for file in &files {
        let rel = file.strip_prefix(&src).unwrap();
        let Some(folder) = rel.parent().filter(|f| !f.as_os_str().is_empty()) else { continue };
        if rel.starts_with("bin") {
            continue;
        }
        let stem = rel.file_stem().unwrap().to_string_lossy().to_string();
        if stem == "mod" || is_unit_tests(file) {
            continue;
        }
        let folder_path = folder.to_string_lossy().replace('/', "::");
        let siblings: BTreeSet<String> = std::fs::read_dir(src.join(folder))
            .unwrap()
            .map(|e| e.unwrap().path())
            .map(|p| p.file_stem().unwrap().to_string_lossy().to_string())
            .filter(|s| s != "mod")
            .collect();
        let text = std::fs::read_to_string(file).unwrap();
        let mut targets = BTreeSet::new();
        for line in code_lines(&text) {
            let named =
                names_after(line, "super::").into_iter().chain(names_after(line, &format!("crate::{folder_path}::")));
            targets.extend(named.filter(|n| *n != stem && siblings.contains(n)));
        }
        graphs.entry(folder_path).or_default().insert(stem, targets);
    }
    graphs
}

/// A cycle through `start`, if any (depth-first search).
fn cycle(edges: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        node: &str,
        edges: &BTreeMap<String, BTreeSet<String>>,
        stack: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(pos) = stack.iter().position(|n| n == node) {
            let mut c = stack[pos..].to_vec();
            c.push(node.to_string());
            return Some(c);
        }
        if done.contains(node) {
            return None;
        }
        stack.push(node.to_string());
        for next in edges.get(node).into_iter().flatten() {
            if let Some(c) = visit(next, edges, stack, done) {
                return Some(c);
            }
        }
        stack.pop();
        done.insert(node.to_string());
        None
    }
    let mut done = BTreeSet::new();
    for node in edges.keys() {
        if let Some(c) = visit(node, edges, &mut Vec::new(), &mut done) {
            return Some(c);
        }
    }
    None
}

#[test]
fn no_import_cycles() {
    let edges = graph();
    assert!(edges.len() > 10, "{edges:?}");
    if let Some(c) = cycle(&edges) {
        panic!("import cycle: {}", c.join(" → "));
    }
}

#[test]
fn no_import_cycles_between_the_files_of_a_folder() {
    let graphs = folder_graphs();
    assert!(graphs.contains_key("geometry") && graphs["geometry"].len() > 3, "{graphs:?}");
    for (folder, edges) in &graphs {
        if let Some(c) = cycle(edges) {
            panic!("import cycle in src/{folder}: {}", c.join(" → "));
        }
    }
}

#[test]
fn no_import_through_the_crate_root() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let modules = declared_modules(&std::fs::read_to_string(src.join("lib.rs")).unwrap());
    assert!(modules.contains("config") && modules.contains("case"), "{modules:?}");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut through_root = Vec::new();
    for file in files.iter().filter(|f| !f.starts_with(src.join("bin"))) {
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in numbered_code_lines(&text) {
            for name in names_after(line, "crate::") {
                // `crate::self` and macros aside, a root path names a declared module.
                if !modules.contains(&name) && name != "self" {
                    through_root.push(format!("{}:{}: crate::{name}", file.strip_prefix(&src).unwrap().display(), n));
                }
            }
        }
    }
    assert!(through_root.is_empty(), "imports through the crate root:\n{}", through_root.join("\n"));
}

#[test]
fn configuration_is_at_the_bottom() {
    let edges = graph();
    let config = &edges["config"];
    assert!(config.iter().all(|m| m == "error"), "config imports {config:?}");
    // A type two modules share lives in the lower one, so that no two import each other:
    // AeroModel is aero::model's (aeroelastic ↔ analysis otherwise), and the configuration
    // holds plain data of its own (WakeModel, Fuselage), which geometry reads, while
    // FuselageSpec and BETA1 belong to geometry and the beam (config ↔ geometry ↔ beam
    // otherwise).
    assert!(edges["aeroelastic"].contains("aero") && !edges["aeroelastic"].contains("analysis"));
    assert!(edges["geometry"].contains("config") && edges["analysis"].contains("model"));
    // The model handle sits between the stages and the pipelines: it takes the
    // aeroelastic system and nothing above it.
    assert!(edges["model"].contains("aeroelastic") && !edges["model"].contains("analysis"));
}

#[test]
fn the_cycle_finder_finds_a_cycle() {
    let mut edges: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    edges.entry("a".into()).or_default().insert("b".into());
    edges.entry("b".into()).or_default().insert("c".into());
    edges.entry("c".into()).or_default().insert("a".into());
    assert_eq!(cycle(&edges).map(|c| c.len()), Some(4));
    edges.get_mut("c").unwrap().clear();
    assert_eq!(cycle(&edges), None);
}

#[test]
fn the_path_reader_reads_groups_and_skips_longer_words() {
    assert_eq!(names_after("use crate::{error::Error, model};", "crate::"), ["error", "model"]);
    assert_eq!(names_after("x = super::wing::f(mycrate::a)", "super::"), ["wing"]);
    assert!(names_after("let a = my_super::b;", "super::").is_empty());
    let lib = "pub mod a;\npub(crate) mod b;\n// mod c;\n#[cfg(test)]\nmod d;\npub use a::X;";
    assert_eq!(declared_modules(lib).into_iter().collect::<Vec<_>>(), ["a", "b", "d"]);
}
