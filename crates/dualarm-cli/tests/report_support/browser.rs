//! Headless Chromium (Debian's `chromium` package) driving a report page.

use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The browser: `$DUALARM_CHROMIUM`, else `/usr/bin/chromium`, else `chromium` on PATH.
/// Panics with what to install when there is none: this test must not pass without it.
pub fn chromium() -> PathBuf {
    if let Some(p) = std::env::var_os("DUALARM_CHROMIUM") {
        let p = PathBuf::from(p);
        assert!(p.is_file(), "DUALARM_CHROMIUM = {} is not a file; {INSTALL}", p.display());
        return p;
    }
    let std_path = Path::new("/usr/bin/chromium");
    if std_path.is_file() {
        return std_path.to_path_buf();
    }
    if let Some(path) = std::env::var_os("PATH") {
        for dir in std::env::split_paths(&path) {
            let p = dir.join("chromium");
            if p.is_file() {
                return p;
            }
        }
    }
    panic!("chromium not found: {INSTALL}");
}

/// What to do when there is no browser.
const INSTALL: &str = "the report's browser test needs Debian's chromium package. Install it with \
     `apt-get update && apt-get install -y --no-install-recommends chromium` (.ci/run does this), \
     or set DUALARM_CHROMIUM to a Chromium binary.";

/// What one headless run printed.
pub struct BrowserRun {
    /// Standard output (the DOM with `--dump-dom`).
    pub stdout: String,
    /// Standard error (Chromium's log; console messages appear as `:CONSOLE` lines).
    pub stderr: String,
}

/// `file://` URL of a local file, with `#hash`.
pub fn file_url(path: &Path, hash: &str) -> String {
    let abs = std::fs::canonicalize(path).expect("the page exists");
    let mut url = String::from("file://");
    for b in abs.to_string_lossy().bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => url.push(b as char),
            _ => url.push_str(&format!("%{b:02X}")),
        }
    }
    url.push('#');
    url.push_str(hash);
    url
}

/// Runs headless Chromium on `url` with a fresh profile under `work`, and the
/// extra arguments; kills it after 90 s.
pub fn run(work: &Path, profile: &str, url: &str, extra: &[&str]) -> BrowserRun {
    let profile_dir = work.join(profile);
    let _ = std::fs::remove_dir_all(&profile_dir);
    std::fs::create_dir_all(&profile_dir).unwrap();
    let mut cmd = Command::new(chromium());
    cmd.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--hide-scrollbars",
        "--enable-logging=stderr",
        "--v=0",
    ])
    .arg(format!("--user-data-dir={}", profile_dir.display()))
    .args(extra)
    .arg(url)
    .stdin(Stdio::null())
    .stdout(Stdio::piped())
    .stderr(Stdio::piped());
    let mut child = cmd.spawn().unwrap_or_else(|e| panic!("cannot start chromium: {e}; {INSTALL}"));
    let mut out = child.stdout.take().unwrap();
    let mut err = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let t_err = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let deadline = Instant::now() + Duration::from_secs(90);
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!("chromium did not finish within 90 s on {url}");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    BrowserRun { stdout: t_out.join().unwrap(), stderr: t_err.join().unwrap() }
}

/// The page's console messages and uncaught errors from Chromium's log.
pub fn console_lines(stderr: &str) -> Vec<&str> {
    stderr.lines().filter(|l| l.contains(":CONSOLE")).collect()
}

/// The text of `<pre id="selftest-result">` in a dumped DOM.
pub fn selftest_verdict(dom: &str) -> Option<String> {
    let start = dom.find("id=\"selftest-result\"")?;
    let open = dom[start..].find('>')? + start + 1;
    let close = dom[open..].find("</pre>")? + open;
    Some(dom[open..close].replace("&gt;", ">").replace("&lt;", "<").replace("&quot;", "\"").replace("&amp;", "&"))
}
