//! How the reports write text and numbers, in one place: HTML escaping and
//! the number forms of the tables (the command line's scientific form, fixed
//! decimals), shared by the run, compare and sweep pages.

/// Escapes text for HTML.
pub fn esc(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// A number in the CLI's scientific form (`7.059e-3`, 4 significant digits), "—" when undefined.
pub fn sci(v: f64) -> String {
    if v.is_finite() {
        dualarm_io::run_folder::table::sci(v)
    } else if v.is_nan() {
        "—".into()
    } else {
        format!("{v}")
    }
}

/// A number for a table: fixed decimals, "—" when not finite.
pub fn num(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else if v.is_nan() {
        "—".into()
    } else {
        format!("{v}")
    }
}
