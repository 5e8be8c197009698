//! No import circles (issue 19): the modules of the string crate (`src/`) and of the
//! drawworks crate (`drawworks/src/`) form a graph without cycles, so each module can be
//! read, tested and moved with only the ones below it.
//!
//! A module depends on another when any of its files names it by a `crate::` path (a
//! `use`, a path in code, or an intra-doc link: rustdoc resolves those too), through
//! `crate::{a, b::C}` groups, through the crate root's re-exports (`crate::Error` is
//! `error`'s) or by a `super::` path that climbs out of it to the crate root. A module is
//! a top-level file `src/x.rs` or folder `src/x/` with all its submodules; the crate root
//! (`lib.rs`) is no module of the graph. Paths inside a module (`super::` of its test
//! module or of a submodule) stay inside it. A cycle is printed with the file and line of
//! each of its edges.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// One source file: where it is (for messages), its module path below the crate root
/// (`["solver", "sweep"]` for `src/solver/sweep.rs`) and its text.
struct SourceFile {
    label: String,
    module_path: Vec<String>,
    text: String,
}

/// Module → module it depends on → the first place that says so (`file:line`).
type Graph = BTreeMap<String, BTreeMap<String, String>>;

/// The source files of the crate in `src` (a `src/` folder) but `lib.rs`, and the text of
/// `lib.rs`.
fn read_crate(src: &Path) -> (Vec<SourceFile>, String) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    let mut stack = vec![src.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|e| e != "rs") {
                continue;
            }
            let relative = path.strip_prefix(src).unwrap();
            let mut module_path: Vec<String> = relative
                .iter()
                .map(|c| c.to_string_lossy().trim_end_matches(".rs").to_string())
                .collect();
            if module_path.last().is_some_and(|m| m == "mod") {
                module_path.pop();
            }
            if module_path == ["lib"] || module_path == ["main"] {
                continue;
            }
            files.push(SourceFile {
                label: path
                    .strip_prefix(root)
                    .unwrap_or(&path)
                    .display()
                    .to_string(),
                module_path,
                text: std::fs::read_to_string(&path).unwrap(),
            });
        }
    }
    files.sort_by(|a, b| a.label.cmp(&b.label));
    let lib = std::fs::read_to_string(src.join("lib.rs")).unwrap();
    (files, lib)
}

/// `text` with comments, string and character literals blanked (newlines kept, so
/// offsets and lines stay), for finding the braces of inline `mod x { }` blocks.
fn code_only(text: &str) -> String {
    let b = text.as_bytes();
    let mut out = b.to_vec();
    let blank = |out: &mut Vec<u8>, from: usize, to: usize| {
        for c in &mut out[from..to.min(b.len())] {
            if *c != b'\n' {
                *c = b' ';
            }
        }
    };
    let mut i = 0;
    while i < b.len() {
        let rest = &b[i..];
        let start = i;
        if rest.starts_with(b"//") {
            i += rest.iter().position(|&c| c == b'\n').unwrap_or(rest.len());
        } else if rest.starts_with(b"/*") {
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
        } else if rest[0] == b'r'
            && rest[1..].iter().find(|&&c| c != b'#') == Some(&b'"')
            && (i == 0
                || !is_ident(b[i - 1])
                || (b[i - 1] == b'b' && (i < 2 || !is_ident(b[i - 2]))))
        {
            // A raw string r"..", r#".."# (or br".."); `r#type`, a raw identifier, is not.
            let hashes = rest[1..].iter().take_while(|&&c| c == b'#').count();
            let close: Vec<u8> = std::iter::once(b'"')
                .chain(std::iter::repeat_n(b'#', hashes))
                .collect();
            i += 2 + hashes;
            while i < b.len() && !b[i..].starts_with(&close) {
                i += 1;
            }
            i += close.len();
        } else if rest[0] == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' {
                i += if b[i] == b'\\' { 2 } else { 1 };
            }
            i += 1;
        } else if rest[0] == b'\'' && rest.len() > 2 && (rest[1] == b'\\' || rest[2] == b'\'') {
            // A character literal ('{', '\n', '\''); a lifetime ('a) has no closing quote.
            i += 2;
            while i < b.len() && b[i] != b'\'' {
                i += if b[i] == b'\\' { 2 } else { 1 };
            }
            i += 1;
        } else {
            i += 1;
            continue;
        }
        blank(&mut out, start, i);
    }
    String::from_utf8(out).expect("only ASCII was blanked")
}

fn is_ident(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// The identifier at the start of `s`.
fn ident(s: &str) -> &str {
    &s[..s.bytes().position(|c| !is_ident(c)).unwrap_or(s.len())]
}

/// The byte ranges of the inline module blocks (`mod tests { ... }`) of a file.
fn inline_modules(code: &str, label: &str) -> Vec<(usize, usize)> {
    let b = code.as_bytes();
    let mut blocks = Vec::new();
    let mut from = 0;
    while let Some(found) = code[from..].find("mod ") {
        let at = from + found;
        from = at + 4;
        if at > 0 && is_ident(b[at - 1]) {
            continue;
        }
        let name = ident(code[from..].trim_start());
        let after = code[from..].trim_start()[name.len()..].trim_start();
        if name.is_empty() || !after.starts_with('{') {
            continue; // `mod x;` or not a module item
        }
        let open = code.len() - after.len();
        let mut depth = 0usize;
        let close = (open..b.len())
            .find(|&i| {
                match b[i] {
                    b'{' => depth += 1,
                    b'}' => depth -= 1,
                    _ => {}
                }
                depth == 0
            })
            .unwrap_or_else(|| panic!("{label}: the braces of `mod {name}` do not close"));
        blocks.push((open, close));
    }
    blocks
}

/// The first identifiers of the items of the `{...}` group at the start of `s`
/// (`{a, b::C, d::{e, f}}` → a, b, d).
fn group_heads(s: &str) -> Vec<&str> {
    let mut heads = Vec::new();
    let (mut depth, mut item_start) = (0usize, 1);
    for (i, c) in s.char_indices() {
        match c {
            '{' => {
                depth += 1;
                if depth == 1 {
                    item_start = i + 1;
                }
            }
            '}' | ',' if depth == 1 => {
                let head = ident(s[item_start..].trim_start());
                if !head.is_empty() {
                    heads.push(head);
                }
                item_start = i + 1;
                if c == '}' {
                    break;
                }
            }
            '}' => depth -= 1,
            _ => {}
        }
    }
    heads
}

/// The crate root's re-exports: item name → module (`pub use error::{Error, Result};`).
fn reexports(lib: &str) -> BTreeMap<String, String> {
    let mut map = BTreeMap::new();
    for line in lib.lines() {
        let Some(rest) = line.trim().strip_prefix("pub use ") else {
            continue;
        };
        let module = ident(rest);
        let rest = &rest[module.len()..];
        let Some(items) = rest.strip_prefix("::") else {
            continue;
        };
        let names = if items.starts_with('{') {
            group_heads(items)
        } else {
            vec![ident(items)]
        };
        for name in names {
            map.insert(name.to_string(), module.to_string());
        }
    }
    map
}

/// The modules a path names right after its `crate::` (or the `super::` that reaches the
/// root): one identifier or the heads of a `{...}` group.
fn after_path(s: &str) -> Vec<&str> {
    if s.starts_with('{') {
        group_heads(s)
    } else {
        vec![ident(s)]
    }
}

/// The module graph of `files` (crate root re-exports `lib`).
fn module_graph(files: &[SourceFile], lib: &str) -> Graph {
    let modules: BTreeSet<&str> = files.iter().map(|f| f.module_path[0].as_str()).collect();
    let reexported = reexports(lib);
    let resolve = |name: &str| -> Option<String> {
        if modules.contains(name) {
            Some(name.to_string())
        } else {
            reexported
                .get(name)
                .filter(|m| modules.contains(m.as_str()))
                .cloned()
        }
    };
    let mut graph: Graph = modules
        .iter()
        .map(|m| (m.to_string(), BTreeMap::new()))
        .collect();
    for file in files {
        let this = &file.module_path[0];
        let blocks = inline_modules(&code_only(&file.text), &file.label);
        let text = file.text.as_str();
        let mut add = |offset: usize, names: Vec<&str>| {
            let line = text[..offset].matches('\n').count() + 1;
            for target in names.into_iter().filter_map(&resolve) {
                if &target != this {
                    graph
                        .get_mut(this)
                        .unwrap()
                        .entry(target)
                        .or_insert_with(|| format!("{}:{line}", file.label));
                }
            }
        };
        for (at, _) in text.match_indices("crate::") {
            let before = text[..at].bytes().next_back();
            if before.is_some_and(|c| is_ident(c) || c == b'$' || c == b':') {
                continue; // `$crate::` of a macro, `dynamic_torque_drag::crate::`-like tails
            }
            add(at, after_path(&text[at + "crate::".len()..]));
        }
        let mut from = 0;
        while let Some(found) = text[from..].find("super::") {
            let at = from + found;
            let mut end = at;
            let mut climbs = 0;
            while text[end..].starts_with("super::") {
                climbs += 1;
                end += "super::".len();
            }
            from = end;
            if at > 0 && (is_ident(text.as_bytes()[at - 1]) || text.as_bytes()[at - 1] == b':') {
                continue;
            }
            let depth = file.module_path.len()
                + blocks
                    .iter()
                    .filter(|&&(open, close)| open < at && at < close)
                    .count();
            assert!(
                climbs <= depth,
                "{}: `super::` x{climbs} climbs above the crate root",
                file.label
            );
            if climbs == depth {
                add(at, after_path(&text[end..]));
            }
        }
    }
    graph
}

/// Every cycle of `graph`, one per strongly connected component of more than one module
/// (Tarjan), each as its modules in order with the place of each edge.
fn cycles(graph: &Graph) -> Vec<String> {
    struct Tarjan<'g> {
        graph: &'g Graph,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        components: Vec<Vec<&'g str>>,
    }
    impl<'g> Tarjan<'g> {
        fn visit(&mut self, v: &'g str) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            for w in self.graph[v].keys() {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let low = self.low[v].min(self.low[w]);
                    self.low.insert(v, low);
                } else if self.stack.contains(&w) {
                    let low = self.low[v].min(self.index[w]);
                    self.low.insert(v, low);
                }
            }
            if self.low[v] == self.index[v] {
                let at = self.stack.iter().position(|&x| x == v).unwrap();
                self.components.push(self.stack.split_off(at));
            }
        }
    }
    let mut t = Tarjan {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        components: Vec::new(),
    };
    for v in graph.keys() {
        if !t.index.contains_key(v.as_str()) {
            t.visit(v);
        }
    }
    let mut found = Vec::new();
    for component in t.components.iter().filter(|c| c.len() > 1) {
        // The shortest way back to the component's first module, breadth first.
        let start = component.iter().min().unwrap();
        let mut previous: BTreeMap<&str, &str> = BTreeMap::new();
        let mut queue = std::collections::VecDeque::from([*start]);
        'search: while let Some(v) = queue.pop_front() {
            for w in graph[v].keys().map(String::as_str) {
                if !component.contains(&w) || previous.contains_key(w) {
                    continue;
                }
                previous.insert(w, v);
                if w == *start {
                    break 'search;
                }
                queue.push_back(w);
            }
        }
        let mut path = vec![*start];
        let mut v = previous[start];
        while v != *start {
            path.push(v);
            v = previous[v];
        }
        path.push(start);
        path.reverse();
        let steps: Vec<String> = path
            .windows(2)
            .map(|e| format!("{} -> {} ({})", e[0], e[1], graph[e[0]][e[1]]))
            .collect();
        found.push(format!(
            "modules {{{}}} import each other: {}",
            component
                .iter()
                .copied()
                .collect::<BTreeSet<_>>()
                .into_iter()
                .collect::<Vec<_>>()
                .join(", "),
            steps.join(", ")
        ));
    }
    found
}

/// The graph of the crate in `src` (relative to the workspace root), checked for cycles.
fn assert_acyclic(src: &str, expected_edge: (&str, &str)) {
    let dir: PathBuf = Path::new(env!("CARGO_MANIFEST_DIR")).join(src);
    let (files, lib) = read_crate(&dir);
    let graph = module_graph(&files, &lib);
    // The scan sees the crate: an edge every reader knows is there.
    assert!(
        graph[expected_edge.0].contains_key(expected_edge.1),
        "{src}: the scan missed {} -> {}: {graph:#?}",
        expected_edge.0,
        expected_edge.1
    );
    let found = cycles(&graph);
    assert!(
        found.is_empty(),
        "{src}: the module graph has cycles (move the shared item to the module that owns it, or to one both use):\n{}",
        found.join("\n")
    );
}

#[test]
fn the_string_crates_modules_import_no_circle() {
    assert_acyclic("src", ("solver", "mesh"));
}

#[test]
fn the_drawworks_modules_import_no_circle() {
    assert_acyclic("drawworks/src", ("model", "config"));
}

/// The scan on a made-up crate: every way of naming a module counts, the paths that stay
/// inside a module do not, and a cycle is reported with its places.
#[test]
fn the_scan_finds_each_kind_of_import_and_reports_a_cycle() {
    let file = |label: &str, module_path: &[&str], text: &str| SourceFile {
        label: label.to_string(),
        module_path: module_path.iter().map(|m| m.to_string()).collect(),
        text: text.to_string(),
    };
    let lib = "pub mod a;\npub use b::{Thing, Other};\npub use c::Single;\n";
    let files = [
        file(
            "a.rs",
            &["a"],
            "use crate::{b::X, d};\n#[cfg(test)]\nmod tests {\n    use super::*;\n    const S: &str = \"}\";\n}\n",
        ),
        file(
            "b.rs",
            &["b"],
            "/// Uses [`crate::Single`].\npub struct Thing;\nmacro_rules! m { () => { $crate::a::f() } }\n",
        ),
        file("c/mod.rs", &["c"], "mod inner;\n"),
        file(
            "c/inner.rs",
            &["c", "inner"],
            "use super::super::e::Y;\nuse super::Z;\nfn f<'a>(_: &'a str) -> char { '{' }\n",
        ),
        file(
            "d.rs",
            &["d"],
            "// not a path: tcrate::c\nfn g() -> crate::Thing { todo!() }\n",
        ),
        file(
            "e.rs",
            &["e"],
            "mod tests { fn h() { super::super::a::f(); } }\n",
        ),
    ];
    let graph = module_graph(&files, lib);
    let edges: Vec<(&str, &str)> = graph
        .iter()
        .flat_map(|(from, to)| to.keys().map(move |t| (from.as_str(), t.as_str())))
        .collect();
    assert_eq!(
        edges,
        [
            ("a", "b"),
            ("a", "d"),
            ("b", "c"),
            ("c", "e"),
            ("d", "b"),
            ("e", "a")
        ]
    );
    assert_eq!(graph["d"]["b"], "d.rs:2");
    let found = cycles(&graph);
    assert_eq!(found.len(), 1, "{found:?}");
    assert_eq!(
        found[0],
        "modules {a, b, c, d, e} import each other: a -> b (a.rs:1), b -> c (b.rs:1), c -> e (c/inner.rs:1), e -> a (e.rs:1)"
    );
}
