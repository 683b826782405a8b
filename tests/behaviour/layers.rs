//! The crate's layers, read off its source: a module's code (not its tests
//! or comments) names only modules of its own layer or below, by their
//! paths (never through the crate root's re-exports, which would hide the
//! arrow). The order is the map in `src/lib.rs`'s docs.

use std::path::{Path, PathBuf};

/// The top-level modules, bottom first. Modules on one line are one layer
/// and may not name each other, except where `SIDEWAYS` allows it.
const LAYERS: [&[&str]; 10] = [
    &["error"],
    &["record"],
    &["numeric"],
    &["ode"],
    &["body"],
    &["environment", "forces"],
    &["vessel"],
    &["marine"],
    &["batch"],
    &["scenario", "python"],
];

/// The arrows allowed within a layer: (from, to).
const SIDEWAYS: [(&str, &str); 1] = [("python", "scenario")];

fn layer(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The code of a file: up to its first `#[cfg(test)]`, without comments.
fn code_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    let end = text.find("#[cfg(test)]").unwrap_or(text.len());
    text[..end]
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.starts_with("//"))
}

/// Every `crate::name` in `line`.
fn named_modules(line: &str) -> Vec<&str> {
    line.match_indices("crate::")
        .map(|(i, m)| {
            let rest = &line[i + m.len()..];
            let end = rest
                .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            &rest[..end]
        })
        .collect()
}

#[test]
fn no_module_names_a_layer_above_it_or_the_crate_roots_re_exports() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut broken = Vec::new();
    for file in &files {
        let rel = file.strip_prefix(&src).unwrap();
        let top = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_str()
            .unwrap();
        let top = top.trim_end_matches(".rs");
        if top == "lib" || file.file_name().is_some_and(|n| n == "tests.rs") {
            continue;
        }
        let mine = layer(top).unwrap_or_else(|| panic!("{top} is in no layer: add it to LAYERS"));
        let text = std::fs::read_to_string(file).unwrap();
        for (n, line) in code_lines(&text) {
            for named in named_modules(line) {
                let ok = match layer(named) {
                    None => false, // a root re-export, or `crate::{..}`
                    Some(theirs) => {
                        theirs < mine || named == top || SIDEWAYS.contains(&(top, named))
                    }
                };
                if !ok {
                    broken.push(format!(
                        "src/{}:{n}: {top} names crate::{named}",
                        rel.display()
                    ));
                }
            }
        }
    }
    assert!(
        broken.is_empty(),
        "arrows against the layers:\n{}",
        broken.join("\n")
    );
}

#[test]
fn the_check_sees_an_arrow_upward() {
    // The reader itself: a line naming a higher layer is found, a comment
    // and a test module are not read.
    let text = "use crate::marine::ship::Ship;\n// crate::batch\n#[cfg(test)]\nuse crate::batch;";
    let names: Vec<_> = code_lines(text)
        .flat_map(|(_, l)| named_modules(l))
        .collect();
    assert_eq!(names, ["marine"]);
    assert!(layer("marine") > layer("forces"));
    assert_eq!(named_modules("crate::{AddedMass, Vessel}"), [""]);
}
