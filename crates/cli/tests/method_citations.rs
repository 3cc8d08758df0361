//! Every citation of the method document in the sources (`crates/**/*.rs` and `crates/**/*.toml`), written as
//! the file name, a section sign and a section number such as 1.6, must name a heading of docs/METHOD.md ("## 1."
//! or "### 1.6 …"). A failure lists the file:line of each citation that does not.

use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};

/// The name the sources cite.
const NAME: &str = "METHOD.md";

/// The section number at the start of `text` ("1.10" of "1.10 Sampling", "0" of "0. Conventions"), without the
/// full stop that may follow it.
fn leading_number(text: &str) -> Option<&str> {
    let end = text
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(text.len());
    let number = text[..end].trim_end_matches('.');
    (!number.is_empty()).then_some(number)
}

/// The section numbers of the headings of `markdown`, outside fenced code blocks.
fn headings(markdown: &str) -> BTreeSet<String> {
    let mut sections = BTreeSet::new();
    let mut in_code = false;
    for line in markdown.lines() {
        if line.starts_with("```") {
            in_code = !in_code;
        } else if !in_code && line.starts_with('#') {
            let text = line.trim_start_matches('#').trim_start();
            sections.extend(leading_number(text).map(str::to_owned));
        }
    }
    sections
}

/// The section numbers `line` cites: each occurrence of [`NAME`] followed by a section sign and a number.
fn citations(line: &str) -> Vec<&str> {
    let mut found = Vec::new();
    let mut rest = line;
    while let Some(at) = rest.find(NAME) {
        rest = &rest[at + NAME.len()..];
        if let Some(cited) = rest.trim_start().strip_prefix('§') {
            found.extend(leading_number(cited.trim_start()));
        }
    }
    found
}

/// Every `.rs` and `.toml` file under `dir`, recursively.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).expect("a readable directory") {
        let path = entry.expect("a readable directory entry").path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs" || e == "toml") {
            out.push(path);
        }
    }
}

#[test]
fn every_method_citation_in_the_code_names_a_section_of_docs_method_md() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let method =
        fs::read_to_string(root.join("docs/METHOD.md")).expect("docs/METHOD.md is readable");
    let sections = headings(&method);
    let mut files = Vec::new();
    sources(&root.join("crates"), &mut files);
    files.sort();
    let mut cited = 0;
    let mut missing = Vec::new();
    for file in &files {
        let text = fs::read_to_string(file).expect("a readable source file");
        let shown = file.strip_prefix(&root).unwrap_or(file.as_path()).display();
        for (index, line) in text.lines().enumerate() {
            for number in citations(line) {
                cited += 1;
                if !sections.contains(number) {
                    missing.push(format!("{shown}:{}: §{number}", index + 1));
                }
            }
        }
    }
    assert!(
        cited > 0,
        "no citations of {NAME} found under {}",
        root.display()
    );
    assert!(
        missing.is_empty(),
        "{} of {cited} citations name no heading of docs/METHOD.md:\n{}",
        missing.len(),
        missing.join("\n")
    );
}
