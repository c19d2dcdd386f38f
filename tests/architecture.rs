//! The crate's module dependencies point one way (issue 20 item 2; README "Where things live"):
//! no import cycle between modules anywhere in `src/`, and between the top-level modules only
//!
//! cli → report → analysis → {model, environment}, fmi → {model, environment}, environment → model
//!
//! (X → Y: X imports Y). A module's dependency is every `crate::…`, `super::…` or `self::…` path
//! in its code (comments and strings removed), resolved to the longest module prefix that is a
//! file of `src/`; a module and its own ancestors or descendants are not counted (a parent
//! declares and re-exports its children). This reads the source as text, so it sees a new
//! cycle the moment it is written.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type Module = Vec<String>;

/// Every module file of `src/` by its module path (`src/model/mod.rs` → `model`).
fn modules(src: &Path) -> BTreeMap<Module, PathBuf> {
    let mut out = BTreeMap::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let rel = path.strip_prefix(src).unwrap().with_extension("");
                let mut m: Module = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                if matches!(m.last().map(String::as_str), Some("mod" | "lib" | "main")) {
                    m.pop();
                }
                out.insert(m, path);
            }
        }
    }
    out
}

/// The code of a file without comments, string and char literals.
fn code(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < b.len() {
        if b[i..].starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if b[i..].starts_with(b"/*") {
            let mut depth = 0;
            while i < b.len() {
                if b[i..].starts_with(b"/*") {
                    depth += 1;
                    i += 2;
                } else if b[i..].starts_with(b"*/") {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if b[i..].starts_with(b"'\"'") || b[i..].starts_with(b"'\\\"'") {
            // the char literals '"' and '\"'
            i += if b[i + 1] == b'\\' { 4 } else { 3 };
        } else if b[i] == b'r'
            && (i == 0 || !is_ident(b[i - 1] as char))
            && matches!(b.get(i + 1), Some(b'"' | b'#'))
        {
            // a raw string r#"…"#: skip to the quote followed by as many '#'
            let hashes = b[i + 1..].iter().take_while(|&&c| c == b'#').count();
            if b.get(i + 1 + hashes) != Some(&b'"') {
                out.push('r');
                i += 1;
                continue;
            }
            i += 2 + hashes;
            let close: Vec<u8> = std::iter::once(b'"')
                .chain(std::iter::repeat_n(b'#', hashes))
                .collect();
            while i < b.len() && !b[i..].starts_with(&close) {
                i += 1;
            }
            i += close.len();
            out.push_str("\"\"");
        } else if b[i] == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' {
                i += if b[i] == b'\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else {
            out.push(b[i] as char);
            i += 1;
        }
    }
    out
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// The paths `crate::a::b`, `super::a`, `self::a` in `code`, each with the items of a
/// `::{…}` group that follows (one level), as segment lists relative to their root keyword.
fn paths(code: &str) -> Vec<(String, Vec<Vec<String>>)> {
    let mut out = Vec::new();
    let chars: Vec<char> = code.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let starts_word = i == 0 || !is_ident(chars[i - 1]);
        let rest: String = chars[i..chars.len().min(i + 8)].iter().collect();
        let root = ["crate::", "super::", "self::"]
            .into_iter()
            .find(|r| starts_word && rest.starts_with(r));
        let Some(root) = root else {
            i += 1;
            continue;
        };
        i += root.len();
        let mut segments = Vec::new();
        let mut current = String::new();
        let mut group = Vec::new();
        while i < chars.len() {
            let c = chars[i];
            if is_ident(c) {
                current.push(c);
                i += 1;
            } else if c == ':' && chars.get(i + 1) == Some(&':') {
                segments.push(std::mem::take(&mut current));
                i += 2;
                if chars.get(i) == Some(&'{') {
                    let end = chars[i..]
                        .iter()
                        .position(|&c| c == '}')
                        .map_or(chars.len(), |p| i + p);
                    let inner: String = chars[i + 1..end].iter().collect();
                    for item in inner.split(',') {
                        let item = item.split(" as ").next().unwrap_or("").trim();
                        if !item.is_empty() && item != "self" {
                            group.push(item.split("::").map(|s| s.trim().to_string()).collect());
                        }
                    }
                    i = end;
                    break;
                }
            } else {
                break;
            }
        }
        if !current.is_empty() {
            segments.push(current);
        }
        let mut all = vec![segments.clone()];
        for g in group {
            let mut s = segments.clone();
            s.extend::<Vec<String>>(g);
            all.push(s);
        }
        out.push((root.trim_end_matches("::").to_string(), all));
    }
    out
}

/// The dependency graph of the modules of `src/`.
fn graph(src: &Path) -> BTreeMap<Module, BTreeSet<Module>> {
    let mods = modules(src);
    let resolve = |p: &[String]| -> Option<Module> {
        (1..=p.len())
            .rev()
            .map(|n| p[..n].to_vec())
            .find(|m| mods.contains_key(m))
    };
    let mut edges: BTreeMap<Module, BTreeSet<Module>> = BTreeMap::new();
    for (m, file) in &mods {
        let text = code(&std::fs::read_to_string(file).unwrap());
        let set = edges.entry(m.clone()).or_default();
        for (root, targets) in paths(&text) {
            for segs in targets {
                let mut base: Module = match root.as_str() {
                    "crate" => Vec::new(),
                    "self" => m.clone(),
                    _ => m[..m.len().saturating_sub(1)].to_vec(),
                };
                let mut segs = segs.as_slice();
                while segs.first().is_some_and(|s| s == "super") {
                    base.pop();
                    segs = &segs[1..];
                }
                base.extend(segs.iter().cloned());
                let Some(t) = resolve(&base) else { continue };
                let related = t.starts_with(m) || m.starts_with(&t);
                if !related {
                    set.insert(t);
                }
            }
        }
    }
    edges
}

/// Strongly connected components with more than one module (Tarjan).
fn cycles(edges: &BTreeMap<Module, BTreeSet<Module>>) -> Vec<Vec<Module>> {
    struct Tarjan<'a> {
        edges: &'a BTreeMap<Module, BTreeSet<Module>>,
        index: BTreeMap<&'a Module, usize>,
        low: BTreeMap<&'a Module, usize>,
        stack: Vec<&'a Module>,
        on: BTreeSet<&'a Module>,
        out: Vec<Vec<Module>>,
    }
    impl<'a> Tarjan<'a> {
        fn visit(&mut self, v: &'a Module) {
            let i = self.index.len();
            self.index.insert(v, i);
            self.low.insert(v, i);
            self.stack.push(v);
            self.on.insert(v);
            for w in self.edges.get(v).into_iter().flatten() {
                let Some((w, _)) = self.edges.get_key_value(w) else {
                    continue;
                };
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let l = self.low[w].min(self.low[v]);
                    self.low.insert(v, l);
                } else if self.on.contains(w) {
                    let l = self.index[w].min(self.low[v]);
                    self.low.insert(v, l);
                }
            }
            if self.low[v] == self.index[v] {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on.remove(w);
                    comp.push(w.clone());
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    self.out.push(comp);
                }
            }
        }
    }
    let mut t = Tarjan {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in edges.keys() {
        if !t.index.contains_key(v) {
            t.visit(v);
        }
    }
    t.out
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn name(m: &Module) -> String {
    if m.is_empty() {
        "crate".into()
    } else {
        m.join("::")
    }
}

#[test]
fn no_import_cycle_between_modules() {
    let edges = graph(&src());
    let found = cycles(&edges);
    let text: Vec<String> = found
        .iter()
        .map(|comp| {
            let set: BTreeSet<&Module> = comp.iter().collect();
            let arrows: Vec<String> = comp
                .iter()
                .flat_map(|v| {
                    edges[v]
                        .iter()
                        .filter(|w| set.contains(w))
                        .map(move |w| format!("{} -> {}", name(v), name(w)))
                })
                .collect();
            arrows.join(", ")
        })
        .collect();
    assert!(found.is_empty(), "import cycles: {text:#?}");
}

#[test]
fn top_level_dependencies_point_one_way() {
    let allowed: BTreeMap<&str, &[&str]> = BTreeMap::from([
        ("cli", &["report", "analysis", "model", "environment"][..]),
        ("report", &["analysis", "model", "environment"][..]),
        ("analysis", &["model", "environment"][..]),
        ("fmi", &["model", "environment"][..]),
        ("environment", &["model"][..]),
        ("model", &[][..]),
    ]);
    let mut wrong = Vec::new();
    for (from, to) in graph(&src()) {
        let Some(a) = from.first() else { continue };
        for t in to {
            let Some(b) = t.first() else { continue };
            if a == b || !allowed.contains_key(b.as_str()) {
                continue;
            }
            match allowed.get(a.as_str()) {
                Some(ok) if ok.contains(&b.as_str()) => {}
                _ => wrong.push(format!("{} -> {}", name(&from), name(&t))),
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "dependencies against the layering: {wrong:#?}"
    );
}

/// The checker itself sees a cycle and a layering breach in a synthetic tree.
#[test]
fn the_checker_finds_a_planted_cycle() {
    let dir = tempfile::tempdir().unwrap();
    let s = dir.path();
    std::fs::create_dir_all(s.join("model")).unwrap();
    std::fs::write(s.join("lib.rs"), "pub mod model; pub mod fmi;").unwrap();
    std::fs::write(s.join("model/mod.rs"), "pub mod a; pub mod b;").unwrap();
    std::fs::write(
        s.join("model/a.rs"),
        "use super::b::X; // crate::fmi in a comment\n",
    )
    .unwrap();
    std::fs::write(
        s.join("model/b.rs"),
        "use crate::model::{a::Y, b};\nlet s = \"crate::fmi\";",
    )
    .unwrap();
    std::fs::write(s.join("fmi.rs"), "use crate::model::a;").unwrap();
    let edges = graph(s);
    let found = cycles(&edges);
    assert_eq!(found.len(), 1, "{edges:?}");
    let mut comp: Vec<String> = found[0].iter().map(name).collect();
    comp.sort();
    assert_eq!(comp, ["model::a", "model::b"]);
    // comments and strings are not dependencies; fmi -> model is one
    assert!(!edges[&vec!["model".to_string(), "a".to_string()]].contains(&vec!["fmi".to_string()]));
    assert!(edges[&vec!["fmi".to_string()]].contains(&vec!["model".to_string(), "a".to_string()]));
}
