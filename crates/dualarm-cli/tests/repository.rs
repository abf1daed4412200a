//! The repository stands on its own: no tracked file names a path outside
//! it, and every relative link in its Markdown files (and every citation
//! of a page under docs, in any file) resolves to a tracked file and, where
//! an anchor (`#the-grasp-maps`) or a section title (`, *The grasp maps*`)
//! is given, to a heading of that file. And no module of a crate imports a
//! module that imports it back (the crates are layered, so are their modules).
//!
//! The patterns are assembled at run time, so this file is scanned like any
//! other without matching itself. Each check first proves on planted text
//! that it can fail.

use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository's root: two levels above this crate's manifest.
fn repo_root() -> PathBuf {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    manifest.parent().and_then(Path::parent).expect("the crate lives in crates/NAME").to_path_buf()
}

/// Every tracked path, relative to the root (`git ls-files`).
fn tracked_files(root: &Path) -> Vec<String> {
    let out = Command::new("git")
        .arg("-C")
        .arg(root)
        .args(["ls-files", "-z"])
        .output()
        .expect("these tests need `git` on PATH and a git checkout (they read `git ls-files`)");
    assert!(out.status.success(), "git ls-files failed: {}", String::from_utf8_lossy(&out.stderr));
    let files: Vec<String> = out.stdout.split(|b| *b == 0).filter(|s| !s.is_empty()).map(|s| String::from_utf8_lossy(s).into_owned()).collect();
    assert!(files.len() >= 50, "git ls-files listed only {} files: not the project's checkout?", files.len());
    files
}

/// The file's text, or None for a binary file (a NUL byte, or not UTF-8).
fn text_of(root: &Path, rel: &str) -> Option<String> {
    let bytes = std::fs::read(root.join(rel)).ok()?;
    if bytes.contains(&0) {
        return None;
    }
    String::from_utf8(bytes).ok()
}

/// `rel`'s directory (relative to the root), "" at the top.
fn parent_dir(rel: &str) -> &str {
    rel.rfind('/').map_or("", |i| &rel[..i])
}

/// Resolves `path` (relative, `/`-separated) against the root-relative
/// directory `dir`; None when it climbs above the root.
fn resolve(dir: &str, path: &str) -> Option<String> {
    let mut parts: Vec<&str> = dir.split('/').filter(|p| !p.is_empty()).collect();
    for part in path.split('/') {
        match part {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            name => parts.push(name),
        }
    }
    Some(parts.join("/"))
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '-' | '/')
}

/// What in `text` (the file `rel`) names a place outside the repository:
/// the developers' notes directory and its files, the machine's work tree,
/// and any `../` path that, taken from the file's own directory, climbs above
/// the root. One line per offence, `rel:line: why`.
fn outside_paths(rel: &str, text: &str) -> Vec<String> {
    let up = ["..", "/"].concat();
    let fixed = [
        (["sha", "red/"].concat(), "the developers' notes directory"),
        (["MOD", "EL.md"].concat(), "the developers' design notes"),
        (["paper/paper", ".md"].concat(), "the developers' copy of the paper"),
        (["/wo", "rk/"].concat(), "an absolute path on the development machine"),
    ];
    let mut found = Vec::new();
    for (n, line) in text.lines().enumerate() {
        for (pattern, why) in &fixed {
            if line.contains(pattern.as_str()) {
                found.push(format!("{rel}:{}: `{pattern}` ({why}): {}", n + 1, line.trim()));
            }
        }
        let mut from = 0;
        while let Some(i) = line[from..].find(&up).map(|i| i + from) {
            // the whole path-like token around this `../`
            let start = line[..i].rfind(|c: char| !is_path_char(c)).map_or(0, |j| j + line[j..].chars().next().map_or(1, char::len_utf8));
            let end = line[i..].find(|c: char| !is_path_char(c)).map_or(line.len(), |j| i + j);
            let token = &line[start..end];
            if resolve(parent_dir(rel), token.trim_start_matches('/')).is_none() {
                found.push(format!("{rel}:{}: `{token}` climbs above the repository root from {}/", n + 1, parent_dir(rel)));
            }
            from = end.max(i + up.len());
        }
    }
    found
}

#[test]
fn no_tracked_file_names_a_path_outside_the_repository() {
    // the detector, on planted text: each pattern is caught, paths inside the tree are not
    let planted = [
        ["see ", "sha", "red/", "STYLE.md"].concat(),
        ["per ", "MOD", "EL.md section 3"].concat(),
        ["the ", "paper/paper", ".md"].concat(),
        ["cd ", "/wo", "rk/main"].concat(),
        ["include_str!(\"", &"../".repeat(4), "x.toml\")"].concat(),
    ];
    for p in &planted {
        assert_eq!(outside_paths("crates/a/src/lib.rs", p).len(), 1, "not caught: {p}");
    }
    for fine in [["include_str!(\"", &"../".repeat(3), "x.toml\")"].concat(), ["$(dirname \"$0\")/", "..", "/lib.sh"].concat()] {
        assert!(outside_paths("crates/a/src/lib.rs", &fine).is_empty(), "inside the tree, yet flagged: {fine}");
    }

    let root = repo_root();
    let mut scanned = BTreeSet::new();
    let mut offences = Vec::new();
    for rel in tracked_files(&root) {
        let path = root.join(&rel);
        if let Ok(target) = std::fs::read_link(&path) {
            let target = target.to_string_lossy().into_owned();
            if target.starts_with('/') || resolve(parent_dir(&rel), &target).is_none() {
                offences.push(format!("{rel}: a symbolic link to {target}, outside the repository"));
            }
            continue;
        }
        if rel == "Cargo.lock" || rel.ends_with("/Cargo.lock") {
            continue; // generated; names only crates
        }
        let Some(text) = text_of(&root, &rel) else { continue }; // binary assets (fonts)
        offences.extend(outside_paths(&rel, &text));
        scanned.insert(rel);
    }
    for must in ["README.md", "docs/model.md", "crates/dualarm/src/lib.rs", "scenarios/paper.toml", "crates/dualarm-cli/tests/repository.rs"] {
        assert!(scanned.contains(must), "{must} was not scanned");
    }
    assert!(offences.is_empty(), "{} place(s) name a path outside the repository:\n{}", offences.len(), offences.join("\n"));
}

/// GitHub's anchor of a heading: its text as rendered, lower-cased, every
/// character but letters, digits, `-`, `_` and spaces removed, and each space
/// turned into `-`.
fn slug(heading: &str) -> String {
    let mut text = String::new();
    // render `[text](url)` as its text
    let mut rest = heading;
    while let Some(i) = rest.find('[') {
        text.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        match (after.find("]("), after.find(')')) {
            (Some(close), Some(paren)) if close < paren => {
                text.push_str(&after[..close]);
                rest = &after[paren + 1..];
            }
            _ => {
                text.push('[');
                rest = after;
            }
        }
    }
    text.push_str(rest);
    text.trim()
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The docs directory, as cited from the root (assembled, so that this file
/// does not cite it).
static DOCS: std::sync::LazyLock<String> = std::sync::LazyLock::new(|| ["do", "cs/"].concat());

/// Whether `line` opens or closes a fenced code block.
fn is_fence(line: &str) -> bool {
    let t = line.trim_start();
    line.len() - t.len() <= 3 && (t.starts_with("```") || t.starts_with("~~~"))
}

/// The anchors of a Markdown text: its headings' slugs (a repeated one gets
/// `-1`, `-2`, …) and explicit `id="…"` / `name="…"` attributes.
fn anchors(text: &str) -> BTreeSet<String> {
    let mut seen: HashMap<String, usize> = HashMap::new();
    let mut out = BTreeSet::new();
    let mut add = |s: String, out: &mut BTreeSet<String>| {
        let n = seen.entry(s.clone()).or_insert(0);
        out.insert(if *n == 0 { s } else { format!("{s}-{n}") });
        *n += 1;
    };
    let mut in_code = false;
    let mut previous = "";
    for line in text.lines() {
        if is_fence(line) {
            in_code = !in_code;
            previous = "";
            continue;
        }
        if in_code {
            continue;
        }
        let t = line.trim();
        let hashes = t.chars().take_while(|c| *c == '#').count();
        if (1..=6).contains(&hashes) && (t.len() == hashes || t[hashes..].starts_with(' ')) {
            add(slug(t[hashes..].trim().trim_end_matches('#')), &mut out);
        } else if !t.is_empty() && (t.chars().all(|c| c == '=') || (t.len() >= 2 && t.chars().all(|c| c == '-'))) {
            // a setext heading underlines a paragraph line
            let p = previous.trim();
            let paragraph = !p.is_empty() && !p.starts_with(['#', '|', '-', '*', '+', '>']) && !p.starts_with(|c: char| c.is_ascii_digit());
            if paragraph {
                add(slug(p), &mut out);
            }
        }
        for attr in ["id=\"", "name=\""] {
            let mut rest = line;
            while let Some(i) = rest.find(attr) {
                let after = &rest[i + attr.len()..];
                if let Some(end) = after.find('"') {
                    out.insert(after[..end].to_string());
                }
                rest = after;
            }
        }
        previous = line;
    }
    out
}

/// `line` without its inline code spans.
fn without_code_spans(line: &str) -> String {
    let mut out = String::new();
    let mut rest = line;
    while let Some(i) = rest.find('`') {
        out.push_str(&rest[..i]);
        let ticks = rest[i..].chars().take_while(|c| *c == '`').count();
        let fence = &rest[i..i + ticks];
        match rest[i + ticks..].find(fence) {
            Some(j) => rest = &rest[i + ticks + j + ticks..],
            None => {
                out.push_str(&rest[i..]);
                return out;
            }
        }
    }
    out.push_str(rest);
    out
}

/// The link targets of a Markdown text, with their line numbers: inline links
/// and images `[text](target "title")` and reference definitions `[id]: target`,
/// outside code.
fn link_targets(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    let mut in_code = false;
    for (n, raw) in text.lines().enumerate() {
        if is_fence(raw) {
            in_code = !in_code;
            continue;
        }
        if in_code {
            continue;
        }
        let line = without_code_spans(raw);
        let t = line.trim_start();
        if t.starts_with('[') {
            if let Some(i) = t.find("]:") {
                if let Some(target) = t[i + 2..].split_whitespace().next() {
                    out.push((n + 1, target.trim_matches(['<', '>']).to_string()));
                }
                continue;
            }
        }
        let mut rest = line.as_str();
        while let Some(i) = rest.find("](") {
            let after = &rest[i + 2..];
            // up to the matching parenthesis
            let mut depth = 0usize;
            let mut end = after.len();
            for (j, c) in after.char_indices() {
                match c {
                    '(' => depth += 1,
                    ')' if depth == 0 => {
                        end = j;
                        break;
                    }
                    ')' => depth -= 1,
                    _ => {}
                }
            }
            let inner = after[..end].trim();
            let target = if let Some(stripped) = inner.strip_prefix('<') {
                stripped.split('>').next().unwrap_or("")
            } else {
                inner.split_whitespace().next().unwrap_or("")
            };
            out.push((n + 1, target.to_string()));
            rest = &after[end.min(after.len())..];
        }
    }
    out
}

/// Whether a link target is external (has a URL scheme such as `https:`).
fn is_external(target: &str) -> bool {
    match target.find(':') {
        Some(i) => {
            let scheme = &target[..i];
            !scheme.is_empty() && scheme.chars().all(|c| c.is_ascii_alphanumeric() || matches!(c, '+' | '-' | '.')) && !scheme.contains('/')
        }
        None => false,
    }
}

/// The repository as the link checker sees it: tracked files, directories
/// holding them, and the anchors of every tracked Markdown file.
struct Tree {
    files: BTreeSet<String>,
    dirs: BTreeSet<String>,
    anchors: HashMap<String, BTreeSet<String>>,
}

impl Tree {
    fn new(files: impl IntoIterator<Item = (String, Option<String>)>) -> Self {
        let mut tree = Tree { files: BTreeSet::new(), dirs: BTreeSet::new(), anchors: HashMap::new() };
        tree.dirs.insert(String::new());
        for (rel, text) in files {
            let mut d = parent_dir(&rel);
            while !d.is_empty() {
                tree.dirs.insert(d.to_string());
                d = parent_dir(d);
            }
            if rel.ends_with(".md") {
                if let Some(text) = &text {
                    tree.anchors.insert(rel.clone(), anchors(text));
                }
            }
            tree.files.insert(rel);
        }
        tree
    }

    /// Why the link `target`, written in the file `from` and taken from the
    /// root-relative directory `dir`, does not resolve (None when it does).
    fn broken(&self, from: &str, dir: &str, target: &str) -> Option<String> {
        let (path, anchor) = match target.split_once('#') {
            Some((p, a)) => (p, Some(a)),
            None => (target, None),
        };
        let path = path.replace("%20", " ");
        let file = if path.is_empty() {
            Some(from.to_string())
        } else if let Some(abs) = path.strip_prefix('/') {
            resolve("", abs)
        } else {
            resolve(dir, &path)
        };
        let Some(file) = file else { return Some(format!("`{target}` climbs above the repository root")) };
        let file = file.trim_end_matches('/').to_string();
        if !self.files.contains(&file) {
            if self.dirs.contains(&file) && anchor.is_none() {
                return None; // a directory holding tracked files
            }
            return Some(format!("`{target}`: no tracked file {file}"));
        }
        let anchor = anchor?;
        match self.anchors.get(&file) {
            Some(set) if set.contains(anchor) => None,
            Some(set) => {
                Some(format!("`{target}`: {file} has no heading with anchor #{anchor} (it has: {})", set.iter().cloned().collect::<Vec<_>>().join(", ")))
            }
            // a line anchor into a source file
            None if anchor.strip_prefix('L').is_some_and(|l| l.split("-L").all(|n| !n.is_empty() && n.chars().all(|c| c.is_ascii_digit()))) => None,
            None => Some(format!("`{target}`: {file} is not Markdown; only #L<line> anchors resolve there")),
        }
    }

    /// Every broken relative link of the Markdown file `rel`.
    fn broken_links(&self, rel: &str, text: &str) -> Vec<String> {
        link_targets(text)
            .into_iter()
            .filter(|(_, t)| !t.is_empty() && !is_external(t))
            .filter_map(|(n, t)| self.broken(rel, parent_dir(rel), &t).map(|why| format!("{rel}:{n}: {why}")))
            .collect()
    }

    /// Every citation of a Markdown page under the root's docs directory, with
    /// or without an anchor, in `text` (any file, taken from the root) that does
    /// not resolve.
    fn broken_citations(&self, rel: &str, text: &str) -> Vec<String> {
        let mut out = Vec::new();
        let lines: Vec<&str> = text.lines().collect();
        for (n, line) in lines.iter().enumerate() {
            let mut rest = *line;
            while let Some(i) = rest.find(DOCS.as_str()) {
                // a root-relative citation, not the tail of a longer path
                let boundary = !matches!(rest[..i].chars().next_back(), Some(c) if is_path_char(c));
                let after = &rest[i..];
                let end = after.find(|c: char| !(is_path_char(c) || c == '#')).unwrap_or(after.len());
                let token = after[..end].trim_end_matches(['.', ',']);
                rest = &after[end.max(1)..];
                let md = token.split('#').next().unwrap_or("");
                if !boundary || !md.ends_with(".md") {
                    continue;
                }
                if let Some(why) = self.broken(rel, "", token) {
                    out.push(format!("{rel}:{}: {why}", n + 1));
                } else if let Some(title) = cited_title(&after[end..], lines.get(n + 1).copied()) {
                    // a citation by section title: the title must begin a heading of the file
                    let want = slug(&title);
                    let found = self.anchors.get(md).is_some_and(|set| set.iter().any(|a| *a == want || a.starts_with(&format!("{want}-"))));
                    if !found {
                        out.push(format!("{rel}:{}: `{md}, *{title}*`: {md} has no heading that begins with that title", n + 1));
                    }
                }
            }
        }
        out
    }
}

/// The italic section title that follows a citation, `, *Title*`, read on
/// into the next line (without its comment markers) when it wraps there.
fn cited_title(after: &str, next: Option<&str>) -> Option<String> {
    let rest = after.strip_prefix(',')?.trim_start().strip_prefix('*')?;
    if let Some(end) = rest.find('*') {
        return Some(rest[..end].trim().to_string());
    }
    let next = next?.trim_start().trim_start_matches(['/', '!', '#', '-', ' ']);
    let end = next.find('*')?;
    Some(format!("{} {}", rest.trim(), next[..end].trim()))
}

#[test]
fn every_relative_markdown_link_and_cited_anchor_resolves() {
    // the checker, on a planted tree: good links pass, each kind of break is caught
    let docs = DOCS.as_str();
    let planted = Tree::new([
        ("README.md".to_string(), Some("# Top\n## The controller (eq. 19)\n## Repeated\n## Repeated\n".to_string())),
        (format!("{docs}a.md"), Some("# A: `code` and [link](x)\n```\n# not a heading\n```\n".to_string())),
        ("src/lib.rs".to_string(), None),
    ]);
    let good = "[r](../README.md#the-controller-eq-19) [s](#a-code-and-link) [t](../README.md#repeated-1) [u](../src/lib.rs#L3) [w](https://example.org/x#y) `[v](nowhere.md)`";
    assert_eq!(planted.broken_links(&format!("{docs}a.md"), good), Vec::<String>::new());
    for bad in ["[x](missing.md)", "[x](../README.md#the-controller)", "[x](#not-a-heading)", "[x](../../outside.md)", "[x]: ../README.md#nope"] {
        assert_eq!(planted.broken_links(&format!("{docs}a.md"), bad).len(), 1, "not caught: {bad}");
    }
    assert_eq!(planted.broken_citations("src/lib.rs", &format!("//! see {docs}a.md#a-code-and-link and ({docs}a.md).")), Vec::<String>::new());
    assert_eq!(planted.broken_citations("src/lib.rs", &format!("//! see {docs}a.md#the-controller")).len(), 1);
    assert_eq!(planted.broken_citations("src/lib.rs", &format!("//! see {docs}b.md")).len(), 1);
    assert_eq!(planted.broken_citations("src/lib.rs", &format!("//! see x/{docs}b.md")).len(), 0, "the tail of a longer path is not a citation");
    let titled = format!("//! see {docs}a.md, *A: code and link*; README.md, *x*; ({docs}a.md, *A:\n//! code*)");
    assert_eq!(planted.broken_citations("src/lib.rs", &titled), Vec::<String>::new());
    assert_eq!(planted.broken_citations("src/lib.rs", &format!("//! see {docs}a.md, *The controller*")).len(), 1);
    assert_eq!(planted.broken_citations("src/lib.rs", &format!("//! see {docs}a.md, *A: code\n//! and nothing*")).len(), 1);

    let root = repo_root();
    let files: Vec<(String, Option<String>)> = tracked_files(&root).into_iter().map(|rel| (rel.clone(), text_of(&root, &rel))).collect();
    let tree = Tree::new(files.clone());
    let mut links = 0;
    let mut broken = Vec::new();
    for (rel, text) in &files {
        let Some(text) = text else { continue };
        if rel.ends_with(".md") {
            links += link_targets(text).len();
            broken.extend(tree.broken_links(rel, text));
        }
        broken.extend(tree.broken_citations(rel, text));
    }
    assert!(tree.anchors.contains_key(&format!("{docs}model.md")) && tree.anchors.contains_key("README.md"), "the Markdown files were not read");
    assert!(links >= 10, "only {links} links found in the Markdown files: the parser is broken");
    assert!(broken.is_empty(), "{} broken link(s) or citation(s):\n{}", broken.len(), broken.join("\n"));
}

/// The module a source file is: `src/lib.rs` and `src/main.rs` the crate root
/// (""), `src/a.rs` and `src/a/mod.rs` "a", `src/a/b.rs` "a::b".
fn module_of(rel: &str) -> Option<String> {
    let inner = rel.split_once("/src/")?.1.strip_suffix(".rs")?;
    let parts: Vec<&str> = inner.split('/').collect();
    let parts: Vec<&str> = match parts.as_slice() {
        [one] if *one == "lib" || *one == "main" => vec![],
        [rest @ .., last] if *last == "mod" => rest.to_vec(),
        all => all.to_vec(),
    };
    Some(parts.join("::"))
}

/// The module paths `text` refers to through `crate::…` and `super::…`
/// (a `{a, b}` group expanded one level), resolved against module `me`.
fn referenced_paths(me: &str, text: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    // code without comments (a `//` not after `:`, so URLs stay)
    let strip = |l: &str| -> String {
        let b = l.as_bytes();
        let cut = (0..b.len().saturating_sub(1)).find(|&k| b[k] == b'/' && b[k + 1] == b'/' && (k == 0 || b[k - 1] != b':'));
        cut.map_or(l, |k| &l[..k]).to_string()
    };
    let code: String = text.lines().map(strip).collect::<Vec<_>>().join("\n");
    let bytes = code.as_bytes();
    let ident = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    let mut i = 0;
    while i < bytes.len() {
        let rest = &code[i..];
        let start_ok = i == 0 || !ident(bytes[i - 1]) && bytes[i - 1] != b':';
        let (mut base, skip): (Vec<String>, usize) = if start_ok && rest.starts_with("crate::") {
            (vec![], 7)
        } else if start_ok && rest.starts_with("super::") {
            let mut b: Vec<String> = me.split("::").filter(|s| !s.is_empty()).map(String::from).collect();
            b.pop();
            let mut k = 7;
            while code[i + k..].starts_with("super::") {
                b.pop();
                k += 7;
            }
            (b, k)
        } else {
            i += code[i..].chars().next().map_or(1, char::len_utf8);
            continue;
        };
        i += skip;
        // the path after it: idents joined by ::, maybe ending in a {group}
        loop {
            let seg: String = code[i..].bytes().take_while(|c| ident(*c)).map(char::from).collect();
            if !seg.is_empty() {
                base.push(seg.clone());
                i += seg.len();
                if code[i..].starts_with("::") {
                    i += 2;
                    continue;
                }
                out.push(base.clone());
                break;
            }
            if code[i..].starts_with('{') {
                let end = code[i..].find('}').map_or(code.len(), |e| i + e);
                for item in code[i + 1..end].split(',') {
                    let item = item.trim();
                    let first: Vec<String> = item.split("::").map(|s| s.trim().to_string()).filter(|s| !s.is_empty() && s.bytes().all(ident)).collect();
                    let mut p = base.clone();
                    p.extend(first);
                    out.push(p);
                }
                i = end;
            }
            break;
        }
    }
    out
}

#[test]
fn no_module_imports_a_module_that_imports_it_back() {
    let root = repo_root();
    let files = tracked_files(&root);
    // per crate: module name -> the modules it refers to
    let mut crates: BTreeMap<String, BTreeMap<String, BTreeSet<String>>> = BTreeMap::new();
    for rel in files.iter().filter(|f| f.starts_with("crates/") && f.contains("/src/") && f.ends_with(".rs")) {
        let krate = rel.split('/').nth(1).unwrap_or_default().to_string();
        let Some(me) = module_of(rel) else { continue };
        let text = text_of(&root, rel).unwrap_or_default();
        let entry = crates.entry(krate).or_default();
        entry.entry(me.clone()).or_default();
        for p in referenced_paths(&me, &text) {
            entry.get_mut(&me).unwrap().insert(p.join("::"));
        }
    }
    let mut cycles = Vec::new();
    for (krate, modules) in &crates {
        let names: BTreeSet<&String> = modules.keys().collect();
        // a path refers to the longest module it starts with; the crate root and
        // a module's own ancestors (facades that re-export) are not edges
        let target = |path: &str| -> Option<String> {
            let segs: Vec<&str> = path.split("::").collect();
            (1..=segs.len()).rev().map(|n| segs[..n].join("::")).find(|m| names.contains(m))
        };
        let mut edges: BTreeMap<&String, BTreeSet<String>> = BTreeMap::new();
        for (me, refs) in modules {
            for r in refs {
                let Some(t) = target(r) else { continue };
                let ancestor = t.is_empty() || me == &t || me.starts_with(&format!("{t}::"));
                if !ancestor {
                    edges.entry(me).or_default().insert(t);
                }
            }
        }
        // a cycle: a module that reaches itself
        for start in modules.keys() {
            let mut stack = vec![(start.clone(), vec![start.clone()])];
            let mut seen = BTreeSet::new();
            while let Some((m, path)) = stack.pop() {
                for next in edges.get(&m).into_iter().flatten() {
                    if next == start {
                        let mut c = path.clone();
                        c.push(next.clone());
                        cycles.push(format!("{krate}: {}", c.join(" -> ")));
                    } else if seen.insert(next.clone()) {
                        let mut p = path.clone();
                        p.push(next.clone());
                        stack.push((next.clone(), p));
                    }
                }
            }
        }
    }
    cycles.sort();
    cycles.dedup();
    assert!(cycles.is_empty(), "modules that import a module that imports them back:\n{}", cycles.join("\n"));
}

#[test]
fn the_import_reader_finds_a_cycle() {
    assert_eq!(module_of("crates/x/src/a/mod.rs").as_deref(), Some("a"));
    assert_eq!(module_of("crates/x/src/a/b.rs").as_deref(), Some("a::b"));
    assert_eq!(module_of("crates/x/src/lib.rs").as_deref(), Some(""));
    let refs = referenced_paths("a::b", "use super::c::X;\nuse crate::{d::Y, e};\nlet z = crate::f::g(1); // crate::ignored\n");
    let refs: Vec<String> = refs.iter().map(|p| p.join("::")).collect();
    assert!(
        refs.contains(&"a::c::X".to_string()) && refs.contains(&"d::Y".to_string()) && refs.contains(&"e".to_string()) && refs.contains(&"f::g".to_string()),
        "{refs:?}"
    );
    assert!(!refs.iter().any(|r| r.contains("ignored")));
}
