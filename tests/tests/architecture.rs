//! The structure docs/architecture.md describes, checked on the sources: the physics crates
//! do not reach the FMI glue, no crate's top-level modules import each other in a circle,
//! and no source file grows past 1200 lines.
use integration_tests::root;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The workspace members, from the root manifest.
fn members() -> Vec<PathBuf> {
    let text = std::fs::read_to_string(root().join("Cargo.toml")).unwrap();
    let manifest: toml::Table = text.parse().unwrap();
    manifest["workspace"]["members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| root().join(m.as_str().unwrap()))
        .collect()
}

/// A crate's package name and the directories of its path dependencies (normal ones only:
/// what its library links).
fn path_dependencies(dir: &Path) -> (String, Vec<PathBuf>) {
    let text = std::fs::read_to_string(dir.join("Cargo.toml")).unwrap();
    let manifest: toml::Table = text.parse().unwrap();
    let name = manifest["package"]["name"].as_str().unwrap().to_string();
    let deps = manifest
        .get("dependencies")
        .and_then(|d| d.as_table())
        .map(|t| {
            t.values()
                .filter_map(|d| d.get("path").and_then(|p| p.as_str()))
                .map(|p| dir.join(p).canonicalize().unwrap())
                .collect()
        })
        .unwrap_or_default();
    (name, deps)
}

/// Every crate `dir` links, by package name, through path dependencies.
fn reaches(dir: &Path) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut todo = vec![dir.canonicalize().unwrap()];
    let mut visited = BTreeSet::new();
    while let Some(d) = todo.pop() {
        if !visited.insert(d.clone()) {
            continue;
        }
        let (_, deps) = path_dependencies(&d);
        for dep in deps {
            seen.insert(path_dependencies(&dep).0);
            todo.push(dep);
        }
    }
    seen
}

#[test]
fn the_physics_crates_do_not_reach_the_fmi_glue() {
    for krate in ["manipulator", "hydraulics", "integrator", "fmu-params"] {
        let linked = reaches(&root().join(krate));
        for glue in ["fmu-src", "model-description", "fmu-package"] {
            assert!(
                !linked.contains(glue),
                "{krate} links {glue} (it links {linked:?}): physics stays free of FMI"
            );
        }
    }
    // and the check sees a dependency where there is one
    assert!(reaches(&root().join("models/leachate-robot")).contains("fmu-src"));
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            if name != "target" && !name.starts_with('.') {
                rust_files(&p, out);
            }
        } else if name.ends_with(".rs") {
            out.push(p);
        }
    }
}

#[test]
fn no_source_file_is_over_1200_lines() {
    let mut files = Vec::new();
    for m in members() {
        rust_files(&m, &mut files);
    }
    assert!(
        files.len() > 100,
        "the walk found the sources ({})",
        files.len()
    );
    let long: Vec<String> = files
        .iter()
        .filter_map(|f| {
            let n = std::fs::read_to_string(f).unwrap().lines().count();
            (n > 1200).then(|| format!("{} ({n} lines)", f.display()))
        })
        .collect();
    assert!(long.is_empty(), "split these by concern: {long:?}");
}

/// The top-level modules of the crate whose sources are in `src`, each with the top-level
/// modules it names through `crate::` (or `$crate::` in a macro).
fn module_graph(src: &Path) -> BTreeMap<String, BTreeSet<String>> {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(src).unwrap();
        let first = rel
            .components()
            .next()
            .unwrap()
            .as_os_str()
            .to_string_lossy();
        let module = first.trim_end_matches(".rs").to_string();
        if module == "lib" || module == "main" || module == "bin" {
            continue; // the crate root re-exports; a binary uses the library
        }
        let entry = graph.entry(module.clone()).or_default();
        if f.file_name().is_some_and(|n| n == "tests.rs") {
            continue; // unit tests may use the whole crate
        }
        let text = std::fs::read_to_string(&f).unwrap();
        // the code before an inline test module
        for line in text.lines().take_while(|l| l.trim() != "#[cfg(test)]") {
            let code = line.split("//").next().unwrap_or("");
            let mut rest = code;
            while let Some(i) = rest.find("crate::") {
                rest = &rest[i + "crate::".len()..];
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if !name.is_empty() && name != module && name.chars().next().unwrap().is_lowercase()
                {
                    entry.insert(name);
                }
            }
        }
    }
    // names that are not modules of this crate (items re-exported at the root)
    let modules: BTreeSet<String> = graph.keys().cloned().collect();
    for deps in graph.values_mut() {
        deps.retain(|d| modules.contains(d));
    }
    graph
}

/// A circle of `graph`, if it has one.
fn circle(graph: &BTreeMap<String, BTreeSet<String>>) -> Option<Vec<String>> {
    fn visit(
        n: &str,
        g: &BTreeMap<String, BTreeSet<String>>,
        path: &mut Vec<String>,
        done: &mut BTreeSet<String>,
    ) -> Option<Vec<String>> {
        if let Some(i) = path.iter().position(|p| p == n) {
            let mut c = path[i..].to_vec();
            c.push(n.to_string());
            return Some(c);
        }
        if done.contains(n) {
            return None;
        }
        path.push(n.to_string());
        for d in g.get(n).into_iter().flatten() {
            if let Some(c) = visit(d, g, path, done) {
                return Some(c);
            }
        }
        path.pop();
        done.insert(n.to_string());
        None
    }
    let mut done = BTreeSet::new();
    for n in graph.keys() {
        if let Some(c) = visit(n, graph, &mut Vec::new(), &mut done) {
            return Some(c);
        }
    }
    None
}

#[test]
fn no_crate_has_an_import_circle_between_its_modules() {
    let mut checked = 0;
    for m in members() {
        let src = m.join("src");
        if !src.is_dir() {
            continue;
        }
        let graph = module_graph(&src);
        checked += graph.len();
        if let Some(c) = circle(&graph) {
            panic!(
                "{}: its modules import each other in a circle: {}",
                m.display(),
                c.join(" → ")
            );
        }
    }
    assert!(checked > 40, "modules seen: {checked}");
}

#[test]
fn the_circle_check_sees_a_circle() {
    let g: BTreeMap<String, BTreeSet<String>> = [
        ("a", vec!["b"]),
        ("b", vec!["c"]),
        ("c", vec!["a"]),
        ("d", vec![]),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v.into_iter().map(String::from).collect()))
    .collect();
    assert_eq!(circle(&g).unwrap(), ["a", "b", "c", "a"]);
    // and the graph of fmu-src has the edges the layering is made of
    let fmu_src = module_graph(&root().join("fmu-src/src"));
    assert!(fmu_src["ffi"].contains("instance"));
    assert!(fmu_src["fmi3"].contains("instance"));
    assert!(!fmu_src["instance"].contains("fmi3"));
}

/// In the models' sources, the variable table's builders and the dependency lists name
/// value references by their declared constants (`vr::TCP`, `Inputs::VR_PORT_C`,
/// `VR_X_CLOG`), never by number: renumbering a declaration cannot leave a stale copy.
#[test]
fn the_models_name_value_references_by_their_constants() {
    let builders = [
        "V::real(",
        "V::integer(",
        "V::boolean(",
        "V::string(",
        "feedthrough(&[",
        "depends_on(&[",
    ];
    let mut files = Vec::new();
    for dir in ["models/leachate-robot/src", "models/clog-contact/src"] {
        rust_files(&root().join(dir), &mut files);
    }
    let mut numeric = Vec::new();
    let mut named = 0;
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            for b in builders {
                let mut rest = line;
                while let Some(i) = rest.find(b) {
                    rest = &rest[i + b.len()..];
                    match rest.trim_start().chars().next() {
                        Some(c) if c.is_ascii_digit() => {
                            numeric.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()))
                        }
                        Some(c) if c.is_ascii_alphabetic() => named += 1,
                        _ => {}
                    }
                }
            }
        }
    }
    assert!(
        numeric.is_empty(),
        "numbers where a constant belongs: {numeric:#?}"
    );
    assert!(named > 30, "the scan found the table's builders ({named})");
}
