//! Architecture rules, checked on the sources under `src/` and on `ARCHITECTURE.md`:
//!
//! 1. type names are unique (a struct/enum/trait/type-alias name declared `pub` somewhere is declared
//!    once in all, whatever the visibility of the others; no two enums with the same set of variant
//!    names);
//! 2. the file-level import graph has no cycles and no file imports a file of a later layer;
//! 3. no file is longer than [`MAX_LINES`] lines unless ARCHITECTURE.md's "Long files" table says why;
//! 4. ARCHITECTURE.md's "Layers" table lists every file once, in layer order, and its "Concepts"
//!    table names each concept once, each type once, in a file that declares it.
//!
//! Every check is a plain function of the parsed inputs (relative path under `src/` -> source text,
//! and the ARCHITECTURE.md text) returning the violations, so the same functions are unit-tested on
//! small fixtures that break each rule (module `fixtures` at the end of this file). The tree is read
//! when the tests run: nothing here names a file of `src/`.
//!
//! `cargo test --test architecture -- --nocapture` also prints each file's layer and imports
//! (`show_import_graph`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Relative path under `src/` (`/`-separated, e.g. `io/write.rs`) -> source text.
type Sources = BTreeMap<String, String>;

/// Longest file (in lines) allowed without an entry in the "Long files" table.
const MAX_LINES: usize = 600;

// ------------------------------------------------------------------------------------------------
// Reading the tree

fn read_sources(dir: &Path, rel: &str, out: &mut Sources) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("reading {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .collect();
    entries.sort();
    for p in entries {
        let name = p.file_name().expect("file name").to_string_lossy().into_owned();
        let r = if rel.is_empty() { name.clone() } else { format!("{rel}/{name}") };
        if p.is_dir() {
            read_sources(&p, &r, out);
        } else if name.ends_with(".rs") {
            let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("reading {}: {e}", p.display()));
            out.insert(r, text);
        }
    }
}

fn real_sources() -> Sources {
    let mut out = Sources::new();
    read_sources(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src"), "", &mut out);
    assert!(out.contains_key("lib.rs"), "src/lib.rs not found under {}", env!("CARGO_MANIFEST_DIR"));
    out
}

/// ARCHITECTURE.md, or an empty text (every check of it then reports what is missing).
fn real_architecture() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("ARCHITECTURE.md")).unwrap_or_default()
}

fn assert_none(rule: &str, violations: Vec<String>) {
    assert!(
        violations.is_empty(),
        "{rule}: {} violation(s):\n  {}",
        violations.len(),
        violations.join("\n  ")
    );
}

// ------------------------------------------------------------------------------------------------
// Lexing: tokens outside comments, string and char literals

/// The part of a file before its test section: everything from a line `#[cfg(test)]` followed by
/// `mod tests` (attribute and blank lines may come between) to the end is dropped.
fn code_part(src: &str) -> &str {
    let mut offsets = Vec::new();
    let mut at = 0;
    for line in src.split_inclusive('\n') {
        offsets.push((at, line.trim()));
        at += line.len();
    }
    for (k, (start, line)) in offsets.iter().enumerate() {
        if *line != "#[cfg(test)]" {
            continue;
        }
        let next = offsets[k + 1..].iter().map(|(_, l)| *l).find(|l| !l.is_empty() && !l.starts_with("#["));
        if next.is_some_and(|l| l.starts_with("mod tests") || l.starts_with("pub mod tests")) {
            return &src[..*start];
        }
    }
    src
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Ident,
    Punct,
    Literal,
    Lifetime,
}

#[derive(Clone, Debug)]
struct Token {
    kind: Kind,
    text: String,
    line: usize,
}

fn is_ident_start(c: char) -> bool {
    c.is_alphabetic() || c == '_'
}

fn is_ident_char(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Rust tokens of `src` (comments, doc comments included, dropped; string and char literals as one
/// `Literal` token each; `::` as one `Punct` token; `r#name` as `name`).
fn lex(src: &str) -> Vec<Token> {
    let c: Vec<char> = src.chars().collect();
    let n = c.len();
    let at = |k: usize| if k < n { c[k] } else { '\0' };
    let mut toks = Vec::new();
    let (mut i, mut line) = (0, 1);
    // skips a quoted literal whose opening quote is at `i`; returns the index after the closing quote
    let quoted = |mut i: usize, q: char, line: &mut usize| {
        i += 1;
        while i < n && c[i] != q {
            if c[i] == '\\' {
                i += 1;
            }
            if at(i) == '\n' {
                *line += 1;
            }
            i += 1;
        }
        i + 1
    };
    while i < n {
        let ch = c[i];
        let start_line = line;
        if ch == '\n' {
            line += 1;
            i += 1;
            continue;
        }
        if ch.is_whitespace() {
            i += 1;
            continue;
        }
        if ch == '/' && at(i + 1) == '/' {
            while i < n && c[i] != '\n' {
                i += 1;
            }
            continue;
        }
        if ch == '/' && at(i + 1) == '*' {
            let mut depth = 0;
            while i < n {
                if c[i] == '/' && at(i + 1) == '*' {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && at(i + 1) == '/' {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    if c[i] == '\n' {
                        line += 1;
                    }
                    i += 1;
                }
            }
            continue;
        }
        let push =
            |kind, text: String, toks: &mut Vec<Token>| toks.push(Token { kind, text, line: start_line });
        // raw strings: r"..", r#".."#, br"..", cr".."
        let raw_at = match (ch, at(i + 1)) {
            ('b' | 'c', 'r') => Some(i + 2),
            ('r', _) => Some(i + 1),
            _ => None,
        };
        if let Some(q) = raw_at {
            let hashes = (q..n).take_while(|&k| c[k] == '#').count();
            if at(q + hashes) == '"' {
                let mut k = q + hashes + 1;
                while k < n && !(c[k] == '"' && (1..=hashes).all(|h| at(k + h) == '#')) {
                    if c[k] == '\n' {
                        line += 1;
                    }
                    k += 1;
                }
                i = k + 1 + hashes;
                push(Kind::Literal, "\"\"".into(), &mut toks);
                continue;
            }
        }
        if ch == 'r' && at(i + 1) == '#' && is_ident_start(at(i + 2)) {
            let s = i + 2;
            i = s;
            while i < n && is_ident_char(c[i]) {
                i += 1;
            }
            push(Kind::Ident, c[s..i].iter().collect(), &mut toks);
            continue;
        }
        if (ch == 'b' || ch == 'c') && at(i + 1) == '"' {
            i = quoted(i + 1, '"', &mut line);
            push(Kind::Literal, "\"\"".into(), &mut toks);
            continue;
        }
        if ch == 'b' && at(i + 1) == '\'' {
            i = quoted(i + 1, '\'', &mut line);
            push(Kind::Literal, "''".into(), &mut toks);
            continue;
        }
        if ch == '"' {
            i = quoted(i, '"', &mut line);
            push(Kind::Literal, "\"\"".into(), &mut toks);
            continue;
        }
        if ch == '\'' {
            if at(i + 1) == '\\' || (at(i + 2) == '\'' && at(i + 1) != '\'') {
                i = quoted(i, '\'', &mut line);
                push(Kind::Literal, "''".into(), &mut toks);
            } else {
                let s = i;
                i += 1;
                while i < n && is_ident_char(c[i]) {
                    i += 1;
                }
                push(Kind::Lifetime, c[s..i].iter().collect(), &mut toks);
            }
            continue;
        }
        if is_ident_start(ch) {
            let s = i;
            while i < n && is_ident_char(c[i]) {
                i += 1;
            }
            push(Kind::Ident, c[s..i].iter().collect(), &mut toks);
            continue;
        }
        if ch.is_ascii_digit() {
            let s = i;
            let hex = ch == '0' && matches!(at(i + 1), 'x' | 'o' | 'b');
            while i < n {
                let d = c[i];
                let fraction = d == '.' && at(i + 1).is_ascii_digit();
                let exponent_sign = !hex && matches!(d, '+' | '-') && matches!(c[i - 1], 'e' | 'E');
                if is_ident_char(d) || fraction || exponent_sign {
                    i += 1;
                } else {
                    break;
                }
            }
            push(Kind::Literal, c[s..i].iter().collect(), &mut toks);
            continue;
        }
        if ch == ':' && at(i + 1) == ':' {
            i += 2;
            push(Kind::Punct, "::".into(), &mut toks);
            continue;
        }
        i += 1;
        push(Kind::Punct, ch.to_string(), &mut toks);
    }
    toks
}

/// Text of token `i`, or "" past the end.
fn tx(toks: &[Token], i: usize) -> &str {
    toks.get(i).map_or("", |t| t.text.as_str())
}

fn is_ident(toks: &[Token], i: usize) -> bool {
    toks.get(i).is_some_and(|t| t.kind == Kind::Ident)
}

/// Index after the bracket closing the one opened at `open` (`(`, `[` or `{`).
fn after_group(toks: &[Token], open: usize) -> usize {
    let mut depth = 0i32;
    for (k, t) in toks.iter().enumerate().skip(open) {
        match t.text.as_str() {
            "(" | "[" | "{" => depth += 1,
            ")" | "]" | "}" => {
                depth -= 1;
                if depth == 0 {
                    return k + 1;
                }
            }
            _ => {}
        }
    }
    toks.len()
}

/// The visibility written before the item keyword at `i` (skipping `unsafe`/`auto`), if any:
/// `pub`, `pub(crate)`, `pub(super)`, `pub(in ...)`.
fn visibility(toks: &[Token], i: usize) -> Option<String> {
    let mut k = i;
    while k > 0 && matches!(tx(toks, k - 1), "unsafe" | "auto") {
        k -= 1;
    }
    if k == 0 {
        return None;
    }
    if tx(toks, k - 1) == "pub" {
        return Some("pub".into());
    }
    if tx(toks, k - 1) == ")" {
        let mut depth = 0;
        for j in (0..k).rev() {
            match tx(toks, j) {
                ")" => depth += 1,
                "(" => {
                    depth -= 1;
                    if depth == 0 {
                        if j > 0 && tx(toks, j - 1) == "pub" {
                            let inner: Vec<&str> = (j + 1..k - 1).map(|m| tx(toks, m)).collect();
                            return Some(format!("pub({})", inner.join(" ").replace(" :: ", "::")));
                        }
                        return None;
                    }
                }
                _ => {}
            }
        }
    }
    None
}

// ------------------------------------------------------------------------------------------------
// Declarations

/// A struct, enum, trait or type alias declared in a file (associated types of impls and traits are
/// not declarations).
#[derive(Clone, Debug)]
struct Decl {
    keyword: &'static str,
    name: String,
    vis: Option<String>,
    line: usize,
    /// Variant names of an enum, in order.
    variants: Vec<String>,
}

/// Whether the block whose header starts at token `s` is an `impl` or `trait` block.
fn header_is_impl_or_trait(toks: &[Token], mut s: usize, open: usize) -> bool {
    while s < open {
        match tx(toks, s) {
            "#" => s = after_group(toks, s + 1 + usize::from(tx(toks, s + 1) == "!")),
            "pub" if tx(toks, s + 1) == "(" => s = after_group(toks, s + 1),
            "pub" | "unsafe" | "default" | "auto" => s += 1,
            "impl" | "trait" => return true,
            _ => return false,
        }
    }
    false
}

/// Variant names of the enum body opened at `open`: at the body's top level, the first identifier of
/// each comma-separated entry after its attributes.
fn enum_variants(toks: &[Token], open: usize) -> Vec<String> {
    let mut out = Vec::new();
    let mut expect_name = true;
    let mut i = open + 1;
    while i < toks.len() {
        match tx(toks, i) {
            "}" => break,
            "," => {
                expect_name = true;
                i += 1;
            }
            "#" => i = after_group(toks, i + 1 + usize::from(tx(toks, i + 1) == "!")),
            "(" | "[" | "{" => i = after_group(toks, i),
            _ => {
                if expect_name && is_ident(toks, i) {
                    out.push(toks[i].text.clone());
                    expect_name = false;
                }
                i += 1;
            }
        }
    }
    out
}

/// Struct, enum, trait and type-alias declarations of `toks` (any visibility, any nesting).
fn declarations(toks: &[Token]) -> Vec<Decl> {
    // per open brace: is it an impl/trait block, and the paren/bracket depth inside it
    let mut blocks: Vec<(bool, i32)> = vec![(false, 0)];
    let mut header = 0;
    let mut out = Vec::new();
    for i in 0..toks.len() {
        let t = tx(toks, i);
        match t {
            "{" => {
                blocks.push((header_is_impl_or_trait(toks, header, i), 0));
                header = i + 1;
            }
            "}" => {
                if blocks.len() > 1 {
                    blocks.pop();
                }
                header = i + 1;
            }
            "(" | "[" => blocks.last_mut().expect("block").1 += 1,
            ")" | "]" => blocks.last_mut().expect("block").1 -= 1,
            ";" if blocks.last().expect("block").1 <= 0 => header = i + 1,
            _ => {}
        }
        let keyword = match t {
            "struct" => "struct",
            "enum" => "enum",
            "trait" => "trait",
            "type" => "type",
            _ => continue,
        };
        if toks[i].kind != Kind::Ident || !is_ident(toks, i + 1) || (i > 0 && tx(toks, i - 1) == "::") {
            continue;
        }
        if keyword == "type" && blocks.last().expect("block").0 {
            continue;
        }
        let mut variants = Vec::new();
        if keyword == "enum" {
            if let Some(open) = (i + 2..toks.len()).find(|&k| matches!(tx(toks, k), "{" | ";")) {
                if tx(toks, open) == "{" {
                    variants = enum_variants(toks, open);
                }
            }
        }
        out.push(Decl {
            keyword,
            name: toks[i + 1].text.clone(),
            vis: visibility(toks, i),
            line: toks[i].line,
            variants,
        });
    }
    out
}

/// Names of items a file declares (types, functions, constants, statics, modules), for glob re-exports.
fn item_names(toks: &[Token]) -> BTreeSet<String> {
    let keywords = ["struct", "enum", "trait", "type", "fn", "const", "static", "mod", "union"];
    (0..toks.len().saturating_sub(1))
        .filter(|&i| keywords.contains(&tx(toks, i)) && is_ident(toks, i + 1))
        .map(|i| toks[i + 1].text.clone())
        .collect()
}

fn file_declarations(src: &Sources) -> BTreeMap<&str, Vec<Decl>> {
    src.iter().map(|(f, text)| (f.as_str(), declarations(&lex(code_part(text))))).collect()
}

// ------------------------------------------------------------------------------------------------
// Rule 1: unique type names

/// Every struct/enum/trait/type-alias name that is declared `pub` (any `pub(...)` too) somewhere
/// under src/ is declared once in all (test sections ignored).
fn check_unique_type_names(src: &Sources) -> Vec<String> {
    let mut by_name: BTreeMap<&str, Vec<(&str, &Decl)>> = BTreeMap::new();
    let decls = file_declarations(src);
    for (file, ds) in &decls {
        for d in ds {
            by_name.entry(d.name.as_str()).or_default().push((*file, d));
        }
    }
    let mut out = Vec::new();
    for (name, ds) in by_name {
        if ds.len() > 1 && ds.iter().any(|(_, d)| d.vis.is_some()) {
            let places: Vec<String> = ds
                .iter()
                .map(|(f, d)| {
                    let vis = d.vis.as_deref().map_or(String::new(), |v| format!("{v} "));
                    format!("{f}:{} ({vis}{})", d.line, d.keyword)
                })
                .collect();
            out.push(format!("type name `{name}` declared {} times: {}", ds.len(), places.join(", ")));
        }
    }
    out
}

/// No two enums (any visibility) under src/ have the same set of variant names.
fn check_enum_variant_sets(src: &Sources) -> Vec<String> {
    let mut by_set: BTreeMap<BTreeSet<&str>, Vec<String>> = BTreeMap::new();
    let decls = file_declarations(src);
    for (file, ds) in &decls {
        for d in ds.iter().filter(|d| d.keyword == "enum" && !d.variants.is_empty()) {
            let set = d.variants.iter().map(String::as_str).collect();
            by_set.entry(set).or_default().push(format!("`{}` ({file}:{})", d.name, d.line));
        }
    }
    by_set
        .into_iter()
        .filter(|(_, enums)| enums.len() > 1)
        .map(|(set, enums)| {
            let set: Vec<&str> = set.into_iter().collect();
            format!("enums with the same variants {{{}}}: {}", set.join(", "), enums.join(", "))
        })
        .collect()
}

// ------------------------------------------------------------------------------------------------
// Rule 2: the import graph

/// One path a `use` declaration brings in.
#[derive(Clone, Debug, PartialEq)]
struct UseItem {
    /// Segments as written (`crate`, `self`, `super`, `::` kept), without a trailing `self`.
    path: Vec<String>,
    /// The name it binds (the alias, or the last segment); `None` for globs and `as _`.
    name: Option<String>,
    glob: bool,
}

#[derive(Clone, Debug)]
struct UseDecl {
    public: bool,
    line: usize,
    items: Vec<UseItem>,
    /// Token range of the declaration, `use` to `;`.
    span: (usize, usize),
}

/// Parses the use tree at `*i` under `prefix`, pushing its leaves.
fn use_tree(toks: &[Token], i: &mut usize, prefix: Vec<String>, out: &mut Vec<UseItem>) {
    let mut path = prefix;
    loop {
        match tx(toks, *i) {
            "::" => {
                if path.is_empty() {
                    path.push("::".into());
                }
                *i += 1;
            }
            "$" => *i += 1,
            "*" => {
                *i += 1;
                out.push(UseItem { path, name: None, glob: true });
                return;
            }
            "{" => {
                *i += 1;
                while *i < toks.len() && tx(toks, *i) != "}" {
                    let before = *i;
                    use_tree(toks, i, path.clone(), out);
                    if tx(toks, *i) == "," || *i == before {
                        *i += 1;
                    }
                }
                *i += 1;
                return;
            }
            _ if is_ident(toks, *i) => {
                let seg = toks[*i].text.clone();
                if seg != "self" || path.is_empty() {
                    path.push(seg);
                }
                *i += 1;
                if tx(toks, *i) == "::" {
                    *i += 1;
                    continue;
                }
                let name = if tx(toks, *i) == "as" {
                    let alias = tx(toks, *i + 1).to_string();
                    *i += 2;
                    (alias != "_").then_some(alias)
                } else {
                    path.last().cloned()
                };
                out.push(UseItem { path, name, glob: false });
                return;
            }
            _ => return,
        }
    }
}

fn use_decls(toks: &[Token]) -> Vec<UseDecl> {
    let mut out = Vec::new();
    for i in 0..toks.len() {
        if toks[i].kind != Kind::Ident || toks[i].text != "use" {
            continue;
        }
        let mut items = Vec::new();
        let mut k = i + 1;
        use_tree(toks, &mut k, Vec::new(), &mut items);
        let end = (k..toks.len()).find(|&j| tx(toks, j) == ";").map_or(toks.len(), |j| j + 1);
        out.push(UseDecl {
            public: visibility(toks, i).is_some(),
            line: toks[i].line,
            items,
            span: (i, end),
        });
    }
    out
}

/// The module path of a file: `a/b.rs` -> a::b, `a/mod.rs` -> a, `lib.rs` -> the crate root.
fn module_of(file: &str) -> Vec<String> {
    let stem = file.strip_suffix(".rs").unwrap_or(file);
    let mut segs: Vec<String> = stem.split('/').map(String::from).collect();
    if segs.last().is_some_and(|s| s == "mod") || segs == ["lib"] {
        segs.pop();
    }
    segs
}

/// A facade file: its `pub use`s re-export, they are not its own imports.
fn is_facade(file: &str) -> bool {
    file == "lib.rs" || file.ends_with("/mod.rs") || file == "mod.rs"
}

/// One edge of the import graph: the first place the importing file names the imported one.
#[derive(Clone, Debug)]
struct Edge {
    line: usize,
    path: String,
}

type Graph = BTreeMap<String, BTreeMap<String, Edge>>;

struct Crate<'a> {
    modules: BTreeMap<Vec<String>, &'a str>,
    /// facade file -> re-exported name -> absolute path it names
    reexports: BTreeMap<&'a str, BTreeMap<String, Vec<String>>>,
    /// facade file -> modules it re-exports with `pub use path::*`
    globs: BTreeMap<&'a str, Vec<Vec<String>>>,
    items: BTreeMap<&'a str, BTreeSet<String>>,
}

impl Crate<'_> {
    /// `path` as written in the file of module `module`, made absolute (segments below the crate
    /// root); `None` for paths outside the crate (other crates, std, prelude names, local items).
    fn absolute(
        &self,
        module: &[String],
        path: &[String],
        aliases: &BTreeMap<String, Vec<String>>,
    ) -> Option<Vec<String>> {
        let first = path.first()?.as_str();
        let mut out: Vec<String>;
        let rest;
        match first {
            "crate" => {
                out = Vec::new();
                rest = &path[1..];
            }
            "self" => {
                out = module.to_vec();
                rest = &path[1..];
            }
            "super" => {
                out = module.to_vec();
                let mut k = 0;
                while path.get(k).is_some_and(|s| s == "super") {
                    out.pop()?;
                    k += 1;
                }
                rest = &path[k..];
            }
            "::" => return None,
            _ => {
                let mut child = module.to_vec();
                child.push(first.to_string());
                if self.modules.contains_key(&child) {
                    out = module.to_vec();
                    rest = path;
                } else if let Some(target) = aliases.get(first) {
                    out = target.clone();
                    rest = &path[1..];
                } else {
                    return None;
                }
            }
        }
        out.extend(rest.iter().cloned());
        Some(out)
    }

    /// The file an absolute path lands in: the file of its longest module prefix, or, when the rest
    /// names an item a facade re-exports, the file that defines it (chains followed).
    fn resolve(&self, path: &[String], depth: usize) -> Option<&str> {
        let k = (0..=path.len()).rev().find(|&k| self.modules.contains_key(&path[..k]))?;
        let file = self.modules[&path[..k]];
        let rest = &path[k..];
        if let (Some(name), true) = (rest.first(), depth < 32) {
            if let Some(target) = self.reexports.get(file).and_then(|m| m.get(name)) {
                let mut p = target.clone();
                p.extend(rest[1..].iter().cloned());
                if let Some(f) = self.resolve(&p, depth + 1) {
                    return Some(f);
                }
            }
            for g in self.globs.get(file).into_iter().flatten() {
                let mut p = g.clone();
                p.extend(rest.iter().cloned());
                if let Some(f) = self.resolve(&p, depth + 1) {
                    if f != file && self.items.get(f).is_some_and(|s| s.contains(name)) {
                        return Some(f);
                    }
                }
            }
        }
        Some(file)
    }
}

/// Idents that start a path but are keywords (never a module or an alias).
const PATH_KEYWORDS: [&str; 4] = ["crate", "self", "super", "Self"];

/// The file-level import graph of the library (`main.rs` excluded): edges from `use` declarations
/// (not a facade's `pub use`) and from paths in code starting with `crate`, `self`, `super` or a
/// name a `use` binds to a module (`use crate::a::{self as x}; x::f()`). A bare child-module path
/// in code (`child::f()` in a mod.rs) is not an edge. Self-edges dropped.
fn import_graph(src: &Sources) -> Graph {
    let files: BTreeMap<&str, (Vec<Token>, Vec<UseDecl>)> = src
        .iter()
        .filter(|(f, _)| f.as_str() != "main.rs")
        .map(|(f, text)| {
            let toks = lex(code_part(text));
            let uses = use_decls(&toks);
            (f.as_str(), (toks, uses))
        })
        .collect();
    let mut krate = Crate {
        modules: files.keys().map(|f| (module_of(f), *f)).collect(),
        reexports: BTreeMap::new(),
        globs: BTreeMap::new(),
        items: files.iter().map(|(f, (toks, _))| (*f, item_names(toks))).collect(),
    };
    let none = BTreeMap::new();
    for (f, (_, uses)) in &files {
        if !is_facade(f) {
            continue;
        }
        let module = module_of(f);
        for item in uses.iter().filter(|u| u.public).flat_map(|u| &u.items) {
            let Some(abs) = krate.absolute(&module, &item.path, &none) else { continue };
            if item.glob {
                krate.globs.entry(*f).or_default().push(abs);
            } else if let Some(name) = &item.name {
                krate.reexports.entry(*f).or_default().insert(name.clone(), abs);
            }
        }
    }
    let mut graph = Graph::new();
    for (f, (toks, uses)) in &files {
        let module = module_of(f);
        // names bound by `use` to a module of the crate (`use crate::a::{self as x}`), seeded with the
        // file's own child modules, which its code names bare (`ansur::percentile` in a mod.rs)
        let mut aliases: BTreeMap<String, Vec<String>> = krate
            .modules
            .keys()
            .filter(|m| m.len() == module.len() + 1 && m.starts_with(&module))
            .map(|m| (m[m.len() - 1].clone(), m.clone()))
            .collect();
        for _pass in 0..2 {
            for item in uses.iter().flat_map(|u| &u.items) {
                let (Some(name), false) = (&item.name, item.glob) else { continue };
                if let Some(abs) = krate.absolute(&module, &item.path, &aliases) {
                    if krate.modules.contains_key(&abs) {
                        aliases.insert(name.clone(), abs);
                    }
                }
            }
        }
        let edges = graph.entry(f.to_string()).or_default();
        let mut add = |path: &[String], line: usize| {
            let Some(abs) = krate.absolute(&module, path, &aliases) else { return };
            if let Some(target) = krate.resolve(&abs, 0) {
                if target != *f {
                    edges.entry(target.to_string()).or_insert(Edge { line, path: path.join("::") });
                }
            }
        };
        let mut in_use = vec![false; toks.len()];
        for u in uses {
            in_use[u.span.0..u.span.1].iter_mut().for_each(|b| *b = true);
            if u.public && is_facade(f) {
                continue;
            }
            for item in &u.items {
                add(&item.path, u.line);
            }
        }
        let mut i = 0;
        while i < toks.len() {
            let starts_path = !in_use[i]
                && is_ident(toks, i)
                && tx(toks, i + 1) == "::"
                && is_ident(toks, i + 2)
                && (i == 0 || !matches!(tx(toks, i - 1), "::" | "in"));
            if !starts_path {
                i += 1;
                continue;
            }
            let first = tx(toks, i);
            let relevant = matches!(first, "crate" | "self" | "super")
                || (!PATH_KEYWORDS.contains(&first) && aliases.contains_key(first));
            let mut path = vec![first.to_string()];
            let mut j = i + 1;
            while tx(toks, j) == "::" && is_ident(toks, j + 1) {
                path.push(toks[j + 1].text.clone());
                j += 2;
            }
            if relevant {
                add(&path, toks[i].line);
            }
            i = j;
        }
    }
    graph
}

/// Strongly connected components of more than one node (Tarjan), each sorted, in node order.
fn cycles(graph: &Graph) -> Vec<Vec<String>> {
    struct Tarjan<'g> {
        graph: &'g Graph,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        on_stack: BTreeSet<&'g str>,
        out: Vec<Vec<String>>,
    }
    impl<'g> Tarjan<'g> {
        fn visit(&mut self, v: &'g str) {
            let n = self.index.len();
            self.index.insert(v, n);
            self.low.insert(v, n);
            self.stack.push(v);
            self.on_stack.insert(v);
            for w in self.graph.get(v).into_iter().flat_map(|e| e.keys()) {
                let w = w.as_str();
                if !self.index.contains_key(w) {
                    self.visit(w);
                    let lw = self.low[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(lw);
                } else if self.on_stack.contains(w) {
                    let iw = self.index[w];
                    let lv = self.low.get_mut(v).expect("visited");
                    *lv = (*lv).min(iw);
                }
            }
            if self.low[v] == self.index[v] {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on_stack.remove(w);
                    comp.push(w.to_string());
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    comp.sort();
                    self.out.push(comp);
                }
            }
        }
    }
    let mut t = Tarjan {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !t.index.contains_key(v.as_str()) {
            t.visit(v);
        }
    }
    t.out.sort();
    t.out
}

/// No import cycle between files: each strongly connected component of more than one file, with
/// the imports inside it.
fn check_import_cycles(src: &Sources) -> Vec<String> {
    let graph = import_graph(src);
    cycles(&graph)
        .into_iter()
        .map(|comp| {
            let mut inside = Vec::new();
            for a in &comp {
                for (b, e) in &graph[a] {
                    if comp.contains(b) {
                        inside.push(format!("{a}:{} -> {b} (`{}`)", e.line, e.path));
                    }
                }
            }
            format!("import cycle between {}: {}", comp.join(", "), inside.join("; "))
        })
        .collect()
}

/// No file imports a file of a later layer (lib.rs and main.rs, in any layer, are not checked).
fn check_layer_imports(src: &Sources, arch: &str) -> Vec<String> {
    let layers = parse_layers(arch);
    if layers.rows.is_empty() {
        return vec!["ARCHITECTURE.md: no `## Layers` table rows; the layer of a file is unknown".into()];
    }
    let layer_of = layers.file_layers();
    let graph = import_graph(src);
    let mut out = Vec::new();
    for (a, edges) in &graph {
        let Some(&la) = layer_of.get(a.as_str()) else { continue };
        if a == "lib.rs" {
            continue;
        }
        for (b, e) in edges {
            let Some(&lb) = layer_of.get(b.as_str()) else { continue };
            if lb > la && b != "lib.rs" {
                out.push(format!(
                    "{a}:{} (layer {}) imports {b} (later layer {}) via `{}`",
                    e.line, layers.order[la], layers.order[lb], e.path
                ));
            }
        }
    }
    out
}

// ------------------------------------------------------------------------------------------------
// ARCHITECTURE.md tables

/// The lines (number, text) of the section whose heading line is `heading`, up to the next heading
/// of level 1 or 2; `None` without such a heading.
fn section<'a>(md: &'a str, heading: &str) -> Option<Vec<(usize, &'a str)>> {
    let mut lines = md.lines().enumerate().map(|(k, l)| (k + 1, l));
    lines.find(|(_, l)| l.trim_end() == heading)?;
    Some(lines.take_while(|(_, l)| !(l.starts_with("# ") || l.starts_with("## "))).collect())
}

/// Cells of a table row: split on `|` outside code spans and not escaped, outer pipes dropped.
fn cells(row: &str) -> Vec<String> {
    let row = row.trim();
    let row = row.strip_prefix('|').unwrap_or(row);
    let row = row.strip_suffix('|').filter(|r| !r.ends_with('\\')).unwrap_or(row);
    let mut out = vec![String::new()];
    let (mut code, mut escaped) = (false, false);
    for ch in row.chars() {
        if ch == '|' && !code && !escaped {
            out.push(String::new());
            continue;
        }
        if ch == '`' {
            code = !code;
        }
        escaped = ch == '\\' && !escaped;
        out.last_mut().expect("cell").push(ch);
    }
    out.iter().map(|c| c.trim().to_string()).collect()
}

/// The rows (line number, cells) of the table with header `header` in `lines`; `Err` when there is
/// no such header or no separator row after it.
fn table(lines: &[(usize, &str)], header: &[&str]) -> Result<Vec<(usize, Vec<String>)>, String> {
    let want = format!("| {} |", header.join(" | "));
    let at = lines
        .iter()
        .position(|(_, l)| l.trim().starts_with('|') && cells(l) == header)
        .ok_or_else(|| format!("no table with header `{want}`"))?;
    let sep = lines.get(at + 1).map(|(_, l)| cells(l));
    let is_sep = sep.as_ref().is_some_and(|s| {
        s.len() == header.len()
            && s.iter().all(|c| !c.is_empty() && c.chars().all(|ch| matches!(ch, '-' | ':')))
    });
    if !is_sep {
        return Err(format!("line {}: the header `{want}` is not followed by a separator row", lines[at].0));
    }
    Ok(lines[at + 2..]
        .iter()
        .take_while(|(_, l)| l.trim().starts_with('|'))
        .map(|(n, l)| (*n, cells(l)))
        .collect())
}

/// The content of a cell that is exactly one code span, `` `x` ``.
fn one_backticked(cell: &str) -> Option<&str> {
    let inner = cell.trim().strip_prefix('`')?.strip_suffix('`')?;
    (!inner.is_empty() && !inner.contains('`')).then_some(inner)
}

struct Layers {
    /// Layer names in order of first appearance.
    order: Vec<String>,
    /// (line, layer index, file) per row with a well-formed file cell.
    rows: Vec<(usize, usize, String)>,
    violations: Vec<String>,
}

impl Layers {
    /// File -> layer index of its first row.
    fn file_layers(&self) -> BTreeMap<&str, usize> {
        let mut out = BTreeMap::new();
        for (_, l, f) in &self.rows {
            out.entry(f.as_str()).or_insert(*l);
        }
        out
    }
}

fn parse_layers(arch: &str) -> Layers {
    let mut layers = Layers { order: Vec::new(), rows: Vec::new(), violations: Vec::new() };
    let Some(lines) = section(arch, "## Layers") else {
        layers.violations.push("ARCHITECTURE.md: no section `## Layers`".into());
        return layers;
    };
    let rows = match table(&lines, &["layer", "file", "what it holds"]) {
        Ok(rows) => rows,
        Err(e) => {
            layers.violations.push(format!("ARCHITECTURE.md `## Layers`: {e}"));
            return layers;
        }
    };
    let mut current = None;
    for (line, c) in rows {
        if c.len() < 3 || c[0].is_empty() {
            layers.violations.push(format!(
                "ARCHITECTURE.md:{line}: a Layers row needs a layer, a file and what it holds"
            ));
            continue;
        }
        let name = c[0].clone();
        let known = layers.order.iter().position(|l| l.eq_ignore_ascii_case(&name));
        let index = match known {
            Some(k) => {
                if let Some(cur) = current.filter(|&cur| cur != k) {
                    layers.violations.push(format!(
                        "ARCHITECTURE.md:{line}: layer `{name}` reappears after layer `{}` started",
                        layers.order[cur]
                    ));
                }
                k
            }
            None => {
                layers.order.push(name);
                layers.order.len() - 1
            }
        };
        current = Some(index);
        match one_backticked(&c[1]) {
            Some(file) => layers.rows.push((line, index, file.to_string())),
            None => layers.violations.push(format!(
                "ARCHITECTURE.md:{line}: the file column must hold exactly one backticked path, got `{}`",
                c[1]
            )),
        }
    }
    if layers.rows.is_empty() && layers.violations.is_empty() {
        layers.violations.push("ARCHITECTURE.md `## Layers`: the table has no rows".into());
    }
    layers
}

/// ARCHITECTURE.md's Layers table is well formed, in layer order, and lists every .rs file under
/// src/ exactly once and no file that does not exist.
fn check_layers_table(src: &Sources, arch: &str) -> Vec<String> {
    let layers = parse_layers(arch);
    let mut out = layers.violations.clone();
    let mut seen: BTreeMap<&str, usize> = BTreeMap::new();
    for (line, _, file) in &layers.rows {
        if let Some(first) = seen.get(file.as_str()) {
            out.push(format!("ARCHITECTURE.md:{line}: `{file}` listed again (first at line {first})"));
        } else {
            seen.insert(file, *line);
        }
        if !src.contains_key(file) {
            out.push(format!("ARCHITECTURE.md:{line}: `{file}` is not a file under src/"));
        }
    }
    for file in src.keys() {
        if !seen.contains_key(file.as_str()) {
            out.push(format!("src/{file} is not listed in ARCHITECTURE.md's Layers table"));
        }
    }
    out
}

/// No file under src/ is longer than `MAX_LINES` lines unless ARCHITECTURE.md's "Long files" table
/// lists it with a reason; a listed file must exist.
fn check_file_lengths(src: &Sources, arch: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut allowed = BTreeSet::new();
    if let Some(lines) = section(arch, "## Long files") {
        for (line, c) in table(&lines, &["file", "lines", "reason"]).unwrap_or_default() {
            match (one_backticked(&c[0]), c.get(2).filter(|r| !r.is_empty())) {
                (Some(file), Some(_)) => {
                    if !src.contains_key(file) {
                        out.push(format!(
                            "ARCHITECTURE.md:{line}: long file `{file}` is not a file under src/"
                        ));
                    }
                    allowed.insert(file.to_string());
                }
                (None, _) => out.push(format!(
                    "ARCHITECTURE.md:{line}: a Long files row needs one backticked path, got `{}`",
                    c[0]
                )),
                (Some(file), None) => {
                    out.push(format!("ARCHITECTURE.md:{line}: long file `{file}` has no reason"))
                }
            }
        }
    }
    for (file, text) in src {
        let n = text.lines().count();
        if n > MAX_LINES && !allowed.contains(file) {
            out.push(format!(
                "src/{file}: {n} lines (more than {MAX_LINES}) and not in ARCHITECTURE.md's Long files table"
            ));
        }
    }
    out
}

/// ARCHITECTURE.md's Concepts table: each concept once (case-insensitive), each type name at most
/// once in the table, each named type declared in one of the row's files, each file existing.
fn check_concepts(src: &Sources, arch: &str) -> Vec<String> {
    let Some(lines) = section(arch, "## Concepts") else {
        return vec!["ARCHITECTURE.md: no section `## Concepts`".into()];
    };
    let rows = match table(&lines, &["concept", "spec type", "model type", "file"]) {
        Ok(rows) => rows,
        Err(e) => return vec![format!("ARCHITECTURE.md `## Concepts`: {e}")],
    };
    let decls = file_declarations(src);
    let mut out = Vec::new();
    let mut concepts: BTreeMap<String, usize> = BTreeMap::new();
    let mut types: BTreeMap<String, usize> = BTreeMap::new();
    for (line, c) in rows {
        if c.len() != 4 || c[0].is_empty() {
            out.push(format!("ARCHITECTURE.md:{line}: a Concepts row needs 4 cells with a concept name"));
            continue;
        }
        let key = c[0].to_lowercase();
        if let Some(first) = concepts.get(&key) {
            out.push(format!(
                "ARCHITECTURE.md:{line}: concept `{}` listed again (first at line {first})",
                c[0]
            ));
        } else {
            concepts.insert(key, line);
        }
        let mut files = Vec::new();
        for part in c[3].split(',') {
            match one_backticked(part) {
                Some(f) => {
                    if !src.contains_key(f) {
                        out.push(format!("ARCHITECTURE.md:{line}: `{f}` is not a file under src/"));
                    }
                    files.push(f);
                }
                None => out.push(format!(
                    "ARCHITECTURE.md:{line}: the file column must be backticked paths separated by commas, \
                     got `{}`",
                    c[3]
                )),
            }
        }
        for cell in &c[1..3] {
            if cell == "-" {
                continue;
            }
            let Some(name) = one_backticked(cell).filter(|n| n.chars().all(is_ident_char)) else {
                out.push(format!(
                    "ARCHITECTURE.md:{line}: a type cell must be one backticked name or `-`, got `{cell}`"
                ));
                continue;
            };
            if let Some(first) = types.get(name) {
                out.push(format!(
                    "ARCHITECTURE.md:{line}: type `{name}` named again (first at line {first})"
                ));
            } else {
                types.insert(name.to_string(), line);
            }
            let declared =
                files.iter().any(|f| decls.get(f).is_some_and(|ds| ds.iter().any(|d| d.name == name)));
            if !declared {
                out.push(format!(
                    "ARCHITECTURE.md:{line}: type `{name}` of concept `{}` is not declared in {}",
                    c[0], c[3]
                ));
            }
        }
    }
    out
}

// ------------------------------------------------------------------------------------------------
// The tree's tests

#[test]
fn public_type_names_are_unique() {
    assert_none("unique type names", check_unique_type_names(&real_sources()));
}

/// The enum groups ARCHITECTURE.md lists under `### Enums still sharing a variant set` (one line
/// each, the group's enum names backticked), sorted within each group.
fn open_enum_groups(arch: &str) -> BTreeSet<Vec<String>> {
    let mut out = BTreeSet::new();
    let Some(at) = arch.find("### Enums still sharing a variant set") else { return out };
    for line in arch[at..].lines().skip(1).take_while(|l| !l.starts_with('#')) {
        if !line.trim_start().starts_with("- ") {
            continue;
        }
        let mut names: Vec<String> = line.split('`').skip(1).step_by(2).map(str::to_string).collect();
        names.sort();
        if !names.is_empty() {
            out.insert(names);
        }
    }
    out
}

/// The enum names of one violation of [`check_enum_variant_sets`], sorted.
fn enum_group(violation: &str) -> Vec<String> {
    let after = violation.split_once("}:").map_or("", |(_, r)| r);
    let mut names: Vec<String> = after.split('`').skip(1).step_by(2).map(str::to_string).collect();
    names.sort();
    names
}

/// No two enums share a variant set, except the groups ARCHITECTURE.md still lists as open (issue 19:
/// a spec enum and its model with their data, merged by the one compile). A new group fails, and so
/// does a listed group that no longer shares its set (take it off the list).
#[test]
fn enums_have_distinct_variant_sets() {
    let open = open_enum_groups(&real_architecture());
    let found = check_enum_variant_sets(&real_sources());
    let new: Vec<String> = found.iter().filter(|v| !open.contains(&enum_group(v))).cloned().collect();
    assert_none("enum variant sets (not listed as open in ARCHITECTURE.md)", new);
    let groups: BTreeSet<Vec<String>> = found.iter().map(|v| enum_group(v)).collect();
    let fixed: Vec<String> = open.difference(&groups).map(|g| g.join(", ")).collect();
    assert_none("ARCHITECTURE.md lists as open a group that no longer shares a variant set", fixed);
}

#[test]
fn open_enum_groups_are_read_and_matched() {
    let arch = "## Open\n\n### Enums still sharing a variant set\n\n- `PulseSpec`, `Pulse`\n- none here\n\n## Next\n- `X`, `Y`\n";
    let open = open_enum_groups(arch);
    assert_eq!(open.len(), 1);
    let v = "enums with the same variants {Parametric, Table}: `Pulse` (model/pulse.rs:10), `PulseSpec` (spec/pulse.rs:8)";
    assert!(open.contains(&enum_group(v)));
    let other = "enums with the same variants {A, B}: `Pulse` (a.rs:1), `Other` (b.rs:2)";
    assert!(!open.contains(&enum_group(other)));
}

#[test]
fn no_import_cycles() {
    assert_none("import cycles", check_import_cycles(&real_sources()));
}

#[test]
fn imports_follow_layers() {
    assert_none("layer order of imports", check_layer_imports(&real_sources(), &real_architecture()));
}

#[test]
fn files_are_short_or_explained() {
    assert_none("file length", check_file_lengths(&real_sources(), &real_architecture()));
}

#[test]
fn architecture_lists_every_file_once() {
    assert_none("ARCHITECTURE.md Layers table", check_layers_table(&real_sources(), &real_architecture()));
}

#[test]
fn architecture_concepts_name_declared_types() {
    assert_none("ARCHITECTURE.md Concepts table", check_concepts(&real_sources(), &real_architecture()));
}

/// Prints each file's layer and imports (with the imported file's layer); see them with
/// `cargo test --test architecture show_import_graph -- --nocapture`.
#[test]
fn show_import_graph() {
    let src = real_sources();
    let layers = parse_layers(&real_architecture());
    let layer_of = layers.file_layers();
    let name = |f: &str| layer_of.get(f).map_or("?", |&l| layers.order[l].as_str()).to_string();
    let graph = import_graph(&src);
    let mut files: Vec<&String> = graph.keys().collect();
    files.sort_by_key(|&f| (layer_of.get(f.as_str()).copied().unwrap_or(usize::MAX), f.as_str()));
    for f in files {
        let imports: Vec<String> = graph[f].keys().map(|b| format!("{b} ({})", name(b))).collect();
        println!("[{}] {f} -> {}", name(f), imports.join(", "));
    }
}

// ------------------------------------------------------------------------------------------------
// The checks on fixtures that break each rule

#[cfg(test)]
mod fixtures {
    use super::*;

    fn tree(files: &[(&str, &str)]) -> Sources {
        files.iter().map(|(f, t)| (f.to_string(), t.to_string())).collect()
    }

    /// A well-formed ARCHITECTURE.md for the tree `clean()`.
    const ARCH: &str = "\
# Architecture

Prose before the tables.

## Layers

| layer | file | what it holds |
|---|---|---|
| base | `lib.rs` | the crate root |
| base | `error.rs` | the error type |
| base | `main.rs` | the binary |
| spec | `spec/mod.rs` | the input specs |
| spec | `spec/body.rs` | the body spec: `a | b` in code stays one cell |
| model | `model/mod.rs` | validated models |
| model | `model/body.rs` | the body model |

## Long files

| file | lines | reason |
|---|---|---|

## Concepts

| concept | spec type | model type | file |
|---|---|---|---|
| body | `BodySpec` | `Body` | `spec/body.rs`, `model/body.rs` |
| error | - | `Error` | `error.rs` |
";

    fn clean() -> Sources {
        tree(&[
            ("lib.rs", "pub mod error;\npub mod model;\npub mod spec;\npub use error::{Error, Result};\n"),
            ("main.rs", "use egress::model::Body;\nfn main() {}\n"),
            (
                "error.rs",
                "pub enum Error { Input(String), Io { path: String } }\n\
                 pub type Result<T> = std::result::Result<T, Error>;\n",
            ),
            ("spec/mod.rs", "pub mod body;\npub use body::BodySpec;\n"),
            ("spec/body.rs", "use crate::Result;\n/// A body.\npub struct BodySpec { pub mass: f64 }\n"),
            ("model/mod.rs", "pub mod body;\npub use body::Body;\n"),
            (
                "model/body.rs",
                "use crate::spec::BodySpec;\npub struct Body;\n\
                 pub fn build(s: &BodySpec) -> crate::Result<Body> { Ok(Body) }\n",
            ),
        ])
    }

    #[test]
    fn the_clean_fixture_passes_every_check() {
        let src = clean();
        assert_eq!(check_unique_type_names(&src), Vec::<String>::new());
        assert_eq!(check_enum_variant_sets(&src), Vec::<String>::new());
        assert_eq!(check_import_cycles(&src), Vec::<String>::new());
        assert_eq!(check_layer_imports(&src, ARCH), Vec::<String>::new());
        assert_eq!(check_file_lengths(&src, ARCH), Vec::<String>::new());
        assert_eq!(check_layers_table(&src, ARCH), Vec::<String>::new());
        assert_eq!(check_concepts(&src, ARCH), Vec::<String>::new());
    }

    // -- lexing and parsing

    #[test]
    fn lexer_drops_comments_and_literals() {
        let toks = lex("// crate::a\n//! crate::b\n/// crate::c\n/* crate::d /* nested */ crate::e */\n\
             let s = \"crate::f\"; let r = r#\"crate::g\"#; let c = '\"'; let l: &'a str = x; crate::h");
        let text: Vec<&str> = toks.iter().map(|t| t.text.as_str()).collect();
        let crates = text.iter().filter(|t| **t == "crate").count();
        assert_eq!(crates, 1, "{text:?}");
        assert!(text.contains(&"'a"));
        assert_eq!(toks.last().map(|t| t.line), Some(5));
    }

    #[test]
    fn test_sections_are_cut() {
        let src =
            "pub struct A;\n#[cfg(test)]\nfn helper() {}\n#[cfg(test)]\nmod tests {\n    pub struct B;\n}\n";
        let names: Vec<String> = declarations(&lex(code_part(src))).into_iter().map(|d| d.name).collect();
        assert_eq!(names, ["A"]);
    }

    #[test]
    fn use_trees_expand() {
        let toks = lex("pub(crate) use crate::a::{self as x, b::{C, D as E}, f::*};\nuse ::std::fmt;");
        let uses = use_decls(&toks);
        assert_eq!(uses.len(), 2);
        assert!(uses[0].public && !uses[1].public);
        let got: Vec<(String, Option<String>, bool)> =
            uses[0].items.iter().map(|u| (u.path.join("::"), u.name.clone(), u.glob)).collect();
        let want = [
            ("crate::a", Some("x"), false),
            ("crate::a::b::C", Some("C"), false),
            ("crate::a::b::D", Some("E"), false),
            ("crate::a::f", None, true),
        ];
        let want: Vec<(String, Option<String>, bool)> =
            want.iter().map(|(p, n, g)| (p.to_string(), n.map(String::from), *g)).collect();
        assert_eq!(got, want);
        assert_eq!(uses[1].items[0].path, ["::", "std", "fmt"]);
    }

    #[test]
    fn enum_variants_are_parsed() {
        let src = "pub enum E<T: Into<f64>> {\n    /// doc, with a comma\n    \
                   #[serde(rename = \"x,y\")]\n    A,\n    B(Vec<(T, u8)>),\n    \
                   C { x: [f64; 3], y: T },\n    // D, a comment\n    D = 4,\n}\nstruct After;";
        let decls = declarations(&lex(src));
        assert_eq!(decls[0].variants, ["A", "B", "C", "D"]);
        assert_eq!(decls[1].name, "After");
    }

    #[test]
    fn associated_types_are_not_declarations() {
        let src = "impl std::ops::Index<usize> for V { type Output = f64; }\n\
                   pub trait T { type Item; }\n\
                   fn f() -> impl Iterator<Item = u8> { type Local = u8; todo!() }\n";
        let names: Vec<String> = declarations(&lex(src)).into_iter().map(|d| d.name).collect();
        assert_eq!(names, ["T", "Local"]);
    }

    // -- rule 1

    #[test]
    fn duplicate_public_type_names_are_found() {
        let mut src = clean();
        src.insert("model/other.rs".into(), "pub(super) enum Body { X }\nstruct Private;\n".into());
        src.insert("spec/other.rs".into(), "pub(in crate::spec) trait BodySpec {}\nstruct Private;\n".into());
        let v = check_unique_type_names(&src);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(
            v[0].contains("`Body` declared 2 times") && v[0].contains("model/other.rs:1 (pub(super) enum)")
        );
        assert!(v[1].contains("`BodySpec`") && v[1].contains("pub(in crate::spec) trait"), "{v:?}");
        // a name declared twice only privately is not a public type name
        assert!(!v.iter().any(|s| s.contains("Private")));
    }

    #[test]
    fn a_duplicate_in_a_test_section_is_ignored() {
        let mut src = clean();
        src.insert(
            "model/other.rs".into(),
            "fn f() {}\n#[cfg(test)]\nmod tests {\n    struct Body;\n}\n".into(),
        );
        assert_eq!(check_unique_type_names(&src), Vec::<String>::new());
    }

    #[test]
    fn enums_with_the_same_variants_are_found() {
        let mut src = clean();
        src.insert(
            "model/other.rs".into(),
            "enum Fault {\n    /// I/O\n    Io { path: String },\n    \
             #[allow(dead_code)]\n    Input(String),\n}\n"
                .into(),
        );
        let v = check_enum_variant_sets(&src);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(
            v[0].contains("{Input, Io}") && v[0].contains("`Error` (error.rs:1)") && v[0].contains("`Fault`")
        );
    }

    // -- rule 2

    fn edges(src: &Sources, file: &str) -> Vec<String> {
        import_graph(src).get(file).map(|e| e.keys().cloned().collect()).unwrap_or_default()
    }

    #[test]
    fn reexports_are_followed_to_the_defining_file() {
        let src = clean();
        // crate::spec::BodySpec (re-exported by spec/mod.rs) and crate::Result (by lib.rs)
        assert_eq!(edges(&src, "model/body.rs"), ["error.rs", "spec/body.rs"]);
        // a facade's `pub use` is not an edge; main.rs is not in the graph
        assert_eq!(edges(&src, "spec/mod.rs"), Vec::<String>::new());
        assert_eq!(edges(&src, "lib.rs"), Vec::<String>::new());
        assert!(!import_graph(&src).contains_key("main.rs"));
    }

    #[test]
    fn relative_paths_resolve_from_the_files_module() {
        let src = tree(&[
            ("lib.rs", "pub mod a;\npub mod c;\npub mod top;\n"),
            ("top.rs", "pub struct T;\n"),
            ("c.rs", "pub struct C;\n"),
            // in a/mod.rs: `self` is a, `super` the crate root; a bare child path (`c::C`) is no edge
            (
                "a/mod.rs",
                "pub mod b;\npub mod d;\nuse self::b::B;\nfn f() { super::top::T; self::d::D; c::C; }\n",
            ),
            ("a/b.rs", "pub struct B;\n"),
            // in a/d.rs: `super` is a; chains of re-exports are followed; `use x::{self}` binds a module
            (
                "a/d.rs",
                "pub struct D;\nuse super::super::c::{self as cc};\nfn g() { let _ = super::b::B; cc::C; }\n",
            ),
            // comments, strings and the test section name nothing
            (
                "a/e.rs",
                "// crate::top\nconst S: &str = \"crate::c::C\";\n\
                 #[cfg(test)]\nmod tests { use crate::c; }\n",
            ),
        ]);
        assert_eq!(edges(&src, "a/mod.rs"), ["a/b.rs", "a/d.rs", "top.rs"]);
        assert_eq!(edges(&src, "a/d.rs"), ["a/b.rs", "c.rs"]);
        assert_eq!(edges(&src, "a/e.rs"), Vec::<String>::new());
    }

    #[test]
    fn reexport_chains_and_globs_are_followed() {
        let src = tree(&[
            ("lib.rs", "pub mod x;\npub mod user;\npub use x::Thing;\n"),
            ("x/mod.rs", "pub mod y;\npub mod z;\npub use y::Thing;\npub use z::*;\n"),
            ("x/y/mod.rs", "pub mod deep;\npub use deep::Thing;\n"),
            ("x/y/deep.rs", "pub struct Thing;\n"),
            ("x/z.rs", "pub fn helper() {}\n"),
            ("user.rs", "use crate::Thing;\nfn f() { crate::x::helper(); }\n"),
        ]);
        assert_eq!(edges(&src, "user.rs"), ["x/y/deep.rs", "x/z.rs"]);
    }

    #[test]
    fn cycles_are_found() {
        let mut src = clean();
        // spec/body.rs -> model/body.rs -> spec/body.rs, and error.rs <-> spec/mod.rs (a private `use`
        // of a facade is an edge)
        src.insert("spec/body.rs".into(), "use crate::model::Body;\npub struct BodySpec;\n".into());
        src.insert(
            "error.rs".into(),
            "pub enum Error { A }\npub type Result<T> = Option<T>;\nfn f() { crate::spec::g(); }\n".into(),
        );
        src.insert(
            "spec/mod.rs".into(),
            "pub mod body;\npub use body::BodySpec;\nuse crate::Error;\npub fn g() {}\n".into(),
        );
        let v = check_import_cycles(&src);
        assert_eq!(v.len(), 2, "{v:?}");
        assert!(v[0].starts_with("import cycle between error.rs, spec/mod.rs:"), "{v:?}");
        assert!(v[1].starts_with("import cycle between model/body.rs, spec/body.rs:"), "{v:?}");
        assert!(v[1].contains("spec/body.rs:1 -> model/body.rs (`crate::model::Body`)"), "{v:?}");
    }

    #[test]
    fn a_bare_child_module_path_is_an_edge() {
        // population/mod.rs names its child `ansur` bare in code; ansur.rs imports the mod.rs's type
        let src = tree(&[
            ("lib.rs", "pub mod population;\n"),
            ("population/mod.rs", "pub mod ansur;\npub enum Sex { F, M }\nfn f() { ansur::percentile(); }\n"),
            ("population/ansur.rs", "use crate::population::Sex;\npub fn percentile() {}\n"),
        ]);
        assert_eq!(edges(&src, "population/mod.rs"), ["population/ansur.rs"]);
        let v = check_import_cycles(&src);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].starts_with("import cycle between population/ansur.rs, population/mod.rs:"), "{v:?}");
    }

    #[test]
    fn tarjan_reports_each_component_once() {
        let mut g = Graph::new();
        let e = || Edge { line: 1, path: String::new() };
        for (a, b) in [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"), ("d", "e"), ("e", "d"), ("f", "f")] {
            g.entry(a.into()).or_default().insert(b.into(), e());
            g.entry(b.into()).or_default();
        }
        assert_eq!(cycles(&g), [vec!["a", "b", "c"], vec!["d", "e"]]);
    }

    #[test]
    fn imports_of_a_later_layer_are_found() {
        let mut src = clean();
        src.insert(
            "spec/body.rs".into(),
            "pub struct BodySpec;\nfn f() { let _ = crate::model::Body; }\n".into(),
        );
        let v = check_layer_imports(&src, ARCH);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(
            v[0].starts_with("spec/body.rs:2 (layer spec) imports model/body.rs (later layer model)"),
            "{v:?}"
        );
        assert_eq!(check_layer_imports(&src, "# no layers\n").len(), 1);
    }

    // -- rule 3

    #[test]
    fn long_files_need_an_entry_with_a_reason() {
        let mut src = clean();
        src.insert("model/big.rs".into(), "fn f() {}\n".repeat(MAX_LINES + 1));
        let v = check_file_lengths(&src, ARCH);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].starts_with("src/model/big.rs: 601 lines"));
        let listed =
            ARCH.replace("|---|---|---|\n\n", "|---|---|---|\n| `model/big.rs` | 601 | one table |\n\n");
        assert_eq!(check_file_lengths(&src, &listed), Vec::<String>::new());
        let no_reason = ARCH.replace(
            "|---|---|---|\n\n",
            "|---|---|---|\n| `model/big.rs` | 601 |  |\n| `gone.rs` | 700 | x |\n\n",
        );
        let v = check_file_lengths(&src, &no_reason);
        assert_eq!(v.len(), 3, "{v:?}");
        assert!(v[0].contains("`model/big.rs` has no reason") && v[1].contains("`gone.rs` is not a file"));
        src.insert("model/exact.rs".into(), "\n".repeat(MAX_LINES));
        assert_eq!(check_file_lengths(&src, &listed), Vec::<String>::new());
    }

    // -- rule 4

    #[test]
    fn every_file_must_be_listed_once() {
        let mut src = clean();
        src.insert("model/new.rs".into(), String::new());
        let row = "| model | `model/body.rs` | the body model |";
        let arch = ARCH.replace(
            row,
            &format!("{row}\n| model | `model/body.rs` | again |\n| model | `model/gone.rs` | gone |"),
        );
        let v = check_layers_table(&src, &arch);
        assert_eq!(v.len(), 3, "{v:?}");
        assert!(v[0].contains("`model/body.rs` listed again"), "{v:?}");
        assert!(v[1].contains("`model/gone.rs` is not a file under src/"), "{v:?}");
        assert!(v[2].contains("src/model/new.rs is not listed"), "{v:?}");
    }

    #[test]
    fn layers_must_be_contiguous_and_rows_well_formed() {
        let arch = ARCH.replace("| model | `model/body.rs` |", "| base | `model/body.rs` |");
        let v = check_layers_table(&clean(), &arch);
        assert_eq!(v.len(), 1, "{v:?}");
        assert!(v[0].contains("layer `base` reappears after layer `model` started"), "{v:?}");
        let arch = ARCH.replace("| base | `error.rs` |", "| base | `error.rs`, `lib.rs` |");
        let v = check_layers_table(&clean(), &arch);
        assert!(
            v[0].contains("exactly one backticked path") && v[1].contains("src/error.rs is not listed"),
            "{v:?}"
        );
        let arch = ARCH.replace("| layer | file | what it holds |", "| layer | file |");
        assert!(check_layers_table(&clean(), &arch)[0].contains("no table with header"));
        assert!(check_layers_table(&clean(), "# A\n")[0].contains("no section `## Layers`"));
    }

    #[test]
    fn concepts_must_be_unique_and_declared() {
        let src = clean();
        let arch = ARCH.replace(
            "| error | - | `Error` | `error.rs` |",
            "| error | - | `Error` | `error.rs` |\n| Body | - | `Body` | `model/body.rs` |\n\
             | pulse | `Pulse` | - | `spec/body.rs`, `model/gone.rs` |\n| seat | Seat | - | model/body.rs |",
        );
        let v = check_concepts(&src, &arch);
        assert_eq!(v.len(), 6, "{v:?}");
        assert!(v[0].contains("concept `Body` listed again"), "{v:?}");
        assert!(v[1].contains("type `Body` named again"), "{v:?}");
        assert!(v[2].contains("`model/gone.rs` is not a file"), "{v:?}");
        assert!(v[3].contains("type `Pulse` of concept `pulse` is not declared"), "{v:?}");
        assert!(v[4].contains("backticked paths") && v[5].contains("one backticked name or `-`"), "{v:?}");
        // a type declared in a file other than the row's
        let arch = ARCH.replace("| `Error` | `error.rs` |", "| `Error` | `model/body.rs` |");
        let v = check_concepts(&src, &arch);
        assert!(v.len() == 1 && v[0].contains("type `Error` of concept `error` is not declared"), "{v:?}");
        assert!(check_concepts(&src, "## Layers\n")[0].contains("no section `## Concepts`"));
    }
}
