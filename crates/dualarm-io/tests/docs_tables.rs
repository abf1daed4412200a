//! docs/outputs.md holds the tables of a run's columns and figures as the
//! library defines them (`dualarm::record::COLUMNS`,
//! `dualarm_io::figures::FIGURES`): the page cannot drift from the files.
//! `DUALARM_WRITE_DOCS=1 cargo test -p dualarm-io --test docs_tables`
//! rewrites the tables after a change to either.

use std::path::PathBuf;

fn page() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/outputs.md")
}

/// The text between `<!-- NAME: ... -->` and `<!-- /NAME -->`, and where it lies.
fn section(text: &str, name: &str) -> (usize, usize) {
    let open = format!("<!-- {name}:");
    let i = text.find(&open).unwrap_or_else(|| panic!("docs/outputs.md has no {open} marker"));
    let start = i + text[i..].find("-->\n").expect("the marker closes") + 4;
    let close = format!("<!-- /{name} -->");
    let end = start + text[start..].find(&close).unwrap_or_else(|| panic!("docs/outputs.md has no {close}"));
    (start, end)
}

#[test]
fn the_pages_tables_are_the_librarys() {
    let path = page();
    let mut text = std::fs::read_to_string(&path).unwrap();
    let tables = [("columns", dualarm::record::columns_markdown()), ("figures", dualarm_io::figures::markdown_table())];
    if std::env::var_os("DUALARM_WRITE_DOCS").is_some() {
        for (name, table) in &tables {
            let (a, b) = section(&text, name);
            text.replace_range(a..b, table);
        }
        std::fs::write(&path, &text).unwrap();
    }
    for (name, table) in &tables {
        let (a, b) = section(&text, name);
        assert_eq!(&text[a..b], table, "docs/outputs.md's {name} table is not the library's; rewrite it with DUALARM_WRITE_DOCS=1");
    }
}
