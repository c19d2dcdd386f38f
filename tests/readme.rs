//! The README is a front door of at most 250 lines; the reference lives in `docs/`. Every
//! relative link (and image) of the README and of `docs/*.md` points at a file that exists and,
//! with a `#fragment`, at a heading of that file (GitHub's anchor of the heading text).

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");
const README_MAX_LINES: usize = 250;

#[test]
fn readme_is_at_most_250_lines() {
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).unwrap();
    let n = readme.lines().count();
    assert!(
        n <= README_MAX_LINES,
        "README.md has {n} lines (at most {README_MAX_LINES}): move the reference into a docs/ page \
         and link it"
    );
}

/// The Markdown pages: README.md and docs/*.md.
fn pages() -> Vec<PathBuf> {
    let mut v = vec![Path::new(ROOT).join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(Path::new(ROOT).join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    docs.sort();
    v.extend(docs);
    v
}

/// The lines outside fenced code blocks, with inline code spans removed.
fn prose(text: &str) -> Vec<String> {
    let mut fenced = false;
    let mut out = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
            continue;
        }
        if !fenced {
            let mut s = String::new();
            for (i, part) in line.split('`').enumerate() {
                if i % 2 == 0 {
                    s.push_str(part);
                }
            }
            out.push(s);
        }
    }
    out
}

/// GitHub's anchor of a heading: lower case, spaces to `-`, every other character that is not
/// a letter, digit, `-` or `_` dropped (inline code keeps its text).
fn anchor(heading: &str) -> String {
    heading
        .trim()
        .replace('`', "")
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

fn anchors(text: &str) -> Vec<String> {
    let mut fenced = false;
    let mut v = Vec::new();
    for line in text.lines() {
        if line.trim_start().starts_with("```") {
            fenced = !fenced;
        } else if !fenced && line.starts_with('#') {
            v.push(anchor(line.trim_start_matches('#')));
        }
    }
    v
}

/// The targets of `[text](target)` and `![alt](target)` on a line.
fn link_targets(line: &str) -> Vec<String> {
    let mut v = Vec::new();
    let mut rest = line;
    while let Some(i) = rest.find("](") {
        let after = &rest[i + 2..];
        let Some(j) = after.find(')') else { break };
        v.push(after[..j].to_string());
        rest = &after[j..];
    }
    v
}

#[test]
fn every_relative_link_of_the_readme_and_docs_resolves() {
    let mut bad = Vec::new();
    for page in pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        let dir = page.parent().unwrap();
        for line in prose(&text) {
            for target in link_targets(&line) {
                if target.contains("://") || target.starts_with("mailto:") {
                    continue;
                }
                let (file, fragment) = match target.split_once('#') {
                    Some((f, a)) => (f, Some(a)),
                    None => (target.as_str(), None),
                };
                let path = if file.is_empty() {
                    page.clone()
                } else {
                    dir.join(file)
                };
                if !path.exists() {
                    bad.push(format!(
                        "{}: {target}: no file {}",
                        page.display(),
                        path.display()
                    ));
                    continue;
                }
                if let Some(a) = fragment {
                    let linked = std::fs::read_to_string(&path).unwrap_or_default();
                    if !anchors(&linked).iter().any(|h| h == a) {
                        bad.push(format!("{}: {target}: no heading #{a}", page.display()));
                    }
                }
            }
        }
    }
    assert!(bad.is_empty(), "broken links:\n{}", bad.join("\n"));
}

#[test]
fn anchors_follow_github() {
    assert_eq!(
        anchor(" Capacity margins and robust design (SPEC §11, issues 10 and 13)"),
        "capacity-margins-and-robust-design-spec-11-issues-10-and-13"
    );
    assert_eq!(
        anchor(" OMSimulator / OpenModelica"),
        "omsimulator--openmodelica"
    );
    assert_eq!(
        anchor(" FMI 3.0 co-simulation: `target/fmu/fmi3/OmegaCable.fmu`"),
        "fmi-30-co-simulation-targetfmufmi3omegacablefmu"
    );
    assert_eq!(
        link_targets("a [b](c.md#d) and ![e](f.png)"),
        ["c.md#d", "f.png"]
    );
}
