//! The layer rule of `src/` (README "Layout", `src/lib.rs`): a module uses only modules of
//! lower layers, so the pure core never reaches the edges and no two rooms depend on each
//! other. Read from the `crate::` paths of every non-test source file. Also: the wall clock is
//! read only in the pumps (the node, the sim node, the tools, `main.rs` and `cli`) and the bench's timing.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// Layers, lowest first. A module may use modules of strictly lower layers only. (`cli` and
/// `main` are the binary: they reach the library as `touch_locator::`, which this test does
/// not read, and `main` uses `cli` as `cli::`; their place says where they stand.)
const LAYERS: &[&[&str]] = &[
    &["rng", "tuning", "map", "kinematics", "msgs"],
    &["registration", "touch"],
    &["session", "bench"],
    &["params"],
    &["driver"],
    &["bag"],
    &["plot"],
    &["ros"],
    &["sim"],
    &["tools"],
    &["cli"],
    &["main"],
];

/// Files that may read the wall clock (`Instant::now`, `SystemTime::now`).
const CLOCK_ALLOWED: &[&str] =
    &["src/ros/", "src/sim/node", "src/tools/", "src/main.rs", "src/cli/", "src/bench/mod.rs"];

fn layer(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            sources(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The module a file belongs to: the first component under `src/` (`main` for main.rs).
fn module_of(rel: &Path) -> String {
    let first = rel.components().nth(1).unwrap().as_os_str().to_string_lossy().to_string();
    first.trim_end_matches(".rs").to_string()
}

/// The file's text without its test code (a `tests.rs`, or what follows `#[cfg(test)]`).
fn non_test_text(path: &Path) -> String {
    if path
        .file_name()
        .is_some_and(|n| n == "tests.rs" || n == "sim.rs" && path.parent().is_some_and(|d| d.ends_with("touch")))
    {
        return String::new();
    }
    let text = std::fs::read_to_string(path).unwrap();
    match text.find("#[cfg(test)]\nmod tests") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

/// Every `crate::name` the text refers to, outside comments.
fn crate_uses(text: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for line in text.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(i) = rest.find("crate::") {
            let tail = &rest[i + "crate::".len()..];
            let name: String = tail.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
            if !name.is_empty() {
                out.insert(name);
            }
            rest = tail;
        }
    }
    out
}

#[test]
fn no_module_uses_a_module_of_its_own_or_a_higher_layer() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    sources(&root.join("src"), &mut files);
    files.sort();
    assert!(files.len() > 40, "found only {} source files", files.len());
    let mut violations = Vec::new();
    for path in &files {
        let rel = path.strip_prefix(root).unwrap();
        let module = module_of(rel);
        if module == "lib" {
            continue;
        }
        let Some(own) = layer(&module) else {
            violations
                .push(format!("{}: module `{module}` is in no layer (add it to LAYERS and the README)", rel.display()));
            continue;
        };
        let text = non_test_text(path);
        for used in crate_uses(&text) {
            if used == module {
                continue;
            }
            match layer(&used) {
                Some(l) if l < own => {}
                Some(l) => violations
                    .push(format!("{}: `{module}` (layer {own}) uses `crate::{used}` (layer {l})", rel.display())),
                None => violations.push(format!("{}: uses `crate::{used}`, which is in no layer", rel.display())),
            }
        }
        let reads_clock = text.contains("Instant::now") || text.contains("SystemTime::now");
        let rel_s = rel.display().to_string();
        if reads_clock && !CLOCK_ALLOWED.iter().any(|a| rel_s.starts_with(a)) {
            violations.push(format!("{rel_s}: reads the wall clock outside the pumps"));
        }
    }
    assert!(violations.is_empty(), "layer rule broken:\n{}", violations.join("\n"));
}

#[test]
fn the_checker_sees_a_violation() {
    let uses = crate_uses("use crate::ros::node::run_node; // crate::sim in a comment\nlet x = crate::bag::read;");
    assert_eq!(uses.into_iter().collect::<Vec<_>>(), ["bag", "ros"]);
    assert!(layer("map") < layer("driver") && layer("driver") < layer("ros"));
}
