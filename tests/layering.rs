//! The modules' layering: in the core, no module imports one above it in
//! the order `core/src/lib.rs` states; in the harness, no two modules
//! import each other, directly or through others. Read from the sources,
//! code only (comments and doc links may point anywhere).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// The core's modules, lowest first: each may import only those before it.
const CORE_ORDER: &[&str] = &[
    "num",
    "alu",
    "intensity",
    "vector",
    "point",
    "error",
    "quadric",
    "span",
    "raster",
    "mode",
    "mesh",
    "placement",
    "camera",
    "projection",
    "light",
    "frame",
    "shade",
    "adaptive",
    "render",
    "display",
    "object",
    "renderer",
];

/// Every `.rs` file under `dir`.
fn sources(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

/// The top-level module a file of `root` belongs to (`lib` and `main`
/// for the crate root).
fn module_of(root: &Path, file: &Path) -> String {
    let rel = file.strip_prefix(root).unwrap();
    let first = rel.components().next().unwrap().as_os_str();
    first.to_string_lossy().trim_end_matches(".rs").to_string()
}

/// The top-level modules `code` names as `crate::name`, grouped imports
/// (`crate::{a, b::c}`) included; comments are left out.
fn imports(code: &str) -> BTreeSet<String> {
    let code: String = code
        .lines()
        .map(|l| match l.find("//") {
            Some(i) => &l[..i],
            None => l,
        })
        .collect::<Vec<_>>()
        .join("\n");
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = BTreeSet::new();
    let mut rest = code.as_str();
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // Top-level names of the group: after `{` and each comma at
            // depth 0.
            let mut depth = 0;
            let mut start = true;
            for (k, c) in group.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => start = true,
                    c if start && !c.is_whitespace() => {
                        out.insert(ident(&group[k..]));
                        start = false;
                    }
                    _ => {}
                }
            }
        } else {
            out.insert(ident(rest));
        }
    }
    out.remove("");
    out
}

/// Each module of the crate in `src` and the modules it imports.
fn graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for file in sources(src) {
        let module = module_of(src, &file);
        let code = fs::read_to_string(&file).unwrap();
        let entry = graph.entry(module.clone()).or_default();
        entry.extend(imports(&code).into_iter().filter(|m| *m != module));
    }
    graph
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn no_core_module_imports_a_higher_one() {
    let graph = graph(&root().join("core/src"));
    let rank = |m: &str| CORE_ORDER.iter().position(|&o| o == m);
    let mut wrong = Vec::new();
    for (module, deps) in &graph {
        if module == "lib" {
            continue;
        }
        let Some(own) = rank(module) else {
            wrong.push(format!("{module} has no place in the order"));
            continue;
        };
        for dep in deps {
            match rank(dep) {
                Some(r) if r < own => {}
                Some(_) => wrong.push(format!("{module} imports {dep}, which is above it")),
                None => wrong.push(format!("{module} imports {dep}, which has no place")),
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
    // The order names no module that is gone.
    for m in CORE_ORDER {
        assert!(
            graph.contains_key(*m),
            "{m} is in the order, not in core/src"
        );
    }
}

#[test]
fn no_harness_modules_import_each_other() {
    let graph = graph(&root().join("host-harness/src"));
    // Depth-first, with the path so far: a module met again on it closes
    // a circle.
    fn visit(
        m: &str,
        graph: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
        circles: &mut Vec<String>,
    ) {
        if let Some(i) = path.iter().position(|p| p == m) {
            circles.push(format!("{} -> {m}", path[i..].join(" -> ")));
            return;
        }
        if !done.insert(m.to_string()) {
            return;
        }
        path.push(m.to_string());
        for dep in graph.get(m).into_iter().flatten() {
            visit(dep, graph, path, done, circles);
        }
        path.pop();
    }
    let mut circles = Vec::new();
    let mut done = BTreeSet::new();
    for m in graph.keys() {
        visit(m, &graph, &mut Vec::new(), &mut done, &mut circles);
    }
    assert!(circles.is_empty(), "{}", circles.join("\n"));
}

#[test]
fn the_import_reader_sees_grouped_imports_and_skips_comments() {
    let code = "use crate::{obj, scene_file::{a, b}, tri};\n// crate::hidden\nlet x = crate::render::f(); // crate::also_hidden";
    let found: Vec<String> = imports(code).into_iter().collect();
    assert_eq!(found, ["obj", "render", "scene_file", "tri"]);
}
